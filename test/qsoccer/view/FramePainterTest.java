package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.replay.Frame;
import qsoccer.replay.Replay;

/** The painters draw into any Graphics2D at any size, and a click finds the player under it. */
class FramePainterTest {
    static final Replay REPLAY = Matches.recorded(6, 1);

    @Test
    void drawsAtAnySize() {
        for (int[] size : new int[][] {{320, 200}, {1280, 840}, {900, 1200}, {61, 41}}) {
            BufferedImage img = FrameRenderer.render(REPLAY, 30, size[0], size[1],
                    new FramePainter.Overlay(true, 3, "x1", "GOAL", HelpText.LINES));
            assertEquals(size[0], img.getWidth());
            assertEquals(size[1], img.getHeight());
        }
    }

    @Test
    void theViewportKeepsTheWholePitchInside() {
        for (int[] size : new int[][] {{320, 200}, {1280, 840}, {900, 1200}}) {
            Viewport v = Viewport.fit(size[0], size[1]);
            assertTrue(v.px(-57) >= 0 && v.px(57) <= v.strip().x, "nets inside at " + size[0]);
            assertTrue(v.py(37.5) >= v.top() && v.py(-37.5) <= size[1]);
            assertEquals(12.5, v.wx(v.px(12.5)), 1e-9);
            assertEquals(-20, v.wy(v.py(-20)), 1e-9);
        }
    }

    @Test
    void zonesAndSensorsChangeThePicture() {
        BufferedImage plain = FrameRenderer.render(REPLAY, 20, 640, 420, FramePainter.Overlay.NONE);
        BufferedImage zones = FrameRenderer.render(REPLAY, 20, 640, 420,
                new FramePainter.Overlay(true, -1, "", null, null));
        BufferedImage sensors = FrameRenderer.render(REPLAY, 20, 640, 420,
                new FramePainter.Overlay(false, 5, "", null, null));
        Viewport v = Viewport.fit(640, 420);
        // The middle of a wing is tinted by the zones.
        int wx = (int) v.px(0);
        int wy = (int) v.py(30);
        assertNotEquals(plain.getRGB(wx, wy), zones.getRGB(wx, wy));
        assertTrue(differing(plain, sensors) > 500, "the view sectors cover part of the pitch");
    }

    @Test
    void theZonesLegendIsLeftOutOfAPictureTooSmallToCarryIt() {
        for (int[] size : new int[][] {{200, 150}, {300, 220}, {400, 300}, {640, 420}}) {
            BufferedImage img = new BufferedImage(size[0], size[1], BufferedImage.TYPE_INT_ARGB);
            java.awt.Graphics2D g = img.createGraphics();
            PitchPainter.legend(g, Viewport.fit(size[0], size[1]), 0);
            g.dispose();
            boolean drawn = differing(img, new BufferedImage(size[0], size[1], BufferedImage.TYPE_INT_ARGB)) > 0;
            assertEquals(size[0] >= 400, drawn, "legend at " + size[0] + " x " + size[1]);
        }
    }

    @Test
    void theBallGrowsWithItsHeight() {
        Frame f = new Frame();
        REPLAY.sample(10, f);
        f.ballX = 0;
        f.ballY = 0;
        f.ballZ = 0.11;
        int low = whitePixelsAroundCentre(f);
        f.ballZ = 4;
        int high = whitePixelsAroundCentre(f);
        assertTrue(high > low * 1.5, "low " + low + ", high " + high);
    }

    private static int whitePixelsAroundCentre(Frame f) {
        // Players away from the spot, so that only the ball and the lines are white there.
        for (int i = 0; i < Match.PLAYERS; i++) {
            f.x[i] = -50 + i;
            f.y[i] = 30;
        }
        BufferedImage img = new BufferedImage(800, 560, BufferedImage.TYPE_INT_RGB);
        var g = img.createGraphics();
        FramePainter.paint(g, 800, 560, REPLAY.info(), f, FramePainter.Overlay.NONE);
        g.dispose();
        BufferedImage base = new BufferedImage(800, 560, BufferedImage.TYPE_INT_RGB);
        g = base.createGraphics();
        f.ballX = 40;
        FramePainter.paint(g, 800, 560, REPLAY.info(), f, FramePainter.Overlay.NONE);
        g.dispose();
        f.ballX = 0;
        return differing(img, base, 0, 0, 560, 560);
    }

    static int differing(BufferedImage a, BufferedImage b) {
        return differing(a, b, 0, 0, a.getWidth(), a.getHeight());
    }

    static int differing(BufferedImage a, BufferedImage b, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void aClickFindsThePlayerUnderIt() {
        Frame f = new Frame();
        REPLAY.sample(25, f);
        Viewport v = Viewport.fit(1000, 700);
        for (int i = 0; i < Match.PLAYERS; i++) {
            int hit = FramePainter.playerAt(v, f, v.px(f.x[i]), v.py(f.y[i]));
            // Overlapping discs: the nearest centre wins, which is this player or one on top of him.
            assertTrue(hit == i || Math.hypot(f.x[hit] - f.x[i], f.y[hit] - f.y[i]) < 0.01, "player " + i);
        }
        assertEquals(-1, FramePainter.playerAt(v, f, 0, 0), "the scoreboard corner is no player");
    }

    @Test
    void clickingAgainOnACrowdGoesThroughIt() {
        Frame f = new Frame();
        REPLAY.sample(25, f);
        Viewport v = Viewport.fit(1000, 700);
        // Three players stacked on one spot, one of them a hair nearer the click.
        f.x[3] = 10.0;
        f.y[3] = 5.0;
        f.x[14] = 10.02;
        f.y[14] = 5.0;
        f.x[7] = 10.04;
        f.y[7] = 5.0;
        double px = v.px(10.0);
        double py = v.py(5.0);
        int first = FramePainter.playerAt(v, f, px, py, -1);
        assertEquals(3, first, "the nearest first");
        int second = FramePainter.playerAt(v, f, px, py, first);
        int third = FramePainter.playerAt(v, f, px, py, second);
        assertEquals(3, FramePainter.playerAt(v, f, px, py, third), "round the crowd and back");
        assertEquals(java.util.Set.of(3, 7, 14), java.util.Set.of(first, second, third));
        assertEquals(3, FramePainter.playerAt(v, f, px, py, 20), "another player selected: the nearest");
    }

    @Test
    void helpListsTheKeys() {
        String all = String.join("\n", HelpText.LINES);
        for (String k : List.of("Space", "Right / Left", "+ / -", "Home / End", "Z ", "H ", "Q / Ctrl+W")) {
            assertTrue(all.contains(k), k);
        }
    }
}
