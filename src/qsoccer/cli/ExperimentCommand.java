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
import qsoccer.experiment.LadderChart;
import qsoccer.experiment.ResultRow;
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
        return "compare the learning variants against the rule team (the main job)";
    }

    @Override
    public String help() {
        ExperimentConfig d = ExperimentConfig.defaults();
        ExperimentConfig q = ExperimentConfig.quick();
        return String.format(Locale.ROOT, """
            usage: experiment [--variants LIST] [--seeds K] [--blocks B] [--train-per-block T]
                              [--eval-matches E] [--minutes M] [--seed N] [--opponent P]
                              [--ladder] [--threads N] [--quick] [--out DIR] [--quiet]

            For each variant and seed a learning team trains against the opponent (the
            rule-based team unless --opponent says otherwise) in blocks of T matches; after
            each block its greedy team plays E evaluation matches against it on fresh seeds
            with no learning. The rule and random teams are evaluated too, as reference
            lines. Writes to DIR: experiment.properties (the arguments), results.csv,
            learning-curve.png, goal-difference.png, knowledge.png, summary.md (with
            --ladder also ladder.png), models/ (each team's model after its last block) and
            replays/ (an evaluation match of each variant's last block, for view). A run that is
            stopped can be started again with the same arguments and --out: it goes on from
            its last finished block and ends with the same results.csv.

              --variants LIST      comma-separated presets (proposed, decomposition, transfer,
                                   plain) or switch sets (decompose+network ...), or all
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
                                   decisions made at random (keepers keep the rules)
              --ladder             also evaluate every block against each level (rule:easy,
                                   rule:medium, rule): results.csv rows per level, a ladder
                                   table in summary.md and ladder.png
              --threads N          parallel jobs (default: all cores); results do not depend on it
              --quick              a small run for a first look: %d seeds, %d blocks of %d,
                                   %d evaluation matches, %s-minute matches (under a minute)
              --out DIR            output folder (default results)
            """, d.seeds(), d.blocks(), d.trainPerBlock(), d.evalMatches(), d.minutes(), q.seeds(), q.blocks(),
                q.trainPerBlock(), q.evalMatches(), q.minutes());
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        // The charts are pictures, drawn without a display.
        Headless.ensure();
        Options o = Options.parse(name(), args, Set.of("variants", "seeds", "blocks", "train-per-block",
                "eval-matches", "minutes", "seed", "threads", "out", "opponent"), Set.of("quick", "quiet", "ladder"));
        o.noPositional();
        ExperimentConfig base = o.flag("quick") ? ExperimentConfig.quick() : ExperimentConfig.defaults();
        List<Variant> variants = base.variants();
        if (o.has("variants")) {
            variants = parseVariants(o.string("variants", ""));
        }
        ExperimentConfig c = new ExperimentConfig(variants,
                (int) o.integer("seeds", base.seeds(), 1, 1000),
                (int) o.integer("blocks", base.blocks(), 1, 10_000),
                (int) o.integer("train-per-block", base.trainPerBlock(), 1, 100_000),
                (int) o.integer("eval-matches", base.evalMatches(), 1, 100_000),
                o.minutes(base.minutes()),
                o.integer("seed", base.seed(), Long.MIN_VALUE, Long.MAX_VALUE))
                .with(Teams.spec("opponent", o.string("opponent", ExperimentConfig.DEFAULT_OPPONENT)), o.flag("ladder"));
        int threads = (int) o.integer("threads", Runtime.getRuntime().availableProcessors(), 1, 1024);
        Path dir = o.folder("out", "results");
        Progress progress = new Progress(err, o.flag("quiet"));
        // Written after the last match: a folder in their place is refused before the first (a
        // --out that is a file the runner refuses in words of its own).
        if (Files.isDirectory(dir)) {
            for (String f : new String[] {"learning-curve.png", "goal-difference.png", "knowledge.png", "summary.md",
                "ladder.png"}) {
                ExperimentRunner.requireWritableFile(dir.resolve(f));
            }
        }
        ExperimentRunner runner = new ExperimentRunner(c, dir, threads, progress::show, Recorder::record);
        List<ResultRow> rows = runner.run();
        progress.done();
        List<String> names = new ArrayList<>();
        for (Variant v : variants) {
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
        String md = Summary.markdown(rows, names, c);
        Summary.write(dir.resolve("summary.md"), md);
        out.print(Summary.table(main, names));
        out.printf(Locale.ROOT, "results in %s (%.0f s)%n", dir, progress.elapsed());
        return 0;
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
