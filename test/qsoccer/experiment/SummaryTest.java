package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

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
}
