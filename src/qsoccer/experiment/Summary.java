package qsoccer.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import qsoccer.io.AtomicFiles;
import qsoccer.policy.Lineups;

/**
 * The experiment's summary table (summary.md and the final table on stdout): per variant at the
 * last block, the win/draw/loss rates with 95 % Wilson intervals pooled over seeds, the goal
 * difference per match with a t interval over seeds, the knowledge, and a sentence on whether
 * the thesis's ordering holds in this run.
 */
public final class Summary {
    private Summary() {}

    /** One variant's line. */
    record Line(String variant, int matches, Stats.Interval win, Stats.Interval draw, Stats.Interval loss,
                Stats.Interval goalDiff, double knowledge, double meanGoalDiffOverBlocks, double meanPointsOverBlocks) {
    }

    static List<Line> lines(List<ResultRow> rows, List<String> names) {
        List<Line> out = new ArrayList<>();
        for (String v : names) {
            int last = rows.stream().filter(r -> r.variant().equals(v)).mapToInt(ResultRow::block).max().orElse(-1);
            if (last < 0) {
                continue;
            }
            List<ResultRow> at = rows.stream().filter(r -> r.variant().equals(v) && r.block() == last).toList();
            int w = 0;
            int d = 0;
            int l = 0;
            double[] gd = new double[at.size()];
            double know = 0;
            for (int i = 0; i < at.size(); i++) {
                ResultRow r = at.get(i);
                w += r.wins();
                d += r.draws();
                l += r.losses();
                gd[i] = (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches());
                know += r.knowledge();
            }
            int n = w + d + l;
            List<ResultRow> all = rows.stream().filter(r -> r.variant().equals(v)).toList();
            double gdAll = all.stream().mapToDouble(r -> (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches()))
                    .average().orElse(Double.NaN);
            double pointsAll = all.stream().mapToDouble(Summary::score).average().orElse(Double.NaN);
            out.add(new Line(v, n, Stats.wilson(w, n), Stats.wilson(d, n), Stats.wilson(l, n), Stats.meanInterval(gd),
                    know / at.size(), gdAll, pointsAll));
        }
        return out;
    }

    /**
     * The share of the points available that a row's team took (a win 1, a draw 1/2): less noisy
     * than the win rate alone when wins are rare.
     */
    static double score(ResultRow r) {
        return r.matches() == 0 ? 0 : (r.wins() + 0.5 * r.draws()) / r.matches();
    }

    /** The markdown table and verdict. */
    public static String markdown(List<ResultRow> rows, List<String> variants, ExperimentConfig c) {
        List<String> names = new ArrayList<>(variants);
        names.add("rule");
        names.add("random");
        List<Line> ls = lines(rows, names);
        StringBuilder sb = new StringBuilder();
        sb.append("# qsoccer experiment summary\n\n");
        sb.append(String.format(Locale.ROOT, "%d seeds, %d blocks of %d training matches, %d evaluation matches after each "
                + "block, %s-minute matches, run seed %d. Each team plays the rule-based team; `rule` and `random` are "
                + "the reference teams (no learning).%n%n", c.seeds(), c.blocks(), c.trainPerBlock(), c.evalMatches(),
                trim(c.minutes()), c.seed()));
        sb.append("At the last block (95 % intervals: Wilson for rates pooled over seeds, t over seeds for goal difference):\n\n");
        sb.append("| team | matches | win | draw | loss | goal difference / match | knowledge |\n");
        sb.append("|---|---|---|---|---|---|---|\n");
        for (Line l : ls) {
            // One seed gives no spread to take a t interval of.
            String gd = c.seeds() < 2 ? String.format(Locale.ROOT, "%+.2f (one seed: no interval)", l.goalDiff().mean())
                    : String.format(Locale.ROOT, "%+.2f [%+.2f, %+.2f]", l.goalDiff().mean(), l.goalDiff().low(),
                            l.goalDiff().high());
            sb.append(String.format(Locale.ROOT, "| %s | %d | %s | %s | %s | %s | %s |%n", l.variant(),
                    l.matches(), rate(l.win()), rate(l.draw()), rate(l.loss()), gd, knowledge(l, "%,.0f")));
        }
        sb.append('\n').append(verdict(ls, rows)).append('\n');
        return sb.toString();
    }

