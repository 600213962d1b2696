package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The charts put each point where the axis says, scale the axes to the data, and tell the variants apart. */
class ChartsTest {
    private static final int RED = 0xD62728;
    private static final int BLUE = 0x1F77B4;

    private static ResultRow row(String variant, int seed, int block, int training, int wins, int draws, int losses,
                                 int goalsFor, int goalsAgainst) {
        return new ResultRow(variant, "rule", seed, block, training, wins, draws, losses, goalsFor, goalsAgainst, 0, 0, 100 * block,
                50 * block, Double.NaN, Double.NaN);
    }

    @Test
    void goalDifferenceIsDrawnToScale(@TempDir Path dir) throws IOException {
        List<ResultRow> rows = new ArrayList<>();
        // Two seeds, 10 matches per evaluation: -2.5 per match after 10 training matches, -1.5 after 20.
        for (int seed = 1; seed <= 2; seed++) {
            rows.add(new ResultRow("proposed", "rule", seed, 1, 10, 0, 0, 10, 5, 30, 0, 0, 100, 50, 0.1, 0.3));
            rows.add(new ResultRow("proposed", "rule", seed, 2, 20, 0, 2, 8, 5, 20, 0, 0, 200, 90, 0.1, 0.3));
        }
        rows.add(new ResultRow("rule", "rule", 1, 0, 0, 3, 4, 3, 10, 10, 0, 0, 0, 0, Double.NaN, Double.NaN));
        rows.add(new ResultRow("random", "rule", 1, 0, 0, 0, 0, 10, 0, 35, 0, 0, 0, 0, Double.NaN, Double.NaN));
        assertEquals(-2.5, rows.get(0).goalDifferencePerMatch(), 1e-12);
        Path file = dir.resolve("gd.png");
        Charts.goalDifference(rows, List.of("proposed"), file);
        BufferedImage img = ImageIO.read(file.toFile());
        assertEquals(Charts.WIDTH, img.getWidth());
        // The axis runs from -4 (random's -3.5 with a tenth to spare, on a whole goal) to +1.
        assertArrayEquals(new double[] {-4, 1, 1}, Charts.axis(-3.5, 0, Double.NEGATIVE_INFINITY,
                Double.POSITIVE_INFINITY), 1e-12);
        assertEquals(RED, rgb(img, 10, 20, -2.5, -4, 1), "block 1's point");
        assertEquals(RED, rgb(img, 20, 20, -1.5, -4, 1), "block 2's point");
        assertEquals(0, img.getRGB(Charts.LEFT + 5, (int) Charts.py(0, -4, 1)) & 0xFFFFFF,
                "the rule team's dashed line at 0 (its first dash)");
        // At 0 training matches the untrained team is the random team: a hollow marker (its edge
        // red, its middle white) at random's -3.5.
        int x0 = (int) Math.round(Charts.px(0, 20));
        int y0 = (int) Math.round(Charts.py(-3.5, -4, 1));
        assertEquals(0xFFFFFF, img.getRGB(x0, y0) & 0xFFFFFF, "hollow");
        assertTrue(redAround(img, x0, y0, 7), "its red edge");
    }

