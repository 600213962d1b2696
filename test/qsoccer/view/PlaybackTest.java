package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.match.EventType;
import qsoccer.match.MatchEvent;
import qsoccer.replay.Replay;

/** The viewer's controls, without a window. */
class PlaybackTest {
    static final Replay REPLAY = Matches.recorded(4, 1);

    @Test
    void playsAtTheChosenSpeedAndStopsAtTheEnd() {
        Playback p = new Playback(REPLAY);
        assertFalse(p.playing(), "a replay opens paused");
        assertEquals(0, p.time());
        p.advance(1);
        assertEquals(0, p.time(), "paused: no time passes");
        p.togglePlay();
        p.advance(2);
        assertEquals(2, p.time(), 1e-9);
        p.faster();
        p.faster();
        assertEquals(4, p.speed());
        p.advance(0.5);
        assertEquals(4, p.time(), 1e-9);
        for (int k = 0; k < 10; k++) {
            p.faster();
        }
        assertEquals(16, p.speed());
        for (int k = 0; k < 10; k++) {
            p.slower();
        }
        assertEquals(0.25, p.speed());
        p.end();
        p.advance(1);
        assertFalse(p.playing(), "stops at the end");
        assertEquals(60, p.time(), 1e-9);
        p.togglePlay();
        assertTrue(p.playing());
        assertEquals(0, p.time(), "play at the end starts again");
    }

    @Test
    void stepsByFramesAndSeeksWithinTheMatch() {
        Playback p = new Playback(REPLAY);
        p.togglePlay();
        p.stepForward();
        assertFalse(p.playing(), "stepping pauses");
        assertEquals(0.1, p.time(), 1e-9);
        p.stepForward();
        p.stepBack();
        assertEquals(0.1, p.time(), 1e-9);
        p.seek(10.04);
        p.stepForward();
        assertEquals(10.1, p.time(), 1e-9);
        p.seek(10.04);
        p.stepBack();
        assertEquals(9.9, p.time(), 1e-9, "from the frame the clock shows (10.0)");
        p.seek(1.37);
        p.stepForward();
        assertEquals(1.4, p.time(), 1e-9, "the clock shows 1.3 at 1.37: the step shows 1.4");
        // Between frames, each step shows the tenth next to the one shown, never one skipped or
        // the same one again.
        for (int k = 0; k < 77; k++) {
            double t = 5.0 + 0.013 * k;
            p.seek(t);
            String shown = Clock.precise(t);
            int tenths = Integer.parseInt(shown.substring(3, 5)) * 10 + (shown.charAt(6) - '0');
            p.stepForward();
            assertEquals(tenths + 1, Math.round(p.time() * 10), "forward from " + shown + " (" + t + ")");
            p.seek(t);
            p.stepBack();
            assertEquals(tenths - 1, Math.round(p.time() * 10), "back from " + shown + " (" + t + ")");
        }
        p.seek(1.37);
        p.stepForward();
        p.jump(1);
        assertEquals(6.4, p.time(), 1e-9);
        p.seek(-3);
        assertEquals(0, p.time());
        p.seek(1e9);
        assertEquals(60, p.time(), 1e-9);
        p.home();
        assertEquals(0, p.time());
        p.stepBack();
        assertEquals(0, p.time());
    }

    @Test
    void togglesAndSelection() {
        Playback p = new Playback(REPLAY);
        p.toggleZones();
        p.toggleHelp();
        p.select(7);
        assertTrue(p.zones() && p.help());
        assertEquals(7, p.selected());
        p.toggleZones();
        p.closeHelp();
        assertFalse(p.zones() || p.help());
        assertTrue(p.status().contains("x1") && p.status().contains("paused"), p.status());
    }

    @Test
    void bannerShowsARecentGoal() {
        MatchEvent goal = REPLAY.events().stream().filter(e -> e.type() == EventType.GOAL).findFirst().orElse(null);
        Playback p = new Playback(REPLAY);
        assertNull(p.banner());
        if (goal != null) {
            p.seek(goal.time() + 1);
            assertTrue(p.banner().startsWith("GOAL  "), p.banner());
            p.seek(goal.time() + Playback.BANNER_SECONDS + 1);
            assertTrue(p.banner() == null || !p.goals().get(0).equals(goal));
        }
        assertEquals(REPLAY.events().stream().filter(e -> e.type() == EventType.GOAL).count(), p.goals().size());
    }
}