    /** The plain-text table for stdout. */
    public static String table(List<ResultRow> rows, List<String> variants) {
        List<String> names = new ArrayList<>(variants);
        names.add("rule");
        names.add("random");
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%-22s %7s %6s %6s %6s %8s %10s%n", "team", "matches", "win", "draw", "loss",
                "GD/match", "knowledge"));
        for (Line l : lines(rows, names)) {
            sb.append(String.format(Locale.ROOT, "%-22s %7d %5.1f%% %5.1f%% %5.1f%% %+8.2f %10s%n", l.variant(), l.matches(),
                    100 * l.win().mean(), 100 * l.draw().mean(), 100 * l.loss().mean(), l.goalDiff().mean(),
                    knowledge(l, "%.0f")));
        }
        return sb.toString();
    }

    /** A learner team's knowledge; the reference teams learn nothing and have none ("-"). */
    private static String knowledge(Line l, String format) {
        return Lineups.isWord(l.variant()) ? "-"
                : String.format(Locale.ROOT, format, l.knowledge());
    }

    /**
     * Whether the thesis's claim holds here: the proposed technique learns to beat the rule team
     * faster than decomposition alone or transfer alone (judged on the share of points taken over
     * all blocks, a win 1 and a draw 1/2, the area under the learning curve; the goal difference
     * breaks a tie) and gathers more knowledge. A second sentence says whether the margins stand
     * out from the spread over seeds: the variants train on the same seeds, so the per-seed
     * differences in goal difference per match over the blocks get a t interval, and a margin is
     * clear only when its interval excludes 0. Points alone can mislead when wins are rare.
     */
    static String verdict(List<Line> ls, List<ResultRow> rows) {
        Line p = find(ls, "proposed");
        Line d = find(ls, "decomposition");
        Line t = find(ls, "transfer");
        if (p == null || d == null || t == null) {
            return "The thesis's ordering (proposed ahead of decomposition and of transfer) needs those three variants; "
                    + "this run did not include all of them.";
        }
        boolean faster = better(p, d) && better(p, t);
        boolean moreKnowledge = p.knowledge() > d.knowledge() && p.knowledge() > t.knowledge();
        String figures = String.format(Locale.ROOT,
                "share of points over the blocks (win 1, draw 1/2) %.1f %% (proposed) vs %.1f %% (decomposition) and %.1f %% (transfer); "
                        + "mean goal difference per match %+.2f vs %+.2f and %+.2f; knowledge at the end %,.0f vs %,.0f and %,.0f",
                100 * p.meanPointsOverBlocks(), 100 * d.meanPointsOverBlocks(), 100 * t.meanPointsOverBlocks(),
                p.meanGoalDiffOverBlocks(), d.meanGoalDiffOverBlocks(), t.meanGoalDiffOverBlocks(), p.knowledge(),
                d.knowledge(), t.knowledge());
        String head;
        if (faster && moreKnowledge) {
            head = "In this run the thesis's ordering holds: the proposed technique learned faster than decomposition "
                    + "alone and transfer alone, and gathered more knowledge";
        } else if (faster) {
            head = "In this run the proposed technique learned faster than decomposition alone and transfer alone, "
                    + "but did not gather the most knowledge";
        } else {
            head = "In this run the thesis's ordering does not hold: the proposed technique did not learn faster than "
                    + "both decomposition alone and transfer alone";
        }
        return head + " (" + figures + "). " + margins(rows);
    }

    /** The sentence on the proposed technique's margins over decomposition and transfer. */
    static String margins(List<ResultRow> rows) {
        double[] dD = perSeedDifference(rows, "proposed", "decomposition");
        double[] dT = perSeedDifference(rows, "proposed", "transfer");
        if (dD.length < 2 || dT.length < 2) {
            return "With fewer than two seeds the margins cannot be told from the spread over seeds.";
        }
        Stats.Interval vsD = Stats.meanInterval(dD);
        Stats.Interval vsT = Stats.meanInterval(dT);
        // Every seed giving the very same difference (a tiny run, where goal differences take few
        // values) makes an interval of zero width: no spread to judge a margin by, so not clear.
        boolean flatD = vsD.low() == vsD.high();
        boolean flatT = vsT.low() == vsT.high();
        boolean clearD = !flatD && (vsD.low() > 0 || vsD.high() < 0);
        boolean clearT = !flatT && (vsT.low() > 0 || vsT.high() < 0);
        String how = clearD && clearT ? "Both margins are clear over the seeds"
                : clearD || clearT ? "One margin is clear over the seeds, the other " + (flatD || flatT
                        ? "cannot be judged" : "within their spread")
                : flatD || flatT ? "Neither margin is clear over the seeds"
                : "Both margins are within the spread over seeds";
        return String.format(Locale.ROOT, "%s (per-seed difference in goal difference per match over the blocks, "
                + "95 %% t interval: proposed minus decomposition %+.2f [%+.2f, %+.2f], minus transfer %+.2f [%+.2f, %+.2f])%s",
                how, vsD.mean(), vsD.low(), vsD.high(), vsT.mean(), vsT.low(), vsT.high(), flatD || flatT
                        ? ". An interval of zero width means that every seed gave the same difference: too few seeds"
                                + " or matches to judge the spread by."
                        : ".");
    }

    /** For each seed that both variants ran: a's mean goal difference per match over its blocks minus b's. */
    static double[] perSeedDifference(List<ResultRow> rows, String a, String b) {
        return rows.stream().filter(r -> r.variant().equals(a)).mapToInt(ResultRow::seed).distinct().sorted()
                .filter(seed -> rows.stream().anyMatch(r -> r.variant().equals(b) && r.seed() == seed))
                .mapToDouble(seed -> meanGoalDiff(rows, a, seed) - meanGoalDiff(rows, b, seed)).toArray();
    }

    private static double meanGoalDiff(List<ResultRow> rows, String variant, int seed) {
        return rows.stream().filter(r -> r.variant().equals(variant) && r.seed() == seed)
                .mapToDouble(r -> (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches()))
                .average().orElse(Double.NaN);
    }

    private static boolean better(Line a, Line b) {
        if (a.meanPointsOverBlocks() != b.meanPointsOverBlocks()) {
            return a.meanPointsOverBlocks() > b.meanPointsOverBlocks();
        }
        return a.meanGoalDiffOverBlocks() > b.meanGoalDiffOverBlocks();
    }

    private static Line find(List<Line> ls, String name) {
        return ls.stream().filter(l -> l.variant().equals(name)).findFirst().orElse(null);
    }

    private static String rate(Stats.Interval i) {
        return String.format(Locale.ROOT, "%.1f %% [%.1f, %.1f]", 100 * i.mean(), 100 * i.low(), 100 * i.high());
    }

    private static String trim(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }

    /** Writes summary.md atomically. */
    public static void write(Path file, String markdown) {
        AtomicFiles.writeText(file, w -> w.append(markdown));
    }
}
