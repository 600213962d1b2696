package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;

/**
 * A ball played first time is touched as surely as one taken under control: it completes a
 * teammate's pass and settles a tackle that knocked the ball loose.
 */
class FirstTimeKickTest {
    private static final int PASSER = 5;
    private static final int MATE = 6;
    private static final int OPPONENT = 15;

    private static Match match(long seed, List<MatchEvent> events) {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(seed));
        m.addListener(events::add);
        return m;
    }

    /** A pass from PASSER, then the ball arrives at {@code next}, who plays it on at once. */
    private static List<EventType> passThenFirstTime(int next) {
        List<MatchEvent> events = new ArrayList<>();
        Match m = match(3, events);
        Player p = m.player(PASSER);
        p.x = 0;
        p.y = 0;
        m.giveBall(PASSER);
        assertTrue(m.kick(PASSER, 10, 0, 0, 0, Action.SHORT_PASS.id(), EventType.PASS, MATE));
        // Half a second on, the ball at his feet, still loose.
        for (int k = 0; k < 10; k++) {
            m.step();
        }
        Player n = m.player(next);
        m.placeBall(n.x + 0.3, n.y, 0.11, 5, 0, 0);
        assertTrue(m.canPlayBall(next));
        assertTrue(m.kick(next, -10, 5, 2, 0, Action.VOLLEY_SHOOT.id(), EventType.PASS, -1));
        List<EventType> kinds = new ArrayList<>();
        for (MatchEvent e : events) {
            if (e.type() == EventType.PASS || e.type() == EventType.PASS_COMPLETED) {
                kinds.add(e.type());
            }
        }
        return kinds;
    }

    @Test
    void aTeammatePlayingThePassOnFirstTimeCompletesIt() {
        assertEquals(List.of(EventType.PASS, EventType.PASS_COMPLETED, EventType.PASS), passThenFirstTime(MATE));
    }

    @Test
    void anOpponentPlayingItFirstTimeDoesNot() {
        assertEquals(List.of(EventType.PASS, EventType.PASS), passThenFirstTime(OPPONENT));
    }

    @Test
    void aFirstTimeKickSettlesATackleThatKnockedTheBallLoose() {
        int tackler = 12; // TackleTest's duel: carrier 9 with the ball, tackler 12 facing him
        int checked = 0;
        for (long seed = 1; seed <= 300 && checked < 3; seed++) {
            List<MatchEvent> events = new ArrayList<>();
            Match m = TackleTest.duel(seed);
            m.addListener(events::add);
            // A slide knocks the ball loose; its outcome waits for the next touch.
            m.tackle(tackler, true, Action.SLIDING.id());
            if (m.controller() >= 0 || events.stream().anyMatch(e -> e.type() == EventType.TACKLE)) {
                continue;
            }
            checked++;
            Player mate = m.player(13);
            m.placeBall(5, 5, 0.11, 0, 0, 0);
            mate.x = 5.3;
            mate.y = 5;
            assertTrue(m.kick(13, 10, 0, 0, 0, Action.LONG_PASS.id(), EventType.PASS, -1), "seed " + seed);
            MatchEvent tackle = events.stream().filter(e -> e.type() == EventType.TACKLE).findFirst().orElseThrow();
            assertEquals(tackler, tackle.player());
            assertTrue(tackle.success(), "the tackler's teammate played it: the tackle won the ball");
        }
        assertEquals(3, checked, "slides that knocked the ball loose");
    }
}
