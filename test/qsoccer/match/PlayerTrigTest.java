package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** A player's cosine and sine are those of his current heading, however it was set. */
class PlayerTrigTest {
    @Test
    void cosineAndSineFollowEveryWriteOfTheHeading() {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 1, new SplittableRandom(1));
        Player p = m.player(5);
        SplittableRandom r = new SplittableRandom(2);
        for (int i = 0; i < 5_000; i++) {
            p.heading = i % 3 == 0 ? p.heading : r.nextDouble(-Math.PI, Math.PI);
            assertEquals(Math.cos(p.heading), p.cosHeading(), 0.0);
            assertEquals(Math.sin(p.heading), p.sinHeading(), 0.0);
            assertEquals(Math.sin(p.heading), p.sinHeading(), 0.0);
        }
        assertEquals(Math.cos(p.turnRate * Match.DT), p.cosTurnPerStep, 0.0);
    }
}
