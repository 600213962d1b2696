package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.geom.Angles;

/** A player's running obeys his top speed, his acceleration and his turning rate. */
class PlayerMotionTest {
    private static Player runner() {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(1));
        Player p = m.player(7);
        p.x = -40;
        p.y = 0;
        p.vx = 0;
        p.vy = 0;
        p.heading = 0;
        return p;
    }

    @Test
    void aSprintFromStandstillReachesTopSpeedAtOneAndAHalfTimesTheAcceleration() {
        Player p = runner();
        p.runTo(50, 0, p.topSpeed);
        double reached = Double.NaN;
        for (int step = 1; step <= 100; step++) {
            Motion.move(p, step * Match.DT, false);
            assertTrue(p.speed() <= p.topSpeed + 1e-9, "never above top speed: " + p.speed());
            if (Double.isNaN(reached) && p.speed() >= p.topSpeed - 1e-9) {
                reached = step * Match.DT;
            }
        }
        // Velocity changes by 1.5 a per second (Motion.move), so top speed takes v / 1.5a, to a step.
        double expected = p.topSpeed / (1.5 * p.acceleration);
        assertEquals(expected, reached, Match.DT + 1e-9, "time to top speed");
        assertTrue(expected > 1.0 && expected < 1.4, "a sprint start of 1.1-1.3 s: " + expected);
    }

    @Test
    void hisHeadingTurnsNoFasterThanHisTurningRate() {
        Player p = runner();
        // A target straight behind him: he must turn half a circle.
        p.runTo(-60, 0, p.topSpeed);
        double before = p.heading;
        double turned = 0;
        for (int step = 1; step <= 40; step++) {
            Motion.move(p, step * Match.DT, false);
            double d = Math.abs(Angles.diff(p.heading, before));
            assertTrue(d <= p.turnRate * Match.DT + 1e-9, "turned " + d + " in one step");
            turned += d;
            before = p.heading;
        }
        assertTrue(turned > Math.PI * 0.9, "he does turn round: " + turned);
    }
}
