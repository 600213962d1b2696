package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

/** The summary's finding, its verdict on the thesis's ordering and its interval rules. */
class SummaryTest {
    /** A row of 10 evaluation matches with this goal difference (all draws or losses). */
    private static ResultRow row(String variant, int seed, int block, int goalsFor, int goalsAgainst) {
        return new ResultRow(variant, "rule", seed, block, 10 * block, 0, 2, 8, goalsFor, goalsAgainst, 0, 0, 100, 50, 0.1, 0.5);
    }

    private static List<ResultRow> rows(int[] proposedAgainst, int[] decompositionAgainst, int[] transferAgainst) {
        List<ResultRow> rows = new ArrayList<>();
        for (int seed = 1; seed <= proposedAgainst.length; seed++) {
            for (int block = 1; block <= 2; block++) {
                rows.add(row("proposed", seed, block, 0, proposedAgainst[seed - 1]));
                rows.add(row("decomposition", seed, block, 0, decompositionAgainst[seed - 1]));
                rows.add(row("transfer", seed, block, 0, transferAgainst[seed - 1]));
            }
        }
        return rows;
    }

    @Test
    void perSeedDifferencesPairTheSeeds() {
        List<ResultRow> rs = rows(new int[] {10, 20, 30}, new int[] {20, 20, 40}, new int[] {10, 10, 10});
        assertArrayEquals(new double[] {1.0, 0.0, 1.0}, Summary.perSeedDifference(rs, "proposed", "decomposition"), 1e-12);
        assertArrayEquals(new double[] {0.0, -1.0, -2.0}, Summary.perSeedDifference(rs, "proposed", "transfer"), 1e-12);
    }

    @Test
    void aMarginWithinTheSpreadOverSeedsIsCalledSo() {
        // proposed concedes 1 or 1.5 goals per match fewer than decomposition on every seed
        // (clear), and against transfer it is ahead on seeds 1 and 4 and behind on seeds 2 and 3
        // (not clear).
        List<ResultRow> rs = rows(new int[] {10, 20, 30, 40}, new int[] {20, 35, 40, 55}, new int[] {30, 10, 20, 50});
        String s = Summary.margins(rs);
        assertTrue(s.startsWith("One margin is clear over the seeds, the other within their spread"), s);
        assertTrue(s.contains("proposed minus decomposition +1.25 [+0.79, +1.71]"), s);
    }

    @Test
    void seedsThatGiveTheVerySameDifferenceLeaveNoSpreadToJudgeBy() {
        // proposed concedes exactly 1 goal per match fewer than decomposition on every seed: an
        // interval of zero width, which a tiny run gives by chance, is not taken for a clear margin.
        List<ResultRow> rs = rows(new int[] {10, 20, 30, 40}, new int[] {20, 30, 40, 50}, new int[] {30, 10, 20, 50});
        String s = Summary.margins(rs);
        assertTrue(s.startsWith("Neither margin is clear over the seeds"), s);
        assertTrue(s.contains("proposed minus decomposition +1.00 [+1.00, +1.00]"), s);
        assertTrue(s.endsWith("too few seeds or matches to judge the spread by."), s);
    }

    @Test
    void oneSeedCannotTellAMarginFromNoise() {
        List<ResultRow> rs = rows(new int[] {10}, new int[] {20}, new int[] {30});
        assertTrue(Summary.margins(rs).startsWith("With fewer than two seeds"), Summary.margins(rs));
    }

    @Test
    void aZeroWidthIntervalFromFloatingPointIsNotAClearMargin() {
        // Two seeds whose differences are both 1/6, once computed as 0.16666666666666674 and once
        // as 0.16666666666666663 (ratios of small counts): an interval of no real width.
        double[] diffs = {0.16666666666666674, 0.16666666666666663};
        Stats.Interval i = Stats.meanInterval(diffs);
        assertTrue(i.high() > i.low(), "not exactly flat");
        assertTrue(Summary.flat(i));
        assertFalse(Summary.clear(i));
        // The same through margins(): 6 evaluation matches a block, proposed one goal ahead of
        // decomposition on each seed, written so that the two seeds round differently.
        List<ResultRow> rs = new ArrayList<>();
        for (int seed = 1; seed <= 2; seed++) {
            int shift = seed == 1 ? 0 : 6;
            rs.add(new ResultRow("proposed", "rule", seed, 1, 3, 0, 3, 3, 1 + shift, 7 + shift, 0, 0, 10, 5, 0.1, 0.5));
            rs.add(new ResultRow("decomposition", "rule", seed, 1, 3, 0, 3, 3, shift, 7 + shift, 0, 0, 10, 5, 0.1, 0.5));
            rs.add(new ResultRow("transfer", "rule", seed, 1, 3, 0, 3, 3, seed, 7, 0, 0, 10, 5, 0.1, 0.5));
        }
        double[] d = Summary.perSeedDifference(rs, "proposed", "decomposition");
        assertEquals(1.0 / 6, d[0], 1e-12);
        assertEquals(1.0 / 6, d[1], 1e-12);
        String s = Summary.margins(rs);
        assertTrue(s.startsWith("Neither margin is clear over the seeds"), s);
        assertTrue(s.contains("proposed minus decomposition +0.17 [+0.17, +0.17]"), s);
    }

