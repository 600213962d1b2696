package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

import qsoccer.experiment.Charts;
import qsoccer.experiment.ExperimentConfig;
import qsoccer.experiment.ExperimentRunner;
import qsoccer.experiment.JobList;
import qsoccer.experiment.LadderChart;
import qsoccer.experiment.ResultRow;
import qsoccer.experiment.Shard;
import qsoccer.experiment.ShardMerge;
import qsoccer.experiment.Summary;
import qsoccer.io.BadInputException;
import qsoccer.learn.Variant;
import qsoccer.replay.Recorder;

/** {@code experiment}: the main job, the thesis's comparison of the learning variants. */
final class ExperimentCommand implements Command {
    @Override
    public String name() {
        return "experiment";
    }

    @Override
    public String summary() {
        return "compare the learning variants against the rule team or another opponent (the main job)";
    }

    @Override
    public String help() {
        ExperimentConfig d = ExperimentConfig.defaults();
        ExperimentConfig q = ExperimentConfig.quick();
        return String.format(Locale.ROOT, """
            usage: experiment [--variants LIST] [--seeds K] [--blocks B] [--train-per-block T]
                              [--eval-matches E] [--minutes M] [--seed N] [--opponent P]
                              [--ladder] [--threads N] [--quick] [--out DIR] [--quiet]
                              [--keep-models] [--shard K/N | --list-jobs N]
                   experiment --merge --out DIR SHARD_DIR...

            For each variant and seed a learning team trains against the opponent (the
            rule-based team unless --opponent says otherwise) in blocks of T matches; after
            each block its greedy team plays E evaluation matches against it on fresh seeds
            with no learning. The rule and random teams are evaluated too, as reference
            lines. Writes to DIR: experiment.properties (the arguments), results.csv,
            learning-curve.png, goal-difference.png, knowledge.png, summary.md (with
            --ladder also ladder.png), models/ (each variant's model after its last block,
            of the first seed, or of every seed with --keep-models) and replays/ (an
            evaluation match of each variant's last block, for view). A run that is
            stopped can be started again with the same arguments and --out: it goes on from
            its last finished block and ends with the same results.csv.

              --variants LIST      comma-separated presets (proposed, decomposition, transfer,
                                   plain, enhanced) or switch sets (decompose+network,
                                   proposed+observe ...; see train --help), or all
                                   for the 8 combinations (default: the four presets)
              --seeds K            seeds per variant (default %d)
              --blocks B           training blocks (default %d)
              --train-per-block T  training matches per block (default %d)
              --eval-matches E     evaluation matches after each block (default %d)
              --minutes M          simulated minutes per match (default %s)
              --seed N             the run's seed (default 1)
              --opponent P         the team trained and evaluated against: rule (default,
                                   the full rule team), rule:easy, rule:medium, rule:hard
                                   (= rule) or rule:P, P in [0, 1] the share of outfield
                                   decisions made at random (keepers keep the rules), or
                                   random
              --ladder             also evaluate every block against each level (rule:easy,
                                   rule:medium, rule): results.csv rows per level, a ladder
                                   table in summary.md and ladder.png
              --threads N          parallel jobs (default: all cores); results do not depend on it
              --quick              a small run for a first look: %d seeds, %d blocks of %d,
                                   %d evaluation matches, %s-minute matches (under a minute)
              --out DIR            output folder (default results)
              --keep-models        keep every seed's final model in models/ (by default
                                   only the first seed's are kept once a job is done)

            On a cluster (see the README's "On a cluster"):
              --shard K/N          play only the K-th of N shares of the jobs (one job is a
                                   variant and seed; the reference teams go to shard N) into
                                   its own --out; resumes like a whole run
              --merge SHARD_DIR... with --out DIR: check that the shard folders are all N
                                   shards of one experiment, each finished, and write DIR as
                                   one machine would have (results.csv byte for byte)
              --list-jobs N        print the jobs, the shard of N each falls in, and the
                                   sweep's cost measured on a few matches here; plays nothing
            """, d.seeds(), d.blocks(), d.trainPerBlock(), d.evalMatches(), d.minutes(), q.seeds(), q.blocks(),
                q.trainPerBlock(), q.evalMatches(), q.minutes());
    }

