package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.learn.Variant;

/** The ladder: each team's last block against each level, and the first block it won more than it lost. */
class LadderTest {
    private static ResultRow row(String team, String level, int seed, int block, int w, int d, int l, int gf, int ga) {
        return new ResultRow(team, level, seed, block, 10 * block, w, d, l, gf, ga, 0, 0, 0, 0, Double.NaN, Double.NaN);
    }

    private static List<ResultRow> rows() {
        List<ResultRow> rs = new ArrayList<>();
        for (int seed = 1; seed <= 2; seed++) {
            // Against easy: 3 won, 4 lost over both seeds in block 1 (no), 5-2 in block 2 (yes), 9-1 in block 3.
            rs.add(row("plain", "rule:easy", seed, 1, seed == 1 ? 1 : 2, 6, 2, 3, 3));
            rs.add(row("plain", "rule:easy", seed, 2, seed == 1 ? 3 : 2, 3, 2 + (seed == 1 ? 0 : 2) - 2, 6, 4));
            rs.add(row("plain", "rule:easy", seed, 3, seed == 1 ? 4 : 5, 5, seed == 1 ? 1 : 0, 9 + seed, 1));
            // Against the full team it never wins more than it loses.
            for (int block = 1; block <= 3; block++) {
                rs.add(row("plain", "rule", seed, block, 0, 4, 6, 0, 8 + seed));
            }
            rs.add(row("rule", "rule:easy", seed, 0, 8, 2, 0, 18, 1));
        }
        return rs;
    }

    @Test
    void cellsHoldTheLastBlockAndTheFirstWinningBlock() {
        List<Ladder.Cell> cells = Ladder.cells(rows(), List.of("plain", "rule"), List.of("rule:easy", "rule"));
        assertEquals(3, cells.size(), "the rule team has no row against itself here");
        Ladder.Cell easy = Ladder.find(cells, "plain", "rule:easy");
        assertEquals(3, easy.lastBlock());
        assertEquals(9, easy.wins());
        assertEquals(1, easy.losses());
        // Seeds: (10 - 1) / 10 = 0.9 and (11 - 1) / 10 = 1.0 goals per match.
        assertEquals(0.95, easy.goalDiff().mean(), 1e-12);
        assertEquals(2, easy.firstWinningBlock());
        assertEquals(20, easy.firstWinningMatches());
        Ladder.Cell hard = Ladder.find(cells, "plain", "rule");
        assertEquals(-1, hard.firstWinningBlock());
        assertEquals(-0.95, hard.goalDiff().mean(), 1e-12);
        assertEquals(0, Ladder.find(cells, "rule", "rule:easy").firstWinningBlock(), "a reference team at block 0");
    }

    @Test
    void theMarkdownNamesTheFirstWinningBlockOrSaysNotWithin() {
        ExperimentConfig c = new ExperimentConfig(List.of(Variant.PLAIN), 2, 3, 10, 10, 10, 1).with("rule", true);
        String md = Ladder.markdown(rows(), List.of("plain"), List.of("rule", "random"), List.of("rule:easy", "rule"), c);
        assertTrue(md.contains("| plain | +0.95 [+0.31, +1.59], 9/10/1 | -0.95 [-1.59, -0.31], 0/8/12 |"), md);
        assertTrue(md.contains("| rule | +1.70 [+1.70, +1.70], 16/4/0 | - |"), md);
        assertTrue(md.contains("| random | - | - |"), md);
        assertTrue(md.contains("- plain: rule:easy: block 2 (20 training matches); rule: not within 30 training matches"),
                md);
    }
}
