package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;

import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.io.FolderLock;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.ModelFolder;
import qsoccer.learn.TrainingRun;
import qsoccer.learn.Variant;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.sim.Seeds;

/** {@code train}: a learning team trains against the rule team (or another opponent) and is saved as a model folder. */
final class TrainCommand implements Command {
    @Override
    public String name() {
        return "train";
    }

    @Override
    public String summary() {
        return "train a learning team against the rule team (or another opponent) into a model folder";
    }

    @Override
    public String help() {
        return """
            usage: train --variant V --model DIR [--matches N] [--seed N] [--minutes M]
                         [--opponent P] [--threads N] [--lockstep] [--quiet]

            Trains 10 learners (the keeper plays by the rules) against the rule-based
            team (or --opponent), learning as they play, and writes the model folder DIR
            (manifest.properties, experience-<number>.csv, network-<number>.txt).
            If DIR already holds a model of the same variant, training continues from it.
            With a network, each retraining runs while the next match is played, which
            plays the networks of the retraining before; the saved model has the newest,
            and the first match of a continued run plays them, so training in two runs
            differs from training in one (with --lockstep it does not). The model is saved
            after the last match: a run stopped before (Ctrl-C) leaves DIR as it was.

              --variant V   proposed, decomposition, transfer, plain (the thesis's),
                            enhanced (qsoccer's best), or switches joined by '+':
                            decompose, transfer, network (the thesis's), observe,
                            evidence, credit, explore, teacher (qsoccer's; e.g.
                            decompose+transfer+network+observe)
              --model DIR   the model folder to write
              --matches N   training matches (default 30; for enhanced, the length
                            it was measured at, %d)
              --seed N      the run's seed (default 1); a continued run keeps the
                            model's
              --minutes M   simulated minutes per match (default 10)
              --opponent P  the team trained against: rule (the full rule team, the
                            default), rule:easy, rule:medium, rule:hard, rule:P (a share P
                            of outfield decisions made at random) or random; a continued
                            run may train against another
              --threads N   threads that retrain networks (default: one fewer than the
                            cores, at least 1, so that one plays the next match, and
                            joins them when it waits; all cores with --lockstep); the
                            model does not depend on it
              --lockstep    retrain before the next match, not while it is played
                            (then match k+1 plays the networks of match k rather than
                            k-1, as in an experiment and the thesis; slower)
            """.formatted(Variant.ENHANCED_MATCHES);
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of("variant", "model", "matches", "seed", "minutes", "threads", "opponent"),
                Set.of("quiet", "lockstep"));
        o.noPositional();
        if (!o.has("variant")) {
            throw new BadInputException("--variant is required (see train --help)");
        }
        if (!o.has("model")) {
            throw new BadInputException("--model is required (see train --help)");
        }
        Variant variant;
        try {
            variant = Variant.parse(o.string("variant", ""));
        } catch (BadInputException e) {
            throw new BadInputException("--variant: " + e.getMessage());
        }
        int matches = (int) o.integer("matches", variant.equals(Variant.ENHANCED) ? Variant.ENHANCED_MATCHES : 30,
                1, 1_000_000);
        String opponent = Teams.spec("opponent", o.string("opponent", "rule"));
        long seed = o.integer("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = o.minutes(10);
        Path dir = o.folder("model", "");
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new BadInputException("--model: " + dir + " is a file, expected a folder");
        }
        try {
            // Before training, not after it: a folder that cannot be written would lose the run.
            AtomicFiles.checkWritable(dir.resolve(ModelFolder.MANIFEST));
        } catch (BadInputException e) {
            throw new BadInputException("--model: " + e.getMessage());
        }
        // Two runs on one folder would each save over the other's work: one at a time.
        try (FolderLock lock = FolderLock.acquire(dir, "--model", "another train")) {
            return train(o, variant, opponent, matches, seed, minutes, dir, out, err);
        }
    }

    /** The variant a manifest names, or null if it names none that reads (the load then says what is wrong). */
    private static Variant savedVariant(ModelFolder.Header h) {
        try {
            return Variant.parse(h.variant());
        } catch (BadInputException e) {
            return null;
        }
    }

    /** Refuses to continue a model of another variant, or of another seed than one given. */
    private static void requireContinuable(Path dir, Variant variant, boolean seedGiven, long seed, Variant saved,
                                           long savedSeed) {
        if (!saved.equals(variant)) {
            throw new BadInputException("--model: " + dir + " holds a " + saved.name() + " model, not " + variant.name());
        }
        // A continued run keeps the model's seed (its matches' seeds follow from it and the
        // matches trained), so that 6 + 6 matches in lockstep are 12 in one run.
        if (seedGiven && seed != savedSeed) {
            throw new BadInputException("--seed: " + dir + " was trained with --seed " + savedSeed
                    + ", and a continued run keeps it; give --seed " + savedSeed + " or leave it out");
        }
    }

    private int train(Options o, Variant variant, String opponent, int matches, long seed, double minutes,
                      Path dir, PrintStream out, PrintStream err) {
        Progress progress = new Progress(err, o.flag("quiet"));
        try {
            return train(o, variant, opponent, matches, seed, minutes, dir, out, progress);
        } finally {
            // Also when the run fails: the interruption message is for an interruption only.
            progress.done();
        }
    }

    private int train(Options o, Variant variant, String opponent, int matches, long seed, double minutes,
                      Path dir, PrintStream out, Progress progress) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        ModelFolder.recover(dir);
        if (!Files.isRegularFile(dir.resolve(ModelFolder.MANIFEST)) && ModelFolder.holdsOtherFiles(dir)) {
            // A model does not belong among other files: refuse, as experiment --out does.
            throw new BadInputException("--model: " + dir + " is not empty and holds no model");
        }
        LearningTeam team;
        if (Files.isRegularFile(dir.resolve(ModelFolder.MANIFEST))) {
            // The manifest alone says whether this run may continue the model: a wrong variant or
            // seed is refused now, not after the seconds that loading the experience takes.
            ModelFolder.Header h = ModelFolder.header(dir);
            if (h != null) {
                Variant saved = savedVariant(h);
                if (saved != null) {
                    requireContinuable(dir, variant, o.has("seed"), seed, saved, h.seed());
                }
            }
            progress.onInterrupt("interrupted: " + dir + " holds its model as it was, unchanged");
            progress.show("train " + variant.name() + ": loading the model in " + dir, 0);
            team = ModelFolder.load(dir, home);
            requireContinuable(dir, variant, o.has("seed"), seed, team.variant(), team.seed());
            // Nothing is saved before the last match: the model stays as it was until then.
            progress.onInterrupt("interrupted: " + dir + " holds its model as it was before this run ("
                    + team.matchesTrained() + " matches trained; train saves only after its last match);"
                    + " run the same command again to train from there");
        } else {
            team = new LearningTeam(variant, home, seed);
            progress.onInterrupt("interrupted: no model was saved in " + dir + " (train saves only after its last"
                    + " match); run the same command again to start over");
        }
        // Overlapped, one core plays the next match while the others retrain (LearningTeam.afterMatch).
        boolean lockstep = o.flag("lockstep");
        int cores = Runtime.getRuntime().availableProcessors();
        int threads = (int) o.integer("threads", lockstep ? cores : Math.max(1, cores - 1), 1, 1024);
        team.retrainThreads(threads);
        team.overlapRetraining(!lockstep);
        int gf = 0;
        int ga = 0;
        long simNanos = 0;
        long learnNanos = 0;
        for (int m = 0; m < matches; m++) {
            long matchSeed = Seeds.derive(team.seed(), Seeds.of("train"), Seeds.of(variant.name()), team.matchesTrained());
            TrainingRun.MatchReport r = TrainingRun.trainOne(team, away, Lineups.side(opponent, away), matchSeed,
                    minutes);
            gf += r.goalsFor();
            ga += r.goalsAgainst();
            simNanos += r.simNanos();
            learnNanos += r.learnNanos();
            if (progress.on()) {
                progress.milestone(String.format(Locale.ROOT, "train %s: match %d/%d, goals %d-%d, knowledge %d",
                        variant.name(), m + 1, matches, gf, ga, team.knowledge()), (m + 1.0) / matches);
            }
        }
        if (progress.on() && variant.network()) {
            progress.show("train " + variant.name() + ": finishing the networks' last retraining, then saving", 1);
        }
        long t0 = System.nanoTime();
        team.finishRetraining();
        learnNanos += System.nanoTime() - t0;
        // The save replaces the model as a whole (ModelFolder.save): stopped, it leaves one or the other.
        progress.onInterrupt("interrupted while saving: " + dir + " holds either the model from before this run or"
                + " the new one, whole (the next command that reads it finishes the save); its manifest's"
                + " matches_trained says which");
        Options.writing("model", () -> ModelFolder.save(team, dir));
        progress.done();
        out.printf(Locale.ROOT, "trained %s for %d %s%s (%d in all): goals %d-%d, knowledge %d, training set %d%n",
                variant.name(), matches, matches == 1 ? "match" : "matches",
                opponent.equals("rule") ? "" : " against " + opponent, team.matchesTrained(), gf, ga,
                team.knowledge(), team.trainingSetSize());
        if (variant.network()) {
            if (Double.isNaN(team.mae())) {
                out.println("network: none yet (no experience, so no training set; the learners play at random)");
            } else {
                out.printf(Locale.ROOT, "network: mae %.4f, agreement %.4f%n", team.mae(), team.agreement());
            }
        }
        // Filter and network times are work on the retraining threads (overlapped, most of it
        // while the next match was played); the wait is what the run spent on them in between.
        if (variant.network()) {
            out.printf(Locale.ROOT, "time: simulation %.1f s, learning between matches %.1f s (transfer %.1f s,"
                    + " %s %.1f s); filter %.1f s and network %.1f s of work %s%n", simNanos / 1e9,
                    learnNanos / 1e9, team.transferNanos() / 1e9, lockstep ? "networks" : "waiting for the networks",
                    team.retrainWaitNanos() / 1e9, team.filterNanos() / 1e9, team.networkNanos() / 1e9,
                    "on up to " + threads + (threads == 1 ? " thread" : " threads")
                            + (lockstep ? "" : " beside the matches, and this one between them"));
        } else {
            out.printf(Locale.ROOT, "time: simulation %.1f s, learning between matches %.1f s (transfer %.1f s)%n",
                    simNanos / 1e9, learnNanos / 1e9, team.transferNanos() / 1e9);
        }
        out.println("model written to " + dir);
        return 0;
    }
}