    private static final Set<String> VALUED = Set.of("variants", "seeds", "blocks", "train-per-block", "eval-matches",
            "minutes", "seed", "threads", "out", "opponent", "shard", "list-jobs");

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        // The charts are pictures, drawn without a display.
        Headless.ensure();
        Options o = Options.parse(name(), args, VALUED, Set.of("quick", "quiet", "ladder", "merge", "keep-models"));
        if (o.flag("merge")) {
            return merge(o, out, err);
        }
        o.noPositional();
        ExperimentConfig c = config(o);
        int threads = (int) o.integer("threads", Runtime.getRuntime().availableProcessors(), 1, 1024);
        if (o.has("list-jobs")) {
            if (o.has("shard")) {
                throw new BadInputException("--list-jobs N lists the jobs of all N shards; leave out --shard");
            }
            JobList.print(c, (int) o.integer("list-jobs", 1, 1, 100_000), out);
            return 0;
        }
        Shard shard = null;
        if (o.has("shard")) {
            try {
                shard = Shard.parse(o.string("shard", ""));
            } catch (BadInputException e) {
                throw new BadInputException("--shard: " + e.getMessage());
            }
        }
        Path dir = o.folder("out", "results");
        Progress progress = new Progress(err, o.flag("quiet"));
        // Written after the last match: a folder in their place is refused before the first (a
        // --out that is a file the runner refuses in words of its own).
        if (shard == null && Files.isDirectory(dir)) {
            for (String f : FINAL_FILES) {
                ExperimentRunner.requireWritableFile(dir.resolve(f));
            }
        }
        progress.onInterrupt(ExperimentProgress.interruptMessage(dir));
        ExperimentRunner runner = new ExperimentRunner(c, shard, dir, threads, new ExperimentProgress(progress),
                Recorder::record).keepAllModels(o.flag("keep-models"));
        List<ResultRow> rows;
        try {
            rows = runner.run();
            if (shard == null) {
                finish(c, rows, dir, out);
            }
        } finally {
            // Also on failure: the interruption line is for an interruption only.
            progress.done();
        }
        if (shard != null) {
            out.printf(Locale.ROOT, "shard %s: %s in %s (%.0f s); when every shard is done, merge them with%n"
                    + "  experiment --merge --out DIR SHARD_DIR...%n", shard, runner.jobCount() == 0
                    ? "no jobs (more shards than the experiment's " + Shard.jobs(c, 1).size() + " jobs), nothing to do,"
                    : runner.jobCount() + (runner.jobCount() == 1 ? " job done, results" : " jobs done, results"), dir,
                    progress.elapsed());
            return 0;
        }
        out.printf(Locale.ROOT, "results in %s (%.0f s)%n", dir, progress.elapsed());
        return 0;
    }

    /** The files written from the rows after the last match. */
    private static final String[] FINAL_FILES = {"learning-curve.png", "goal-difference.png", "knowledge.png",
        "summary.md", "ladder.png"};

    /** The experiment's arguments from the options (the defaults, or --quick's). */
    private static ExperimentConfig config(Options o) {
        ExperimentConfig base = o.flag("quick") ? ExperimentConfig.quick() : ExperimentConfig.defaults();
        List<Variant> variants = base.variants();
        if (o.has("variants")) {
            variants = parseVariants(o.string("variants", ""));
        }
        return new ExperimentConfig(variants,
                (int) o.integer("seeds", base.seeds(), 1, 1000),
                (int) o.integer("blocks", base.blocks(), 1, 10_000),
                (int) o.integer("train-per-block", base.trainPerBlock(), 1, 100_000),
                (int) o.integer("eval-matches", base.evalMatches(), 1, 100_000),
                o.minutes(base.minutes()),
                o.integer("seed", base.seed(), Long.MIN_VALUE, Long.MAX_VALUE))
                .with(Teams.spec("opponent", o.string("opponent", ExperimentConfig.DEFAULT_OPPONENT)), o.flag("ladder"));
    }

    /** {@code --merge}: the shards' folders into one, as a one-machine run writes it. */
    private int merge(Options o, PrintStream out, PrintStream err) {
        for (String v : VALUED) {
            if (!v.equals("out") && o.has(v)) {
                throw new BadInputException("--merge takes the shard folders and --out only (the arguments are read from"
                        + " the shards), not --" + v);
            }
        }
        for (String f : new String[] {"quick", "ladder", "keep-models"}) {
            if (o.flag(f)) {
                throw new BadInputException("--merge takes the shard folders and --out only (the arguments are read from"
                        + " the shards), not --" + f);
            }
        }
        if (!o.has("out")) {
            throw new BadInputException("--merge needs --out DIR, a new folder for the merged experiment");
        }
        Path dir = o.folder("out", "");
        List<Path> shards = new ArrayList<>();
        for (String w : o.positional()) {
            shards.add(Options.path("shard folder", w));
        }
        long t0 = System.nanoTime();
        ShardMerge m = ShardMerge.check(shards, true);
        List<ResultRow> rows = m.write(dir);
        finish(m.config(), rows, dir, out);
        out.printf(Locale.ROOT, "merged %d shards into %s (%.1f s)%n", shards.size(), dir, (System.nanoTime() - t0) / 1e9);
        return 0;
    }

    /** Draws the charts and writes the summary from every row, and prints the summary's table. */
    private static void finish(ExperimentConfig c, List<ResultRow> rows, Path dir, PrintStream out) {
        List<String> names = new ArrayList<>();
        for (Variant v : c.variants()) {
            names.add(v.name());
        }
        // The curves are of the experiment's own opponent; the ladder's rows have a chart of their own.
        List<ResultRow> main = Summary.against(rows, c.opponent());
        Charts.learningCurve(main, names, dir.resolve("learning-curve.png"));
        Charts.goalDifference(main, names, dir.resolve("goal-difference.png"));
        Charts.knowledge(main, names, dir.resolve("knowledge.png"));
        if (c.ladder()) {
            List<String> teams = new ArrayList<>(names);
            teams.addAll(List.of("rule", "random"));
            LadderChart.write(rows, teams, ExperimentConfig.LADDER, dir.resolve("ladder.png"));
        }
        Summary.write(dir.resolve("summary.md"), Summary.markdown(rows, names, c));
        out.print(Summary.table(main, names));
    }

    static List<Variant> parseVariants(String list) {
        if (list.trim().equals("all")) {
            return Variant.all();
        }
        Set<Variant> vs = new LinkedHashSet<>();
        for (String w : list.split(",", -1)) {
            if (w.isBlank()) {
                throw new BadInputException("--variants: empty name in \"" + list + "\"");
            }
            try {
                vs.add(Variant.parse(w));
            } catch (BadInputException e) {
                throw new BadInputException("--variants: " + e.getMessage());
            }
        }
        return new ArrayList<>(vs);
    }
}
