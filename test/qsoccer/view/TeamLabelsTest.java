package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.replay.Frame;
import qsoccer.replay.MatchInfo;
import qsoccer.replay.Replay;

/** The scoreboard says what plays each team: the learner and the rule team are told apart without a click. */
class TeamLabelsTest {
    private static final Replay REPLAY = Matches.recorded(6, 1);

    @Test
    void aTeamIsNamedByItsOutfieldersPolicies() {
        assertEquals("learned network", TeamLabels.of(Collections.nCopies(10, "network")));
        assertEquals("learned table", TeamLabels.of(Collections.nCopies(10, "table")));
        assertEquals("rule", TeamLabels.of(Collections.nCopies(10, "rule")));
        assertEquals("rule:easy", TeamLabels.of(Collections.nCopies(10, "rule:easy")), "a level as it is");
        assertEquals("rule:0.25", TeamLabels.of(Collections.nCopies(10, "rule:0.25")));
        assertEquals("random", TeamLabels.of(Collections.nCopies(10, "random")));
        assertEquals("learned network, exploring", TeamLabels.of(Collections.nCopies(10, "explore-network")));
        assertEquals("random", TeamLabels.of(Collections.nCopies(10, "explore-random")), "exploring at random is random");
        List<String> mixed = new ArrayList<>(Collections.nCopies(8, "network"));
        mixed.add(2, "random");
        mixed.add("random");
        assertEquals("learned network + 2 random", TeamLabels.of(mixed), "learners without a network yet");
    }

    @Test
    void theKeeperWhoAlwaysPlaysByTheRulesSaysNothing() {
        // Matches: the home outfielders are recorded as "network", every keeper and the away team as "rule".
        assertEquals("learned network", TeamLabels.of(REPLAY.info(), Side.HOME));
        assertEquals("rule", TeamLabels.of(REPLAY.info(), Side.AWAY));
        Frame f = new Frame();
        REPLAY.sample(0, f);
        assertEquals(List.of("home", " (learned network)", "  0 - 0  ", "away", " (rule)"),
                FramePainter.scoreParts(REPLAY.info(), f, true));
        assertEquals(List.of("home", "", "  0 - 0  ", "away", ""), FramePainter.scoreParts(REPLAY.info(), f, false));
    }

    @Test
    void theScoreboardDrawsEachTeamsLabelAfterItsName() {
        BufferedImage img = render(REPLAY.info(), 1280, 840);
        int top = Viewport.fit(1280, 840).top();
        int[] home = extent(img, top, Palette.HOME);
        int[] away = extent(img, top, Palette.AWAY);
        int[] dim = extent(img, top, Palette.DIM_TEXT);
        assertTrue(home[1] > 0 && away[1] > 0 && dim[1] > 0, "names and labels are drawn");
        assertTrue(home[1] < dim[0], "the home label after the home name");
        assertTrue(dim[0] < away[0], "... and before the away name");
        assertTrue(dim[1] > away[1], "the away label after the away name");
        assertTrue(count(img, top, Palette.DIM_TEXT, away[1], img.getWidth()) > 20, "the away label's pixels");

        // Another policy, another picture: the label is the team's own.
        List<String> policies = new ArrayList<>(REPLAY.info().policies());
        for (int i = 0; i < Match.TEAM_SIZE; i++) {
            if (policies.get(i).equals("network")) {
                policies.set(i, "rule:easy");
            }
        }
        MatchInfo i = REPLAY.info();
        BufferedImage other = render(new MatchInfo(i.seed(), i.minutes(), i.dt(), i.frameInterval(), i.home(), i.away(),
                policies), 1280, 840);
        assertTrue(FramePainterTest.differing(img, other, 0, 0, img.getWidth(), top) > 100);
        assertEquals(0, FramePainterTest.differing(img, other, 0, top, img.getWidth(), img.getHeight()),
                "only the scoreboard changes");
    }

    @Test
    void aPictureTooNarrowForTheLabelsDropsThemRatherThanRunOverTheClock() {
        BufferedImage img = render(REPLAY.info(), 200, 150);
        int top = Viewport.fit(200, 150).top();
        assertEquals(0, count(img, top, Palette.DIM_TEXT, 0, img.getWidth()), "no labels at 200 px");
        assertTrue(extent(img, top, Palette.AWAY)[1] > 0, "the names stay");
    }

    private static BufferedImage render(MatchInfo info, int w, int h) {
        Frame f = new Frame();
        REPLAY.sample(30, f);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        var g = img.createGraphics();
        FramePainter.paint(g, w, h, info, f, FramePainter.Overlay.NONE);
        g.dispose();
        return img;
    }

    // Text is antialiased: the cores of its strokes are the colour itself, give or take.
    private static boolean near(int rgb, Color c) {
        Color p = new Color(rgb);
        return Math.abs(p.getRed() - c.getRed()) + Math.abs(p.getGreen() - c.getGreen())
                + Math.abs(p.getBlue() - c.getBlue()) < 12;
    }

    /** The leftmost and rightmost x of the colour in the scoreboard band, or {-1, -1}. */
    private static int[] extent(BufferedImage img, int top, Color c) {
        int min = -1;
        int max = -1;
        for (int y = 0; y < top; y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if (near(img.getRGB(x, y), c)) {
                    min = min < 0 ? x : Math.min(min, x);
                    max = Math.max(max, x);
                }
            }
        }
        return new int[] {min, max};
    }

    private static int count(BufferedImage img, int top, Color c, int x0, int x1) {
        int n = 0;
        for (int y = 0; y < top; y++) {
            for (int x = x0; x < x1; x++) {
                if (near(img.getRGB(x, y), c)) {
                    n++;
                }
            }
        }
        return n;
    }
}
