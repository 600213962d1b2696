package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;

/** A tackle is a commitment: neither a beaten tackler nor a robbed carrier can challenge again at once. */
class TackleTest {
    private static final int CARRIER = 9;
    private static final int TACKLER = 12;

    static Match duel(long seed) {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(seed));
        Player c = m.player(CARRIER);
        c.x = 0;
        c.y = 0;
        c.heading = 0;
        Player t = m.player(TACKLER);
        t.x = 1.2;
        t.y = 0;
        t.heading = Math.PI;
        m.giveBall(CARRIER);
        return m;
    }

    @Test
    void aRobbedCarrierCannotWinItStraightBack() {
        int checked = 0;
        for (long seed = 1; seed <= 200 && checked < 5; seed++) {
            Match m = duel(seed);
            assertTrue(m.tackle(TACKLER, false, Action.TACKLE.id()));
            if (m.controller() != TACKLER) {
                continue;
            }
            checked++;
            // He is right beside the new carrier, yet off balance: no duel is fought.
            assertFalse(m.tackle(CARRIER, false, Action.TACKLE.id()), "seed " + seed);
            assertTrue(m.controller() == TACKLER);
        }
        assertTrue(checked == 5, "found robbed carriers: " + checked);
    }

    @Test
    void aBeatenTacklerNeedsAMomentBeforeTheNextChallenge() {
        int checked = 0;
        for (long seed = 1; seed <= 200 && checked < 5; seed++) {
            Match m = duel(seed);
            m.tackle(TACKLER, false, Action.TACKLE.id());
            if (m.controller() != CARRIER) {
                continue;
            }
            checked++;
            assertFalse(m.tackle(TACKLER, false, Action.TACKLE.id()), "seed " + seed);
            // 0.8 s later he may try again.
            for (int k = 0; k < 17; k++) {
                m.step();
            }
            Player t = m.player(TACKLER);
            Player c = m.player(CARRIER);
            t.x = c.x + 1.0;
            t.y = c.y;
            if (m.controller() == CARRIER) {
                assertTrue(m.tackle(TACKLER, false, Action.TACKLE.id()), "seed " + seed);
            }
        }
        assertTrue(checked == 5, "found beaten tacklers: " + checked);
    }
}