    @Test
    void theLearningCurveSpansTheDataNotZeroToAHundred(@TempDir Path dir) throws IOException {
        List<ResultRow> rows = new ArrayList<>();
        // Every point under 5 %: 1 and 2 wins in 50, on three seeds alike.
        for (int seed = 1; seed <= 3; seed++) {
            rows.add(row("plain", seed, 1, 10, 1, 9, 40, 1, 20));
            rows.add(row("plain", seed, 2, 20, 2, 8, 40, 2, 20));
            rows.add(row("rule", seed, 0, 0, 4, 42, 4, 5, 5));
            rows.add(row("random", seed, 0, 0, 0, 5, 45, 0, 40));
        }
        Path file = dir.resolve("lc.png");
        Charts.learningCurve(rows, List.of("plain"), file);
        BufferedImage img = ImageIO.read(file.toFile());
        // Data from 0 to the rule team's 8 %: an axis from 0 % to 10 % in steps of 2 %.
        double[] a = Charts.axis(0, 0.08, 0, 1);
        assertArrayEquals(new double[] {0, 0.1, 0.02}, a, 1e-12);
        assertEquals(0, img.getRGB(Charts.LEFT + 5, (int) Charts.py(0.08, a[0], a[1])) & 0xFFFFFF,
                "the rule team's line in view, high on the chart");
        assertTrue(Charts.py(0.08, a[0], a[1]) < Charts.TOP + 0.3 * (Charts.BOTTOM - Charts.TOP),
                "high on the chart, not squashed at the bottom");
        assertEquals(RED, rgb(img, 10, 20, 0.02, a[0], a[1]), "block 1's 2 %");
        assertEquals(RED, rgb(img, 20, 20, 0.04, a[0], a[1]), "block 2's 4 %");
    }

