package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.replay.DecisionRecord;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayReader;

/** The example replay shipped in data/ opens, holds a trained team's decisions with their scores, and draws. */
class ShippedReplayTest {
    @Test
    void theShippedReplayOpensWithTheScoresBehindTheLearnedChoices() {
        Replay r = ReplayReader.read(Path.of("data", "replays", "proposed-vs-rule.qsr"));
        assertEquals(600, r.info().length(), 1e-9, "a 10-minute match");
        assertTrue(r.complete());
        // Home outfielders play the trained network, keepers and the away side the rules.
        assertEquals("rule", r.info().policies().get(0));
        for (int i = 1; i < Match.TEAM_SIZE; i++) {
            assertEquals("network", r.info().policies().get(i), "home player " + i);
        }
        for (int i = Match.TEAM_SIZE; i < Match.PLAYERS; i++) {
            assertEquals("rule", r.info().policies().get(i));
        }
        DecisionRecord d = r.decisionAt(6, 300);
        assertNotNull(d);
        assertTrue(d.hasScores(), "a network decision carries its 28 scores");
        BufferedImage img = FrameRenderer.render(r, 300, 640, 420, new FramePainter.Overlay(false, 6, "x1", null, null));
        assertEquals(640, img.getWidth());
    }
}
