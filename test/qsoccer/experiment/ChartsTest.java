package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The goal-difference chart puts each block's mean where the axis says, and the reference lines too. */
class ChartsTest {
    // The plot area of every chart (Charts.draw).
    private static final int LEFT = 125;
    private static final int RIGHT = Charts.WIDTH - 260;
    private static final int TOP = 70;
    private static final int BOTTOM = Charts.HEIGHT - 90;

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
        // The axis runs from -4 (random's -3.5, floored) to +1.
        int red = 0xD62728;
        assertEquals(red, img.getRGB(x(10, 20), y(-2.5, -4, 1)) & 0xFFFFFF, "block 1's point");
        assertEquals(red, img.getRGB(x(20, 20), y(-1.5, -4, 1)) & 0xFFFFFF, "block 2's point");
        assertEquals(0, img.getRGB(LEFT + 5, y(0, -4, 1)) & 0xFFFFFF, "the rule team's dashed line at 0 (its first dash)");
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

    private static int x(double v, double max) {
        return (int) (LEFT + (RIGHT - LEFT) * v / max);
    }

    private static int y(double v, double min, double max) {
        return (int) (BOTTOM - (BOTTOM - TOP) * (v - min) / (max - min));
    }
}