    @Test
    void bandsAreInsideTheAxisAndTheLineIsNotCut() {
        // Three seeds far apart: -4, -1 and +2 goals per match, a 95 % band of about +-7.5.
        List<ResultRow> rows = new ArrayList<>();
        int[] against = {40, 10, -20};
        for (int seed = 1; seed <= 3; seed++) {
            int a = against[seed - 1];
            rows.add(row("proposed", seed, 1, 10, 0, 10, 0, Math.max(0, -a), Math.max(0, a)));
        }
        List<Charts.Series> s = Charts.series(rows, List.of("proposed"), ResultRow::goalDifferencePerMatch);
        Stats.Interval band = s.get(0).y()[0];
        assertTrue(band.low() < -7 && band.high() > 5, band.toString());
        double[] range = Charts.dataRange(s, Map.of());
        double[] a = Charts.axis(range[0], range[1], Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        assertTrue(a[0] <= band.low() && a[1] >= band.high(), "the axis holds the band: " + a[0] + " to " + a[1]);
        assertEquals(0, Math.IEEEremainder(a[0], a[2]), 1e-9, "ends on the grid, so 0 is on a line");
    }

    @Test
    void twoSeedsGiveTheirRangeAndThreeOrMoreA95PercentInterval() {
        Stats.Interval two = Charts.band(new double[] {-1, -0.5});
        assertEquals(new Stats.Interval(-0.75, -1, -0.5), two);
        double[] three = {-1, -0.5, 0};
        assertEquals(Stats.meanInterval(three), Charts.band(three));
    }

    @Test
    void theUntrainedPointIsTheRandomTeamsUnlessTheVariantHasItsOwn() {
        List<ResultRow> rows = new ArrayList<>();
        rows.add(row("random", 1, 0, 0, 0, 2, 8, 0, 10));
        rows.add(row("random", 2, 0, 0, 0, 4, 6, 0, 6));
        rows.add(row("plain", 1, 1, 5, 0, 5, 5, 2, 6));
        rows.add(row("transfer", 1, 0, 0, 0, 10, 0, 0, 0));
        rows.add(row("transfer", 1, 1, 5, 0, 5, 5, 2, 6));
        List<Charts.Series> s = Charts.series(rows, List.of("plain", "transfer"), ResultRow::goalDifferencePerMatch);
        Charts.Series plain = s.get(0);
        assertTrue(plain.fromRandom());
        assertArrayEquals(new double[] {0, 5}, plain.x());
        assertEquals(-0.8, plain.y()[0].mean(), 1e-12, "random's mean over its seeds");
        Charts.Series transfer = s.get(1);
        assertFalse(transfer.fromRandom(), "its own block 0");
        assertEquals(0, transfer.y()[0].mean(), 1e-12);
        // No random rows: no point at 0.
        List<Charts.Series> none = Charts.series(rows.subList(2, 3), List.of("plain"), ResultRow::winRate);
        assertArrayEquals(new double[] {5}, none.get(0).x());
    }

    @Test
    void eachVariantHasItsOwnMarkerShape(@TempDir Path dir) throws IOException {
        Set<Charts.Marker> shapes = new HashSet<>();
        for (int k = 0; k < 8; k++) {
            shapes.add(Charts.marker(k));
        }
        assertEquals(8, shapes.size(), "the eight variants of --variants all");
        // Drawn: the first variant a circle, the second a square, at equal values side by side.
        List<ResultRow> rows = new ArrayList<>();
        rows.add(row("a", 1, 1, 10, 0, 10, 0, 0, 0));
        rows.add(row("b", 1, 1, 10, 0, 10, 0, 0, 0));
        Path file = dir.resolve("m.png");
        Charts.goalDifference(rows, List.of("a", "b"), file);
        BufferedImage img = ImageIO.read(file.toFile());
        double[] a = Charts.axis(0, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        int y = (int) Math.round(Charts.py(0, a[0], a[1]));
        int xa = (int) Math.round(Charts.px(10, 10)) + Charts.dodge(0, 2);
        int xb = (int) Math.round(Charts.px(10, 10)) + Charts.dodge(1, 2);
        assertTrue(xb - xa >= 10, "equal values side by side, not one over the other");
        assertEquals(RED, img.getRGB(xa, y) & 0xFFFFFF);
        assertEquals(BLUE, img.getRGB(xb, y) & 0xFFFFFF);
        // Apart, at different values: the pixels of each in its colour about its centre differ.
        rows.set(1, row("b", 1, 1, 10, 0, 0, 10, 0, 10));
        Charts.goalDifference(rows, List.of("a", "b"), file);
        img = ImageIO.read(file.toFile());
        a = Charts.axis(-1, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        int ya = (int) Math.round(Charts.py(0, a[0], a[1]));
        int yb = (int) Math.round(Charts.py(-1, a[0], a[1]));
        int differ = 0;
        for (int dx = -7; dx <= 7; dx++) {
            for (int dy = -7; dy <= 7; dy++) {
                boolean inA = (img.getRGB(xa + dx, ya + dy) & 0xFFFFFF) == RED;
                boolean inB = (img.getRGB(xb + dx, yb + dy) & 0xFFFFFF) == BLUE;
                differ += inA != inB ? 1 : 0;
            }
        }
        assertTrue(differ >= 14, "a circle and a square: " + differ + " pixels apart");
    }

    @Test
    void referenceValuesNeverShowMinusZero() {
        assertEquals("0.00", Charts.signed(-0.004));
        assertEquals("0.00", Charts.signed(0));
        assertEquals("-0.01", Charts.signed(-0.01));
        assertEquals("+2.50", Charts.signed(2.5));
    }

    @Test
    void ticksFallOnRoundNumbers() {
        assertEquals(1, Charts.niceStep(0.6));
        assertEquals(1, Charts.niceStep(1));
        assertEquals(2, Charts.niceStep(1.2));
        assertEquals(10, Charts.niceStep(7));
        assertEquals(50, Charts.niceStep(30));
        assertEquals(100, Charts.niceStep(100));
    }

    /** The colour at the point (x training matches of xMax, y on an axis from min to max). */
    private static int rgb(BufferedImage img, double x, double xMax, double y, double min, double max) {
        return img.getRGB((int) Math.round(Charts.px(x, xMax)), (int) Math.round(Charts.py(y, min, max))) & 0xFFFFFF;
    }

    private static boolean redAround(BufferedImage img, int x, int y, int r) {
        for (int dx = -r; dx <= r; dx++) {
            for (int dy = -r; dy <= r; dy++) {
                if ((img.getRGB(x + dx, y + dy) & 0xFFFFFF) == RED) {
                    return true;
                }
            }
        }
        return false;
    }
}
