package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** Play restarts with a kick-off by the side that conceded, and the second half by the away side. */
class KickOffTest {
    private static List<MatchEvent> kickOffsAndGoals(Match m, int steps) {
        List<MatchEvent> out = new ArrayList<>();
        m.addListener(e -> {
            if (e.type() == EventType.KICK_OFF || e.type() == EventType.GOAL) {
                out.add(e);
            }
        });
        for (int k = 0; k < steps; k++) {
            m.step();
        }
        return out;
    }

    @Test
    void theSideThatConcededKicksOff() {
        for (int goal = 1; goal >= -1; goal -= 2) {
            Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(2));
            m.step(); // the opening kick-off
            // A loose ball rolling into one goal, between the posts, with no one near it.
            for (Side side : Side.values()) {
                Player k = m.player(m.keeper(side));
                k.x = 0;
                k.y = side == Side.HOME ? 20 : -20;
            }
            m.placeBall(goal * 54.3, 0, 0.11, goal * 12, 0, 0);
            List<MatchEvent> e = kickOffsAndGoals(m, 10);
            Side scorer = goal > 0 ? Side.HOME : Side.AWAY;
            assertEquals(EventType.GOAL, e.get(0).type());
            assertEquals(scorer, e.get(0).side(), "the +x goal is the home side's target");
            assertEquals(EventType.KICK_OFF, e.get(1).type());
            assertEquals(scorer.opponent(), e.get(1).side(), "the conceding side kicks off");
        }
    }

    @Test
    void theAwaySideKicksOffTheSecondHalf() {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 1, new SplittableRandom(3));
        List<MatchEvent> e = new ArrayList<>();
        m.addListener(ev -> {
            if (ev.type() == EventType.KICK_OFF && ev.time() > 1) {
                e.add(ev);
            }
        });
        // 30 s of a one-minute match, and a step more: half time is over.
        for (int k = 0; k < 30 / Match.DT + 2; k++) {
            m.step();
        }
        MatchEvent secondHalf = e.stream().filter(ev -> Math.abs(ev.time() - 30) < 0.2).findFirst().orElseThrow();
        assertEquals(Side.AWAY, secondHalf.side());
    }
}
