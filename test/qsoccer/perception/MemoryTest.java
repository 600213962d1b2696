package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static qsoccer.perception.Scene.AWAY_DEF;
import static qsoccer.perception.Scene.HOME_MID;

import java.util.SplittableRandom;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

import qsoccer.match.Player;

/** Memory of SPEC "Perception": last seen positions with their age, known while younger than 3 s, never refreshed from the truth. */
class MemoryTest {

    @Test
    @DisplayName("an opponent remembered 2.9 s ago still obstructs (input 6); one remembered 3.1 s ago does not")
    void freshnessOfConstructedMemory() {
        Scene s = new Scene(HOME_MID).place(10, -20, 0).parkOthers().steps(200); // clock at 10 s
        double now = s.now();
        assertEquals(10.0, now, 1e-9);
        s.remembers(AWAY_DEF, 14, -20, 2.9);
        assertTrue(s.mem.known(AWAY_DEF, now));
        assertEquals(2.9, s.mem.age(AWAY_DEF, now), 1e-9);
        assertTrue(s.input(Inputs.OBSTRUCTION), "2.9 s old memory counts");
        s.remembers(AWAY_DEF, 14, -20, 3.1);
        assertFalse(s.mem.known(AWAY_DEF, now));
        assertFalse(s.input(Inputs.OBSTRUCTION), "3.1 s old memory does not count");
    }

    @Test
    @DisplayName("a hidden opponent stays where he was last seen (noisy, stale), his age grows, and he is forgotten after 3 s")
    void hiddenPlayerMemoryIsStaleNotTrue() {
        SplittableRandom rng = new SplittableRandom(13);
        Scene s = new Scene(HOME_MID).place(0, -20, 0).parkOthers(AWAY_DEF);
        Player opp = s.match.player(AWAY_DEF);
        s.put(AWAY_DEF, 4.5, -20, 180); // 4.5 m straight ahead

        s.perceive(rng);
        assertEquals(Memory.CENTRE, s.mem.sensor(AWAY_DEF));
        double rx = s.mem.x(AWAY_DEF);
        double ry = s.mem.y(AWAY_DEF);
        assertTrue(rx != opp.x || ry != opp.y, "a sighting is noisy, not the exact truth");
        assertTrue(Math.hypot(rx - opp.x, ry - opp.y) < 1.0, "but close to it at 4.5 m");
        assertTrue(s.input(Inputs.OBSTRUCTION));
        double seenAt = s.mem.seenAt(AWAY_DEF);

        // He slips behind: 8.5 m away at 135 degrees, outside the cone and the around-sense.
        s.put(AWAY_DEF, -6, -14, 0);
        s.steps(20).perceive(rng); // t = 1.0 s
        assertFalse(s.mem.seenNow(AWAY_DEF), "hidden now");
        assertEquals(rx, s.mem.x(AWAY_DEF), 0.0, "memory keeps the old sighting");
        assertEquals(ry, s.mem.y(AWAY_DEF), 0.0, "memory keeps the old sighting");
        assertTrue(Math.hypot(s.mem.x(AWAY_DEF) - opp.x, s.mem.y(AWAY_DEF) - opp.y) > 10,
                "memory is not the new true position");
        assertEquals(seenAt, s.mem.seenAt(AWAY_DEF), 0.0);
        assertEquals(1.0, s.mem.age(AWAY_DEF, s.now()), 1e-9);
        assertTrue(s.mem.known(AWAY_DEF, s.now()));
        assertTrue(s.input(Inputs.OBSTRUCTION), "the encoder uses the remembered, not the true, position");

        s.steps(38).perceive(rng); // t = 2.9 s
        assertEquals(2.9, s.mem.age(AWAY_DEF, s.now()), 1e-9);
        assertEquals(rx, s.mem.x(AWAY_DEF), 0.0);
        assertTrue(s.mem.known(AWAY_DEF, s.now()), "2.9 s old: still known");
        assertTrue(s.input(Inputs.OBSTRUCTION), "2.9 s old: still obstructs");

        s.steps(4).perceive(rng); // t = 3.1 s
        assertEquals(3.1, s.mem.age(AWAY_DEF, s.now()), 1e-9);
        assertFalse(s.mem.known(AWAY_DEF, s.now()), "3.1 s old: forgotten");
        assertFalse(s.input(Inputs.OBSTRUCTION), "3.1 s old: no obstruction");

        // Turning to face him again refreshes the memory with a new sighting near the truth.
        s.me().heading = Math.atan2(opp.y - s.me().y, opp.x - s.me().x);
        s.perceive(rng);
        assertTrue(s.mem.seenNow(AWAY_DEF));
        assertEquals(0.0, s.mem.age(AWAY_DEF, s.now()), 1e-9);
        assertTrue(Math.hypot(s.mem.x(AWAY_DEF) - opp.x, s.mem.y(AWAY_DEF) - opp.y) < 1.5);
    }

    @Test
    @DisplayName("an empty memory knows nothing; clear() forgets")
    void emptyAndClear() {
        Memory mem = new Memory();
        for (int obj = 0; obj < Memory.OBJECTS; obj++) {
            assertFalse(mem.known(obj, 0.0));
            assertFalse(mem.seenNow(obj));
        }
        mem.see(Memory.BALL, 1, 2, 5.0, Memory.CENTRE);
        assertTrue(mem.known(Memory.BALL, 6.0));
        assertTrue(mem.seenNow(Memory.BALL));
        mem.clear();
        assertFalse(mem.known(Memory.BALL, 6.0));
        assertFalse(mem.seenNow(Memory.BALL));
    }
}
