package qsoccer.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicLong;

import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.io.FolderLock;
import qsoccer.io.Folders;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.ModelFolder;
import qsoccer.learn.TrainingRun;
import qsoccer.learn.Variant;
import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Parallel;
import qsoccer.sim.Seeds;
import qsoccer.sim.Simulation;

/**
 * Runs an experiment (thesis 5.3): for each variant and seed, a learning team trains against the
 * opponent (the rule team by default) in blocks; after each block its greedy team is evaluated on
 * fresh seeds with no learning, against the opponent and, with the ladder, each of the rule
 * team's levels. Jobs (one per variant and seed) run in parallel; every match's seed comes from its
 * coordinates, so results do not depend on the number of threads. After each block the team is
 * saved and results.csv rewritten, atomically, so a killed run resumes from its last block.
 */
public final class ExperimentRunner {
    /** Receives progress: a description and the share of the work done. */
    @FunctionalInterface
    public interface ProgressListener {
        void progress(String what, double shareDone);

        /** A line that stays, such as what a resumed run found done. */
        default void note(String line) {
        }
    }

    static final String ARGS_FILE = "experiment.properties";
    static final String RESULTS = "results.csv";
    // The folders of each team's last model and of the replays.
    private static final String MODELS = "models";
    private static final String REPLAYS = "replays";

    private final ExperimentConfig config;
    private final Shard shard;
    private final Path out;
    private final int threads;
    private final ProgressListener progress;
    private final MatchKeeper keeper;
    private final List<ResultRow> rows = new ArrayList<>();
    private final AtomicLong unitsDone = new AtomicLong();
    private long unitsTotal;
    /** Whether the models of every seed are kept, not only the first seed's (set before {@link #run}). */
    private boolean keepAllModels;
    /** For tests: fail after this many new rows, as a killed run would stop (0: never). */
    int stopAfterRows;
    private int newRows;

    /** A run that keeps no replays (the results, charts, summary and models only). */
    public ExperimentRunner(ExperimentConfig config, Path out, int threads, ProgressListener progress) {
        this(config, out, threads, progress, null);
    }

    /**
     * A run that keeps, through {@code keeper}, the first evaluation match of each variant's last
     * block as {@code replays/<variant>.qsr}; a null keeper keeps none.
     */
    public ExperimentRunner(ExperimentConfig config, Path out, int threads, ProgressListener progress,
            MatchKeeper keeper) {
        this(config, null, out, threads, progress, keeper);
    }

    /**
     * A run of one shard of the experiment (null: the whole of it, as one machine runs it), which
     * records the shard in the folder beside the arguments and plays only the shard's jobs.
     */
    public ExperimentRunner(ExperimentConfig config, Shard shard, Path out, int threads, ProgressListener progress,
            MatchKeeper keeper) {
        this.config = config;
        this.shard = shard;
        this.out = out;
        this.threads = Math.max(1, threads);
        this.progress = progress;
        this.keeper = keeper;
    }

    /**
     * Keeps every seed's final model in {@code models/}. By default only the first seed's are
     * kept once a job is done (the other seeds' folders, most of an experiment's size, are
     * deleted): the results, the charts and the replays come from the rows and the first seed.
     */
    public ExperimentRunner keepAllModels(boolean keep) {
        this.keepAllModels = keep;
        return this;
    }

    /** Whether a finished job of this seed (0-based) keeps its model folder. */
    private boolean keepsModel(int seed) {
        return keepAllModels || seed == 0;
    }

    /** Runs (or resumes) the experiment and returns all rows in their final order. */
    public List<ResultRow> run() {
        prepareFolder();
        // Two runs on one folder would do the same work twice and save over each other.
        try (FolderLock lock = FolderLock.acquire(out, "--out", "another experiment")) {
            return runLocked();
        }
    }

