package qsoccer.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import qsoccer.io.AtomicFiles;
import qsoccer.policy.Lineups;

/**
 * The experiment's summary (summary.md and the final table on stdout): first the finding in
 * plain sentences (how each team stands against the opponent, whether any variant beats it,
 * which differences are clear over the seeds), then per team at the last block the win/draw/loss
 * rates with 95 % Wilson intervals pooled over seeds, the goal difference and shots per match
 * with a t interval over seeds, the knowledge, whether the thesis's ordering holds in this run,
 * and, with the ladder, the table against each level of the rule team.
 */
public final class Summary {
    private Summary() {}

    /**
     * How far from zero an interval's end must be to count: the per-seed figures are ratios of
     * small counts, and two seeds with the same difference can differ in the last bits (1/6 taken
     * as 0.16666666666666674 and 0.16666666666666663).
     */
    static final double TOLERANCE = 1e-9;

    /** The rows of one opponent (results.csv holds the ladder's rungs too). */
    public static List<ResultRow> against(List<ResultRow> rows, String opponent) {
        return rows.stream().filter(r -> r.opponent().equals(opponent)).toList();
    }

    /** Whether an interval has no width to judge a spread by (every seed gave the same figure). */
    static boolean flat(Stats.Interval i) {
        return !(i.high() - i.low() > TOLERANCE);
    }

    /** Whether an interval of a difference is clear of zero (and not flat). */
    static boolean clear(Stats.Interval i) {
        return !flat(i) && (i.low() > TOLERANCE || i.high() < -TOLERANCE);
    }