    /** Rows of two blocks for three variants, each with its own knowledge per seed. */
    private static List<ResultRow> knowledgeRows(int[] proposed, int[] decomposition, int[] transfer) {
        List<ResultRow> rows = new ArrayList<>();
        for (int seed = 1; seed <= proposed.length; seed++) {
            for (int block = 1; block <= 2; block++) {
                rows.add(new ResultRow("proposed", "rule", seed, block, 10 * block, 0, 2, 8, 0, 20, 0, 0,
                        proposed[seed - 1], 50, 0.1, 0.5));
                rows.add(new ResultRow("decomposition", "rule", seed, block, 10 * block, 0, 2, 8, 0, 20, 0, 0,
                        decomposition[seed - 1], 50, 0.1, 0.5));
                rows.add(new ResultRow("transfer", "rule", seed, block, 10 * block, 0, 2, 8, 0, 20, 0, 0,
                        transfer[seed - 1], 50, 0.1, 0.5));
            }
        }
        return rows;
    }

    @Test
    void moreKnowledgeOnlyWhenItIsClearOfTheSpreadOverSeeds() {
        // 203,076 against 203,065 on average, but the per-seed differences (+211, -189) straddle 0.
        List<ResultRow> close = knowledgeRows(new int[] {203_276, 202_876}, new int[] {203_065, 203_065},
                new int[] {60_000, 61_000});
        List<String> variants = List.of("proposed", "decomposition", "transfer");
        String v = Summary.verdict(Summary.lines(close, variants), close);
        assertTrue(v.startsWith("The thesis's ordering is not shown"), v);
        assertTrue(v.contains("proposed minus decomposition +11 [-2,530, +2,552] (within the spread over seeds)"), v);
        assertTrue(v.contains("minus transfer +142,576"), v);
        assertTrue(v.contains("(clear)"), v);
        // Ahead on knowledge on every seed by a margin the spread does not cover: clear.
        List<ResultRow> ahead = knowledgeRows(new int[] {5_000, 5_200, 5_100}, new int[] {4_000, 4_100, 4_050},
                new int[] {1_000, 1_100, 1_050});
        v = Summary.verdict(Summary.lines(ahead, variants), ahead);
        assertTrue(v.startsWith("The thesis's ordering is not shown: the proposed technique clearly gathered more"
                + " knowledge"), v);
    }

    @Test
    void theFindingComesFirstAndSaysWhetherAnyVariantBeatsTheOpponent() {
        List<ResultRow> rs = new ArrayList<>();
        for (int seed = 1; seed <= 3; seed++) {
            // proposed: 6 won, 3 drawn, 1 lost, +1 goal a match on every seed, give or take.
            rs.add(new ResultRow("proposed", "rule", seed, 1, 10, 6, 3, 1, 12 + seed, 2, 30, 20, 100, 50, 0.1, 0.5));
            rs.add(new ResultRow("plain", "rule", seed, 1, 10, 0, 2, 8, 0, 31 + seed, 5, 40, 100, 50, Double.NaN,
                    Double.NaN));
            rs.add(new ResultRow("rule", "rule", seed, 0, 0, 1, 8, 1, 2, 2, 20, 20, 0, 0, Double.NaN, Double.NaN));
            rs.add(new ResultRow("random", "rule", seed, 0, 0, 0, 1, 9, 0, 30 + seed, 80, 30, 0, 0, Double.NaN,
                    Double.NaN));
        }
        ExperimentConfig c = new ExperimentConfig(List.of(qsoccer.learn.Variant.PROPOSED, qsoccer.learn.Variant.PLAIN),
                3, 1, 10, 10, 10, 1);
        String md = Summary.markdown(rs, List.of("proposed", "plain"), c);
        String[] lines = md.split("\n");
        assertEquals("# qsoccer experiment summary", lines[0]);
        assertTrue(lines[2].startsWith("**Finding.** `proposed` beats `rule`: more wins than losses"), lines[2]);
        assertTrue(lines[2].contains("`plain` is not clearly better than random play"), lines[2]);
        // Per seed 1.1 - -3.2, 1.2 - -3.3, 1.3 - -3.4: 4.5 with sd 0.2, t(2) 4.303: +-0.50.
        assertTrue(lines[2].endsWith("proposed ahead of plain (+4.50 [+4.00, +5.00])."), lines[2]);
        assertTrue(md.contains("| proposed | 30 | 60.0 %"), md);
        assertTrue(md.contains("| 3.0 - 2.0 |"), "shots per match for and against: " + md);
    }
}
