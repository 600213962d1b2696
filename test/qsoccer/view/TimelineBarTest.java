package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.match.MatchEvent;
import qsoccer.replay.Replay;

/** The timeline draws into any Graphics2D: the current time and every goal where they belong. */
class TimelineBarTest {
    @Test
    void marksTheTimeAndTheGoalsWhereTheyBelong() {
        Replay replay = Matches.recorded(1, 5);
        Playback p = new Playback(replay);
        p.togglePlay();
        List<MatchEvent> goals = p.goals();
        assertFalse(goals.isEmpty(), "the match has a goal to mark");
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
    }
}