    private List<ResultRow> runLocked() {
        clearTemporaries(out, RESULTS, ARGS_FILE, "summary.md", "learning-curve.png", "goal-difference.png",
                "knowledge.png", "ladder.png");
        clearTemporaries(out.resolve(REPLAYS), config.variants().stream().map(v -> v.name() + ".qsr")
                .toArray(String[]::new));
        checkOutputs();
        rows.addAll(readExistingRows());
        if (!rows.isEmpty() && progress != null) {
            progress.note(resumeNote());
        }
        List<Job> jobs = new ArrayList<>();
        // The reference teams first: they are quick, and the first lines of progress come soon.
        List<Shard.Job> order = new ArrayList<>(myJobs());
        order.sort(Comparator.comparing(Shard.Job::learns));
        for (Shard.Job j : order) {
            Variant v = config.variants().stream().filter(x -> x.name().equals(j.team())).findFirst().orElse(null);
            jobs.add(new Job(j.team(), v, j.seed()));
            // Work units: an evaluation match is one, a training match two (it also learns).
            unitsTotal += v == null ? evaluationUnits() : config.blocks() * blockUnits();
        }
        List<Callable<Void>> tasks = new ArrayList<>();
        for (Job j : jobs) {
            tasks.add(() -> {
                j.run();
                return null;
            });
        }
        Parallel.all(threads, tasks);
        synchronized (rows) {
            return sorted(rows);
        }
    }

    /** What a resumed run found: its jobs done, and the results rows there of all it will write. */
    private String resumeNote() {
        int done = 0;
        long expected = 0;
        List<Shard.Job> mine = myJobs();
        for (Shard.Job j : mine) {
            int blocks = j.learns() ? config.blocks() : 1;
            expected += (long) blocks * config.evaluationOpponents().size();
            boolean all = true;
            for (int b = j.learns() ? 1 : 0; b <= (j.learns() ? config.blocks() : 0); b++) {
                all &= hasRows(j.team(), j.seed() + 1, b);
            }
            done += all ? 1 : 0;
        }
        return "resuming: " + done + " of " + mine.size() + " jobs done, " + rows.size() + " of " + expected
                + " results rows in " + out;
    }

    /** The jobs this run plays: all of them, or its shard's. */
    private List<Shard.Job> myJobs() {
        Shard s = shard == null ? Shard.ALL : shard;
        return Shard.jobs(config, s.count()).stream().filter(s::holds).toList();
    }

    /** The first lines of experiment.properties: the arguments, and the shard if this is one. */
    String record() {
        return "# qsoccer experiment\n" + config.describe() + (shard == null ? "" : "shard=" + shard + "\n");
    }

    /** The number of jobs this run plays. */
    public int jobCount() {
        return myJobs().size();
    }

    /**
     * The rows of a finished shard folder, for a merge: its record must be this run's, every row
     * one of its jobs', and every row, final model and kept replay there; otherwise one line says
     * what is missing. Plays nothing and writes nothing.
     */
    List<ResultRow> finishedRows() {
        Path args = out.resolve(ARGS_FILE);
        if (!Files.isRegularFile(args)) {
            throw new BadInputException(out + ": not a shard folder (no " + ARGS_FILE + ")");
        }
        List<ResultRow> r = readExistingRows();
        rows.addAll(r);
        long expected = 0;
        for (Shard.Job j : myJobs()) {
            expected += (long) config.evaluationOpponents().size() * (j.learns() ? config.blocks() : 1);
            Path state = stateDir(j.team(), j.seed());
            // A model not kept (a later seed's, by default) is finished by its rows alone.
            if (j.learns() && (j.seed() == 0 || Files.exists(state))) {
                // A save stopped half way is finished (or undone) first, as a resume would.
                ModelFolder.recover(state);
                ModelFolder.Header h = ModelFolder.header(state);
                boolean model = h != null && h.variant().equals(j.team()) && h.matchesTrained() == config.trainingMatches()
                        && h.seed() == Seeds.derive(config.seed(), Seeds.of(j.team()), j.seed());
                boolean replay = keeper == null || j.seed() != 0 || Files.isRegularFile(out.resolve(REPLAYS)
                        .resolve(j.team() + ".qsr"));
                if (!model || !replay) {
                    throw new BadInputException(out + ": shard " + shard + " is not finished (" + j.team() + " seed "
                            + (j.seed() + 1) + " has no final " + (model ? "replay" : "model")
                            + "); run its command again to finish it");
                }
            }
        }
        if (r.size() != expected) {
            throw new BadInputException(out + ": shard " + shard + " is not finished (" + r.size() + " of its "
                    + expected + " results rows); run its command again to finish it");
        }
        return r;
    }

