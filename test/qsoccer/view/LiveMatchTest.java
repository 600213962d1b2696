package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.replay.Frame;
import qsoccer.replay.LiveMatch;
import qsoccer.replay.Replay;

/** A live match plays only as far ahead as the viewer asks, and ends as the recorded match would. */
class LiveMatchTest {
    @Test
    void playsOnDemandAndMatchesARecording() throws Exception {
        try (LiveMatch live = new LiveMatch(Matches.sim(12, 1), 12).start()) {
            waitFor(() -> live.lastTime() >= LiveMatch.LEAD - 0.2);
            Thread.sleep(100);
            assertTrue(live.lastTime() <= LiveMatch.LEAD + 0.5, "ran ahead: " + live.lastTime());
            assertFalse(live.complete());
            Playback p = new Playback(live);
            assertTrue(p.playing(), "a live match opens playing");
            p.seek(20);
            waitFor(() -> live.lastTime() >= 20);
            p.seek(20);
            assertEquals(20, p.time(), 1e-9);
            live.want(1e9);
            waitFor(live::complete);
            Replay same = Matches.recorded(12, 1);
            assertEquals(same.frameCount(), live.replay().frameCount());
            Frame a = new Frame();
            Frame b = new Frame();
            live.sample(45.3, a);
            same.sample(45.3, b);
            assertEquals(b.ballX, a.ballX);
            assertEquals(b.x[9], a.x[9]);
            assertEquals(same.events(), live.events());
            assertNull(live.failure());
        }
    }

    @Test
    void closeStopsTheThread() {
        LiveMatch live = new LiveMatch(Matches.sim(13, 5), 13).start();
        live.close();
        double t = live.lastTime();
        live.want(200);
        assertEquals(t, live.lastTime(), "no more play after close");
    }

    private static void waitFor(java.util.function.BooleanSupplier c) throws InterruptedException {
        long end = System.nanoTime() + 20_000_000_000L;
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out");
            }
            Thread.sleep(5);
        }
    }
}