    /** One variant's line. */
    record Line(String variant, int matches, Stats.Interval win, Stats.Interval draw, Stats.Interval loss,
                Stats.Interval goalDiff, double knowledge, double meanGoalDiffOverBlocks, double meanPointsOverBlocks,
                double shotsFor, double shotsAgainst, double goalsFor) {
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
            long shotsFor = 0;
            long shotsAgainst = 0;
            long goalsFor = 0;
            for (int i = 0; i < at.size(); i++) {
                ResultRow r = at.get(i);
                w += r.wins();
                d += r.draws();
                l += r.losses();
                gd[i] = (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches());
                know += r.knowledge();
                shotsFor += r.shotsFor();
                shotsAgainst += r.shotsAgainst();
                goalsFor += r.goalsFor();
            }
            int n = w + d + l;
            List<ResultRow> all = rows.stream().filter(r -> r.variant().equals(v)).toList();
            double gdAll = all.stream().mapToDouble(r -> (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches()))
                    .average().orElse(Double.NaN);
            double pointsAll = all.stream().mapToDouble(Summary::score).average().orElse(Double.NaN);
            int perMatch = Math.max(1, n);
            out.add(new Line(v, n, Stats.wilson(w, n), Stats.wilson(d, n), Stats.wilson(l, n), Stats.meanInterval(gd),
                    know / at.size(), gdAll, pointsAll, (double) shotsFor / perMatch, (double) shotsAgainst / perMatch,
                    (double) goalsFor / perMatch));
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

    /** The summary: the finding, the table, the thesis's verdict and, with the ladder, the ladder. */
    public static String markdown(List<ResultRow> allRows, List<String> variants, ExperimentConfig c) {
        List<ResultRow> rows = against(allRows, c.opponent());
        List<String> names = new ArrayList<>(variants);
        names.add("rule");
        names.add("random");
        List<Line> ls = lines(rows, names);
        StringBuilder sb = new StringBuilder();
        sb.append("# qsoccer experiment summary\n\n");
        sb.append(finding(ls, rows, variants, c)).append("\n\n");
        sb.append(String.format(Locale.ROOT, "%d seeds, %d blocks of %d training matches, %d evaluation matches after each "
                + "block, %s-minute matches, run seed %d. Each team trains against and is evaluated against %s; `rule` "
                + "and `random` are the reference teams (no learning).%n%n", c.seeds(), c.blocks(), c.trainPerBlock(),
                c.evalMatches(), trim(c.minutes()), c.seed(), opponentName(c.opponent())));
        sb.append("At the last block (95 % intervals: Wilson for rates pooled over seeds, t over seeds for goal difference):\n\n");
        sb.append("| team | matches | win | draw | loss | goal difference / match | shots / match | knowledge |\n");
        sb.append("|---|---|---|---|---|---|---|---|\n");
        for (Line l : ls) {
            sb.append(String.format(Locale.ROOT, "| %s | %d | %s | %s | %s | %s | %.1f - %.1f | %s |%n", l.variant(),
                    l.matches(), rate(l.win()), rate(l.draw()), rate(l.loss()), goalDifference(l.goalDiff(), c.seeds()),
                    l.shotsFor(), l.shotsAgainst(), knowledge(l, "%,.0f")));
        }
        sb.append('\n').append(verdict(ls, rows)).append('\n');
        if (c.ladder()) {
            sb.append('\n').append(Ladder.markdown(allRows, variants, List.of("rule", "random"), ExperimentConfig.LADDER, c));
        }
        return sb.toString();
    }

    /** A goal difference per match with its t interval over seeds ("one seed: no interval" for one). */
    static String goalDifference(Stats.Interval gd, int seeds) {
        return seeds < 2 ? String.format(Locale.ROOT, "%+.2f (one seed: no interval)", gd.mean())
                : String.format(Locale.ROOT, "%+.2f [%+.2f, %+.2f]", gd.mean(), gd.low(), gd.high());
    }

    /** The opponent in words, for the summary. */
    static String opponentName(String opponent) {
        if (opponent.equals("rule")) {
            return "the full rule-based team (`rule`)";
        }
        if (opponent.equals("random")) {
            return "the random team (`random`)";
        }
        double p = qsoccer.policy.RuleLevel.parse(opponent).noise();
        return String.format(Locale.ROOT, "`%s`, the rule-based team with %.0f %% of its outfield decisions made at random",
                opponent, 100 * p);
    }

    /**
     * The finding in plain sentences: how each learning variant stands against the opponent at the
     * last block, whether any beats it (wins more than it loses, with a goal-difference interval
     * above zero), which variants are no better than random play, and which differences between
     * variants are clear over the seeds (per-seed goal difference over the blocks).
     */
    static String finding(List<Line> ls, List<ResultRow> rows, List<String> variants, ExperimentConfig c) {
        List<Line> learners = ls.stream().filter(l -> variants.contains(l.variant())).toList();
        Line random = find(ls, "random");
        Line rule = find(ls, "rule");
        String opp = "`" + c.opponent() + "`";
        StringBuilder sb = new StringBuilder("**Finding.** ");
        List<String> beat = new ArrayList<>();
        List<String> ahead = new ArrayList<>();
        for (Line l : learners) {
            boolean moreWins = l.win().mean() > l.loss().mean();
            boolean above = c.seeds() >= 2 ? !flat(l.goalDiff()) && l.goalDiff().low() > TOLERANCE : l.goalDiff().mean() > 0;
            if (moreWins && above) {
                beat.add(l.variant());
            } else if (moreWins) {
                ahead.add(l.variant());
            }
        }
        if (learners.isEmpty()) {
            sb.append("No learning variant ran. ");
        } else if (beat.isEmpty()) {
            double minLoss = learners.stream().mapToDouble(l -> l.loss().mean()).min().orElse(0);
            double maxLoss = learners.stream().mapToDouble(l -> l.loss().mean()).max().orElse(0);
            sb.append(String.format(Locale.ROOT, "No learning variant beats %s: at the last block %s %.0f%s %% of "
                    + "%s matches%s", opp, learners.size() == 1 ? "it loses" : "they lose", 100 * minLoss,
                    learners.size() == 1 || Math.round(100 * minLoss) == Math.round(100 * maxLoss) ? ""
                            : "-" + Math.round(100 * maxLoss), learners.size() == 1 ? "its" : "their",
                    references(rule, random)));
            sb.append(ahead.isEmpty() ? ". " : ". " + names(ahead) + (ahead.size() == 1 ? " wins" : " win")
                    + " more than " + (ahead.size() == 1 ? "it loses" : "they lose") + ", but not clearly over the seeds. ");
        } else {
            sb.append(names(beat)).append(beat.size() == 1 ? " beats " : " beat ").append(opp)
                    .append(": more wins than losses, and a goal difference per match above zero over the seeds. ");
        }
        if (random != null) {
            // Not clearly better than random play: the random team's mean is not below the interval.
            List<String> noBetter = new ArrayList<>();
            for (Line l : learners) {
                double low = c.seeds() >= 2 ? l.goalDiff().low() : l.goalDiff().mean();
                if (low <= random.goalDiff().mean() + TOLERANCE) {
                    noBetter.add(l.variant());
                }
            }
            if (!noBetter.isEmpty()) {
                boolean all = noBetter.size() == learners.size() && learners.size() > 1;
                sb.append(String.format(Locale.ROOT, "%s clearly better than random play (the random team's "
                        + "%+.2f goals per match is within or above %s goal-difference interval). ",
                        all ? "None of them is" : names(noBetter) + (noBetter.size() == 1 ? " is not"
                                : " are not"), random.goalDiff().mean(), noBetter.size() == 1 ? "its" : "their"));
            }
        }
        if (rule != null && !c.opponent().equals("rule")) {
            sb.append(String.format(Locale.ROOT, "The full rule team scores %+.2f goals per match against %s. ",
                    rule.goalDiff().mean(), opp));
        }
        sb.append(clearDifferences(rows, learners, c.seeds()));
        return sb.toString().strip();
    }

    /** Team names as the summary writes them in a sentence: `a`, `b` and `c`. */
    static String names(List<String> teams) {
        List<String> q = teams.stream().map(t -> "`" + t + "`").toList();
        return q.size() <= 1 ? String.join("", q)
                : String.join(", ", q.subList(0, q.size() - 1)) + " and " + q.get(q.size() - 1);
    }

    /** The reference teams' share of lost matches, in brackets, for the finding's first sentence. */
    private static String references(Line rule, Line random) {
        List<String> parts = new ArrayList<>();
        if (rule != null) {
            parts.add(String.format(Locale.ROOT, "the full rule team %.0f %%", 100 * rule.loss().mean()));
        }
        if (random != null) {
            parts.add(String.format(Locale.ROOT, "the random team %.0f %%", 100 * random.loss().mean()));
        }
        return parts.isEmpty() ? "" : " (" + String.join(", ", parts) + ")";
    }

    /** Which pairs of learning variants differ clearly over the seeds, best first. */
    static String clearDifferences(List<ResultRow> rows, List<Line> learners, int seeds) {
        if (learners.size() < 2) {
            return "";
        }
        if (seeds < 2) {
            return "With one seed no difference between variants can be told from chance.";
        }
        List<Line> byGoals = new ArrayList<>(learners);
        byGoals.sort((a, b) -> Double.compare(b.meanGoalDiffOverBlocks(), a.meanGoalDiffOverBlocks()));
        List<String> clear = new ArrayList<>();
        for (int i = 0; i < byGoals.size(); i++) {
            for (int j = i + 1; j < byGoals.size(); j++) {
                Stats.Interval d = Stats.meanInterval(perSeedDifference(rows, byGoals.get(i).variant(),
                        byGoals.get(j).variant()));
                if (clear(d)) {
                    clear.add(String.format(Locale.ROOT, "%s ahead of %s (%+.2f [%+.2f, %+.2f])", byGoals.get(i).variant(),
                            byGoals.get(j).variant(), d.mean(), d.low(), d.high()));
                }
            }
        }
        if (clear.isEmpty()) {
            return "No difference between the learning variants is clear of the spread over seeds.";
        }
        int pairs = byGoals.size() * (byGoals.size() - 1) / 2;
        return "Clear over the seeds (per-seed goal difference per match over the blocks, 95 % t interval): "
                + String.join("; ", clear) + (clear.size() < pairs ? "; the other differences are within the spread."
                        : ".");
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
     * faster than decomposition alone or transfer alone and gathers more knowledge. The variants
     * train on the same seeds, so each comparison is made seed by seed: the per-seed difference in
     * goal difference per match over the blocks (the area under the learning curve) and in
     * knowledge at the last block get a t interval, and a difference counts only when its interval
     * is clear of zero. The share of points (win 1, draw 1/2) is reported beside them.
     */
    static String verdict(List<Line> ls, List<ResultRow> rows) {
        Line p = find(ls, "proposed");
        Line d = find(ls, "decomposition");
        Line t = find(ls, "transfer");
        if (p == null || d == null || t == null) {
            return "The thesis's ordering (proposed ahead of decomposition and of transfer) needs those three variants; "
                    + "this run did not include all of them.";
        }
        String figures = String.format(Locale.ROOT,
                "share of points over the blocks (win 1, draw 1/2) %.1f %% (proposed) vs %.1f %% (decomposition) and %.1f %% (transfer); "
                        + "mean goal difference per match %+.2f vs %+.2f and %+.2f; knowledge at the end %,.0f vs %,.0f and %,.0f",
                100 * p.meanPointsOverBlocks(), 100 * d.meanPointsOverBlocks(), 100 * t.meanPointsOverBlocks(),
                p.meanGoalDiffOverBlocks(), d.meanGoalDiffOverBlocks(), t.meanGoalDiffOverBlocks(), p.knowledge(),
                d.knowledge(), t.knowledge());
        double[] gD = perSeedDifference(rows, "proposed", "decomposition");
        double[] gT = perSeedDifference(rows, "proposed", "transfer");
        double[] kD = perSeedKnowledgeDifference(rows, "proposed", "decomposition");
        double[] kT = perSeedKnowledgeDifference(rows, "proposed", "transfer");
        if (gD.length < 2 || gT.length < 2) {
            return "The thesis's ordering cannot be judged with one seed (" + figures + "): a difference counts only "
                    + "when it is clear of the spread over seeds.";
        }
        boolean faster = clearlyAbove(gD) && clearlyAbove(gT);
        boolean moreKnowledge = clearlyAbove(kD) && clearlyAbove(kT);
        String head;
        if (faster && moreKnowledge) {
            head = "The thesis's ordering holds in this run: over the seeds the proposed technique is clearly ahead of "
                    + "decomposition alone and of transfer alone, and clearly gathered more knowledge";
        } else if (faster) {
            head = "Over the seeds the proposed technique is clearly ahead of decomposition alone and of transfer alone, "
                    + "but its knowledge is not clearly the largest, so the thesis's ordering holds only in part";
        } else if (moreKnowledge) {
            head = "The thesis's ordering is not shown: the proposed technique clearly gathered more knowledge, but it is "
                    + "not clearly ahead of both decomposition alone and transfer alone";
        } else {
            head = "The thesis's ordering is not shown in this run: the proposed technique is neither clearly ahead of "
                    + "both decomposition alone and transfer alone nor clearly the one with the most knowledge";
        }
        return head + " (" + figures + "). " + margins(rows) + " " + knowledgeMargins(kD, kT);
    }

    private static boolean clearlyAbove(double[] perSeed) {
        Stats.Interval i = Stats.meanInterval(perSeed);
        return clear(i) && i.low() > 0;
    }

    /** The sentence on the proposed technique's knowledge against decomposition's and transfer's. */
    static String knowledgeMargins(double[] kD, double[] kT) {
        Stats.Interval vsD = Stats.meanInterval(kD);
        Stats.Interval vsT = Stats.meanInterval(kT);
        return String.format(Locale.ROOT, "Knowledge, per-seed difference at the last block: proposed minus "
                + "decomposition %+,.0f [%+,.0f, %+,.0f] (%s), minus transfer %+,.0f [%+,.0f, %+,.0f] (%s).",
                vsD.mean(), vsD.low(), vsD.high(), judged(vsD), vsT.mean(), vsT.low(), vsT.high(), judged(vsT));
    }

    private static String judged(Stats.Interval i) {
        return flat(i) ? "no spread to judge by" : clear(i) ? "clear" : "within the spread over seeds";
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
        boolean flatD = flat(vsD);
        boolean flatT = flat(vsT);
        boolean clearD = clear(vsD);
        boolean clearT = clear(vsT);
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

    /** For each seed that both variants ran: a's knowledge at its last block minus b's. */
    static double[] perSeedKnowledgeDifference(List<ResultRow> rows, String a, String b) {
        return perSeed(rows, a, b, Summary::lastKnowledge);
    }

    private static double lastKnowledge(List<ResultRow> rows, String variant, int seed) {
        return rows.stream().filter(r -> r.variant().equals(variant) && r.seed() == seed)
                .max(java.util.Comparator.comparingInt(ResultRow::block)).map(ResultRow::knowledge).orElse(0);
    }

    /** For each seed that both variants ran: a's mean goal difference per match over its blocks minus b's. */
    static double[] perSeedDifference(List<ResultRow> rows, String a, String b) {
        return perSeed(rows, a, b, Summary::meanGoalDiff);
    }

    /** A figure of one variant's seed, from the rows. */
    private interface SeedFigure {
        double of(List<ResultRow> rows, String variant, int seed);
    }

    /** For each seed that both variants ran, in order: the figure of a's minus b's. */
    private static double[] perSeed(List<ResultRow> rows, String a, String b, SeedFigure f) {
        return rows.stream().filter(r -> r.variant().equals(a)).mapToInt(ResultRow::seed).distinct().sorted()
                .filter(seed -> rows.stream().anyMatch(r -> r.variant().equals(b) && r.seed() == seed))
                .mapToDouble(seed -> f.of(rows, a, seed) - f.of(rows, b, seed)).toArray();
    }

    private static double meanGoalDiff(List<ResultRow> rows, String variant, int seed) {
        return rows.stream().filter(r -> r.variant().equals(variant) && r.seed() == seed)
                .mapToDouble(r -> (double) (r.goalsFor() - r.goalsAgainst()) / Math.max(1, r.matches()))
                .average().orElse(Double.NaN);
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