    /** Where a job's final model is, in this run's folder. */
    Path modelDir(Shard.Job j) {
        return stateDir(j.team(), j.seed());
    }

    /** Where a variant's kept replay is, in this run's folder. */
    Path replayFile(String variant) {
        return out.resolve(REPLAYS).resolve(variant + ".qsr");
    }

    /** The output folder: new, or one this same experiment started (then resumed). */
    private void prepareFolder() {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new BadInputException("--out: " + out + " is a file, expected a folder");
        }
        // The folders the run writes into later: a file in their place is refused now, before
        // any match is played.
        for (String sub : new String[] {MODELS, REPLAYS}) {
            Path p = out.resolve(sub);
            if (Files.exists(p) && !Files.isDirectory(p)) {
                throw new BadInputException("--out: " + p + " is a file, expected a folder");
            }
        }
        Path args = out.resolve(ARGS_FILE);
        String want = record();
        if (Files.exists(args)) {
            String have;
            try {
                have = Files.readString(args, StandardCharsets.UTF_8);
            } catch (IOException e) {
                throw new BadInputException("--out: cannot read " + args + ": " + AtomicFiles.describe(e));
            }
            if (!have.equals(want)) {
                RecordedArguments.requireSame(out, args, have, want);
            }
        } else {
            if (Folders.holdsAnything(out, "--out")) {
                throw new BadInputException("--out: " + out + " is not empty and holds no experiment; use another --out");
            }
            try {
                AtomicFiles.writeText(args, w -> w.append(want));
            } catch (BadInputException e) {
                // The first file the run writes: a folder that cannot be written shows here.
                throw new BadInputException("--out: " + e.getMessage());
            }
        }
    }

    /** Deletes in {@code dir} the temporary files of writes of these files that were killed before their rename. */
    private static void clearTemporaries(Path dir, String... targets) {
        if (!Files.isDirectory(dir)) {
            return;
        }
        try (var entries = Files.list(dir)) {
            for (Path e : (Iterable<Path>) entries::iterator) {
                String name = e.getFileName().toString();
                for (String t : targets) {
                    if (AtomicFiles.isTemporaryOf(name, t)) {
                        Files.deleteIfExists(e);
                    }
                }
            }
        } catch (IOException e) {
            throw new BadInputException("--out: cannot read " + dir + ": " + AtomicFiles.describe(e));
        }
    }

    /**
     * Refuses now, before any match, an output the run would fail on at its end: a folder where
     * {@code results.csv} or a replay goes, a model folder that is a file or cannot be written.
     * A new folder passes these at once; a resumed one may have been changed by hand.
     */
    private void checkOutputs() {
        requireWritableFile(out.resolve(RESULTS));
        for (Shard.Job j : myJobs()) {
            if (j.learns()) {
                requireWritableFolder(stateDir(j.team(), j.seed()));
                if (keeper != null && j.seed() == 0) {
                    requireWritableFile(out.resolve(REPLAYS).resolve(j.team() + ".qsr"));
                }
            }
        }
    }

    /** A file the run will write: not a folder, and in a folder that can be written. */
    public static void requireWritableFile(Path f) {
        try {
            AtomicFiles.checkWritable(f);
        } catch (BadInputException e) {
            throw new BadInputException("--out: " + e.getMessage());
        }
    }

    private static void requireWritableFolder(Path d) {
        if (Files.exists(d) && !Files.isDirectory(d)) {
            throw new BadInputException("--out: " + d + " is a file, expected a folder");
        }
        // Its manifest's check finds a folder that cannot be written in.
        requireWritableFile(d.resolve(ModelFolder.MANIFEST));
    }

    private List<ResultRow> readExistingRows() {
        Path f = out.resolve(RESULTS);
        List<ResultRow> r = new ArrayList<>();
        if (!Files.exists(f)) {
            return r;
        }
        try {
            List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
            if (lines.isEmpty()) {
                // Written atomically but not synced: after a power cut it can be empty. No rows yet.
                return r;
            }
            // An editor's byte-order mark and blank lines say nothing; the file is rewritten without.
            String header = lines.get(0).startsWith("\uFEFF") ? lines.get(0).substring(1) : lines.get(0);
            if (header.startsWith("variant,seed,block,")) {
                throw new BadInputException(f + ":1: written by an earlier qsoccer (no opponent and shot columns); "
                        + "use another --out, or delete the folder to start again");
            }
            if (!header.equals(ResultRow.HEADER)) {
                throw new BadInputException(f + ":1: not the results header; delete the folder to start again");
            }
            Set<String> seen = new HashSet<>();
            for (int i = 1; i < lines.size(); i++) {
                if (lines.get(i).isBlank()) {
                    continue;
                }
                ResultRow row = ResultRow.parse(lines.get(i));
                String why = row == null ? "not a results row (" + ResultRow.HEADER.split(",").length + " columns as in"
                        + " the header)" : whyNotOurs(row);
                if (why != null) {
                    throw new BadInputException(f + ":" + (i + 1) + ": not a results row of this experiment: " + why
                            + "; mend or delete the line (the run plays it again), or delete the folder to start again");
                }
                if (!seen.add(row.variant() + "," + row.opponent() + "," + row.seed() + "," + row.block())) {
                    throw new BadInputException(f + ":" + (i + 1) + ": a second row for " + row.variant() + " against "
                            + row.opponent() + " seed " + row.seed() + " block " + row.block()
                            + "; delete the folder to start again");
                }
                r.add(row);
            }
        } catch (IOException e) {
            throw new BadInputException("cannot read " + f + ": " + AtomicFiles.describe(e));
        }
        return r;
    }

    /**
     * Why a row read back cannot be one this experiment wrote, or null if it can: it must name a
     * team, seed and block the experiment has, with figures it could have written (counts not
     * negative, as many evaluation matches as it plays, the training matches of its block, and an
     * MAE and agreement between 0 and 1 for a team with a network, none for the others).
     */
    private String whyNotOurs(ResultRow row) {
        boolean reference = row.variant().equals("rule") || row.variant().equals("random");
        Variant variant = config.variants().stream().filter(v -> v.name().equals(row.variant())).findFirst()
                .orElse(null);
        if (!reference && variant == null) {
            return "no team " + row.variant() + " in it";
        }
        if (!config.evaluationOpponents().contains(row.opponent())) {
            return "no opponent " + row.opponent() + " in it (it plays " + String.join(", ", config.evaluationOpponents())
                    + ")";
        }
        if (row.seed() < 1 || row.seed() > config.seeds()) {
            return "seed " + row.seed() + " is not one of its 1 to " + config.seeds();
        }
        if (myJobs().stream().noneMatch(j -> j.team().equals(row.variant()) && j.seed() + 1 == row.seed())) {
            return row.variant() + " seed " + row.seed() + " is not a job of " + (shard == null ? "this experiment"
                    : "shard " + shard);
        }
        if (reference ? row.block() != 0 : row.block() < 1 || row.block() > config.blocks()) {
            return "block " + row.block() + (reference ? ", where a reference team has block 0"
                    : " is not one of its 1 to " + config.blocks());
        }
        if (row.wins() < 0 || row.draws() < 0 || row.losses() < 0 || row.goalsFor() < 0 || row.goalsAgainst() < 0
                || row.shotsFor() < 0 || row.shotsAgainst() < 0 || row.knowledge() < 0 || row.trainingSet() < 0) {
            return "a negative count";
        }
        if (row.matches() != config.evalMatches()) {
            return "wins, draws and losses add up to " + row.matches() + ", not its " + config.evalMatches()
                    + " evaluation matches";
        }
        long training = (long) row.block() * config.trainPerBlock();
        if (row.trainingMatches() != training) {
            return "training_matches " + row.trainingMatches() + " where block " + row.block() + " has " + training;
        }
        boolean network = variant != null && variant.network();
        if (network ? !share(row.mae()) || !share(row.agreement())
                : !Double.isNaN(row.mae()) || !Double.isNaN(row.agreement())) {
            return network ? "an MAE or agreement outside 0 to 1" : "an MAE or agreement for a team without a network";
        }
        return null;
    }

    private static boolean share(double x) {
        return Double.isNaN(x) || (x >= 0 && x <= 1);
    }

    private boolean hasRow(String variant, String opponent, int seed, int block) {
        synchronized (rows) {
            for (ResultRow r : rows) {
                if (r.variant().equals(variant) && r.opponent().equals(opponent) && r.seed() == seed
                        && r.block() == block) {
                    return true;
                }
            }
            return false;
        }
    }

    /** Whether a block's evaluation has a row against every opponent. */
    private boolean hasRows(String variant, int seed, int block) {
        for (String o : config.evaluationOpponents()) {
            if (!hasRow(variant, o, seed, block)) {
                return false;
            }
        }
        return true;
    }

    /** Work units of one block of one job: its training matches (two each) and its evaluations. */
    private long blockUnits() {
        return 2L * config.trainPerBlock() + evaluationUnits();
    }

    /** Work units of one evaluation: its matches against every opponent. */
    private long evaluationUnits() {
        return (long) config.evalMatches() * config.evaluationOpponents().size();
    }

    private void addRow(ResultRow row) {
        synchronized (rows) {
            if (stopAfterRows > 0 && newRows >= stopAfterRows) {
                throw new IllegalStateException("stopped for a test");
            }
            newRows++;
            rows.add(row);
            List<ResultRow> s = sorted(rows);
            AtomicFiles.writeText(out.resolve(RESULTS), w -> {
                w.append(ResultRow.HEADER).append('\n');
                for (ResultRow r : s) {
                    w.append(r.csv()).append('\n');
                }
            });
        }
    }

    /**
     * Rows in a fixed order: references first, then variants in the order asked; within a team,
     * the experiment's opponent first, then the ladder's rungs; then by seed and block.
     */
    private List<ResultRow> sorted(List<ResultRow> in) {
        return sorted(in, config);
    }

    /** Rows in the order a run of this experiment writes them. */
    public static List<ResultRow> sorted(List<ResultRow> in, ExperimentConfig config) {
        List<String> order = new ArrayList<>(List.of("rule", "random"));
        for (Variant v : config.variants()) {
            order.add(v.name());
        }
        List<String> opponents = config.evaluationOpponents();
        List<ResultRow> s = new ArrayList<>(in);
        s.sort(Comparator.comparingInt((ResultRow r) -> order.indexOf(r.variant()))
                .thenComparingInt(r -> opponents.indexOf(r.opponent()))
                .thenComparingInt(ResultRow::seed).thenComparingInt(ResultRow::block));
        return s;
    }

    private void advance(long units, String what) {
        long done = unitsDone.addAndGet(units);
        if (progress != null) {
            progress.progress(what, unitsTotal == 0 ? 1 : (double) done / unitsTotal);
        }
    }

    /** Deletes a finished job's model folder (its files, then the folder), if it is there. */
    private static void deleteModel(Path state) {
        if (!Files.isDirectory(state)) {
            return;
        }
        try (var files = Files.list(state)) {
            for (Path f : (Iterable<Path>) files::iterator) {
                Files.deleteIfExists(f);
            }
            Files.deleteIfExists(state);
        } catch (IOException e) {
            throw new BadInputException("--out: cannot delete " + state + ": " + AtomicFiles.describe(e));
        }
    }

    /** Where a job keeps its team between blocks (and, at the end, the last block's model). */
    Path stateDir(String variant, int seed) {
        return out.resolve(MODELS).resolve(variant + "-seed" + (seed + 1));
    }

    /** One variant and seed (or one reference team and seed). */
    private final class Job {
        final String name;
        final Variant variant;
        final int seed;

        Job(String name, Variant variant, int seed) {
            this.name = name;
            this.variant = variant;
            this.seed = seed;
        }

        /** The seed of evaluation match i after block b (0 for the reference teams). */
        long evalSeed(int b, int i) {
            return Seeds.derive(config.seed(), Seeds.of("eval"), Seeds.of(name), seed, b, i);
        }

        long runSeed() {
            return Seeds.derive(config.seed(), Seeds.of(name), seed);
        }

        void run() {
            if (variant == null) {
                reference();
                return;
            }
            TeamSheet home = TeamSheet.defaultHome();
            TeamSheet away = TeamSheet.defaultAway();
            Path state = stateDir(name, seed);
            ModelFolder.recover(state);
            int firstMissing = firstMissingBlock();
            if (finished(state, firstMissing)) {
                // Nothing left to do: not even loading the model, the slow part of a rerun that
                // only redraws the charts.
                advance(config.blocks() * blockUnits(), name);
                return;
            }
            LearningTeam loaded = Files.isRegularFile(state.resolve(ModelFolder.MANIFEST))
                    ? ModelFolder.load(state, home) : new LearningTeam(variant, home, runSeed());
            // A resumed team must be the one this job saved, not a model copied in by hand.
            String foreign = !loaded.variant().equals(variant) ? "a " + loaded.variant().name() + " model"
                    : loaded.seed() != runSeed() ? "a model of another seed (" + loaded.seed() + ")"
                    : loaded.matchesTrained() > config.trainingMatches()
                            ? "a model of " + loaded.matchesTrained() + " matches, more than the experiment's "
                                    + config.trainingMatches()
                            : null;
            if (foreign != null) {
                throw new BadInputException(state + ": holds " + foreign + ", not this experiment's " + name
                        + " seed " + (seed + 1) + "; delete the folder to start again");
            }
            int t = config.trainPerBlock();
            // A model trained past a block whose row is missing (results.csv lost or cut short)
            // cannot give that row: start again from nothing, and the same seeds rebuild the same
            // team, block by block.
            final LearningTeam team = firstMissing <= config.blocks() && loaded.matchesTrained() > firstMissing * t
                    ? new LearningTeam(variant, home, runSeed()) : loaded;
            // Cores the jobs leave idle (fewer threads than cores) retrain the networks; the
            // result is the same on any number.
            team.retrainThreads(Math.max(1, Runtime.getRuntime().availableProcessors() / threads));
            for (int block = 1; block <= config.blocks(); block++) {
                boolean trained = team.matchesTrained() >= block * t;
                if (trained && hasRows(name, seed + 1, block)) {
                    advance(blockUnits(), name);
                    continue;
                }
                if (!trained) {
                    // (A model folder deleted by hand is rebuilt here: the same seeds give the same
                    // team, so a block whose row is there already needs no evaluation again.)
                    while (team.matchesTrained() < block * t) {
                        long s = Seeds.derive(config.seed(), Seeds.of("train"), Seeds.of(name), seed,
                                team.matchesTrained());
                        TrainingRun.trainOne(team, away, Lineups.side(config.opponent(), away), s,
                                config.minutes());
                        advance(2, String.format("%s seed %d: block %d/%d, training", name, seed + 1, block,
                                config.blocks()));
                    }
                    ModelFolder.save(team, state);
                }
                final int b = block;
                for (String opponent : config.evaluationOpponents()) {
                    if (hasRow(name, opponent, seed + 1, block)) {
                        advance(config.evalMatches(), name);
                        continue;
                    }
                    MatchSeries.Result r = MatchSeries.play(home, i -> team.policies(0, false), away,
                            i -> Lineups.side(opponent, away), config.evalMatches(), i -> evalSeed(b, i),
                            config.minutes(), 1);
                    advance(config.evalMatches(), String.format("%s seed %d: block %d/%d, evaluated%s", name,
                            seed + 1, block, config.blocks(), opponent.equals(config.opponent()) ? ""
                                    : " against " + opponent));
                    addRow(new ResultRow(name, opponent, seed + 1, block, team.matchesTrained(), r.wins(), r.draws(),
                            r.losses(), r.goalsFor(), r.goalsAgainst(), r.shotsFor(), r.shotsAgainst(),
                            team.knowledge(), team.trainingSetSize(), team.mae(), team.agreement()));
                }
            }
            if (seed == 0 && keeper != null) {
                keepReplay(team, home, away);
            }
            if (!keepsModel(seed)) {
                deleteModel(state);
            }
        }

        /**
         * Whether every row, the final model and (for the first seed) the replay of this job are
         * there. The model is judged by its manifest alone (its variant, seed and matches), which
         * is cheap; a model saved half way through a rebuild is not final.
         */
        boolean finished(Path state, int firstMissing) {
            if (firstMissing <= config.blocks()) {
                return false;
            }
            if (!keepsModel(seed)) {
                // Its rows are all there; its model, once done, is not kept.
                deleteModel(state);
                return true;
            }
            ModelFolder.Header h = ModelFolder.header(state);
            return h != null && h.variant().equals(name) && h.seed() == runSeed()
                    && h.matchesTrained() == config.trainingMatches()
                    && (seed != 0 || keeper == null || Files.exists(replayFile()));
        }

        /** The first block without its row (blocks + 1 when every block has one). */
        int firstMissingBlock() {
            int b = 1;
            while (b <= config.blocks() && hasRows(name, seed + 1, b)) {
                b++;
            }
            return b;
        }

        Path replayFile() {
            return out.resolve(REPLAYS).resolve(name + ".qsr");
        }

        /**
         * Records the first evaluation match of the last block again (same seed, same greedy
         * team: the same match) with the outputs behind each choice, for the viewer.
         */
        void keepReplay(LearningTeam team, TeamSheet home, TeamSheet away) {
            Path file = replayFile();
            if (Files.exists(file)) {
                return;
            }
            long s = evalSeed(config.blocks(), 0);
            Policy[] all = new Policy[Match.PLAYERS];
            System.arraycopy(team.policies(0, true), 0, all, 0, Match.TEAM_SIZE);
            System.arraycopy(Lineups.side(config.opponent(), away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
            keeper.playAndKeep(new Simulation(home, away, config.minutes(), s, all), s, file);
        }

        void reference() {
            TeamSheet home = TeamSheet.defaultHome();
            TeamSheet away = TeamSheet.defaultAway();
            for (String opponent : config.evaluationOpponents()) {
                if (hasRow(name, opponent, seed + 1, 0)) {
                    advance(config.evalMatches(), name);
                    continue;
                }
                MatchSeries.Result r = MatchSeries.play(home, i -> Lineups.side(name, home), away,
                        i -> Lineups.side(opponent, away), config.evalMatches(), i -> evalSeed(0, i),
                        config.minutes(), 1);
                advance(config.evalMatches(), "reference " + name + (opponent.equals(config.opponent()) ? ""
                        : " against " + opponent));
                addRow(new ResultRow(name, opponent, seed + 1, 0, 0, r.wins(), r.draws(), r.losses(), r.goalsFor(),
                        r.goalsAgainst(), r.shotsFor(), r.shotsAgainst(), 0, 0, Double.NaN, Double.NaN));
            }
        }
    }

}
