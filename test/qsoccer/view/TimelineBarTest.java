package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.awt.Graphics2D;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.match.MatchEvent;
import qsoccer.replay.Replay;

/** The timeline draws into any Graphics2D: the current time and every goal where they belong. */
class TimelineBarTest {
    @Test
    void marksTheTimeAndTheGoalsWhereTheyBelong() {
        // The first of a few short matches that has a goal to mark.
        Replay replay = null;
        Playback p = null;
        for (long seed = 1; seed <= 10 && (p == null || p.goals().isEmpty()); seed++) {
            replay = Matches.recorded(seed, 5);
            p = new Playback(replay);
        }
        p.togglePlay();
        List<MatchEvent> goals = p.goals();
        assertFalse(goals.isEmpty(), "one of the matches has a goal to mark");
        MatchEvent goal = goals.get(0);
        double now = goal.time() < 150 ? 250 : 50;
        p.seek(now);
        int w = 600;
        int h = 30;
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        TimelineBar.paint(g, p, w, h);
        g.dispose();
        int cx = (int) Math.round(TimelineBar.x(now, replay, w));
        assertEquals(Palette.SELECTION.getRGB(), img.getRGB(cx, h / 2), "the time marker at " + now + " s");
        int gx = (int) Math.round(TimelineBar.x(goal.time(), replay, w));
        assertEquals(Palette.team(goal.side()).getRGB(), img.getRGB(gx, h / 2 - 10), "goal mark at " + goal.time());
        assertEquals(Palette.SCOREBOARD.getRGB(), img.getRGB(2, 2), "the background");
        // A 5-minute match on 600 px: a tick every minute (115 px apart), at 1, 2, 3 and 4.
        assertEquals(1, TimelineBar.tickMinutes(300, w));
        for (int m = 1; m <= 4; m++) {
            int tx = (int) Math.round(TimelineBar.x(m * 60.0, replay, w));
            if (Math.abs(tx - cx) > 8) {
                assertEquals(Palette.DIM_TEXT.getRGB(), img.getRGB(tx, h / 2 + 5), "tick at minute " + m);
            }
        }
    }

    @Test
    void aClickOnTheBarsLastPixelIsFullTime() {
        Playback p = new Playback(Matches.recorded(1, 5));
        TimelineBar bar = new TimelineBar(p);
        bar.setSize(600, 30);
        click(bar, 600 - 12 - 1);
        assertEquals(p.source().lastTime(), p.time(), 1e-9, "the end, as End gives");
        click(bar, 12);
        assertEquals(0, p.time(), 1e-9, "the first pixel is kick-off");
        click(bar, 300);
        assertEquals(150, p.time(), 0.5, "the middle is half of the 5 minutes");
    }

    private static void click(TimelineBar bar, int x) {
        bar.dispatchEvent(new MouseEvent(bar, MouseEvent.MOUSE_PRESSED, 0, InputEvent.BUTTON1_DOWN_MASK, x, 15, 1,
                false, MouseEvent.BUTTON1));
    }

    @Test
    void ticksFallOnRoundMinutesWithRoomForTheirLabels() {
        assertEquals(5, TimelineBar.tickMinutes(90 * 60, 1000), "90 minutes on 1000 px: every 5");
        assertEquals(10, TimelineBar.tickMinutes(90 * 60, 400), "on 400 px: every 10");
        assertEquals(2, TimelineBar.tickMinutes(10 * 60, 300), "10 minutes on 300 px: every 2");
        assertEquals(45, TimelineBar.tickMinutes(90 * 60, 30), "never closer than the largest step allows");
    }
}
