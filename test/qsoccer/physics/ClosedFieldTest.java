package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The field is closed: walls send the ball back, and no kick ever gets it out or underground. */
class ClosedFieldTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final BallParameters VACUUM = STD.withoutDrag();
    private static final double R = STD.radius();
    private static final double E_WALL = STD.wallRestitution();

    /** Steps until the first step that reports flag; fails if none does within the time. */
    private static void stepUntil(BallPhysics ph, Ball b, double dt, int flag, double seconds) {
        for (int i = 0; i < seconds / dt; i++) {
            if ((ph.step(b, dt) & flag) != 0) {
                return;
            }
        }
        fail("no event " + flag + " within " + seconds + " s: " + b);
    }

    @Test
    void sideWallSendsTheBallBackWithTheWallRestitution() {
        BallPhysics ph = new BallPhysics(VACUUM);
        Ball b = new Ball();
        b.set(10, 35, 1.5, 3, 10, 0);
        stepUntil(ph, b, 0.05, BallPhysics.WALL, 1);
        assertEquals(-E_WALL * 10, b.vy, 1e-9);
        assertEquals(3, b.vx, 1e-12);
        assertTrue(b.y <= Pitch.HALF_WIDTH - R);

        b.set(-10, -35, 1.5, -3, -10, 0);
        stepUntil(ph, b, 0.05, BallPhysics.WALL, 1);
        assertEquals(E_WALL * 10, b.vy, 1e-9);
    }

    @Test
    void endWallOutsideTheMouthSendsTheBallBack() {
        BallPhysics ph = new BallPhysics(VACUUM);
        Ball b = new Ball();
        b.set(50, 10, 1.5, 10, 1, 0);
        stepUntil(ph, b, 0.05, BallPhysics.WALL, 1);
        assertEquals(-E_WALL * 10, b.vx, 1e-9);
        assertEquals(1, b.vy, 1e-12);

        // Above the bar too.
        b.set(-50, 0, 4.0, -10, 0, 0);
        stepUntil(ph, b, 0.05, BallPhysics.WALL, 1);
        assertEquals(E_WALL * 10, b.vx, 1e-9);
        assertTrue(b.z > Pitch.GOAL_HEIGHT);
    }

    @Test
    void rollingBallComesBackOffTheSideWallAtTheWallRestitution() {
        BallPhysics ph = new BallPhysics(VACUUM);
        double a = VACUUM.rollingDeceleration();
        Ball b = new Ball();
        b.set(0, 30, R, 0, 8, 0);
        double d = Pitch.HALF_WIDTH - R - 30;
        double vImpact = Math.sqrt(64 - 2 * a * d);
        double dt = 1e-4;
        stepUntil(ph, b, dt, BallPhysics.WALL, 2);
        // At most dt of friction after the bounce.
        assertEquals(-E_WALL * vImpact, b.vy, a * dt + 1e-9);
        assertTrue(b.onGround(STD));
    }

    @Test
    void safetyNetPutsAStrayBallBackInside() {
        BallPhysics ph = new BallPhysics(STD);
        Surfaces frame = new Surfaces(STD);
        double[][] strays = {
            {60, 10, 1, 5, 0, 0}, {-56, -20, 0.5, -3, -1, 0}, {0, 40, 1, 0, 4, 0},
            {10, 0, -0.3, 2, 0, -4}, {56, 0, 3.5, 1, 0, 1}, {55.5, 3.65, 1, 0, 2, 0},
            {55, Pitch.GOAL_HALF_WIDTH + Pitch.POST_RADIUS, 1, 0, 0, 0},
        };
        for (double[] s : strays) {
            Ball b = new Ball();
            b.set(s[0], s[1], s[2], s[3], s[4], s[5]);
            ph.step(b, 0.01);
            assertInside(frame, b, -1, 0);
        }
    }

    @Test
    void tenThousandRandomKicksNeverLeaveTheFieldNorSinkIntoTheGround() {
        SplittableRandom rnd = new SplittableRandom(20240601L);
        BallPhysics ph = new BallPhysics(STD);
        Surfaces frame = new Surfaces(STD);
        Ball b = new Ball();
        int goals = 0;
        int posts = 0;
        for (int k = 0; k < 10_000; k++) {
            double x = rnd.nextDouble(-Pitch.HALF_LENGTH + R, Pitch.HALF_LENGTH - R);
            double y = rnd.nextDouble(-Pitch.HALF_WIDTH + R, Pitch.HALF_WIDTH - R);
            double heading;
            if (k % 3 == 0) {
                // A third aimed at a goal frame, so posts, bar and nets get their share.
                double gx = (k % 2 == 0 ? 1 : -1) * Pitch.HALF_LENGTH;
                double gy = rnd.nextDouble(-Pitch.GOAL_HALF_WIDTH - 0.5, Pitch.GOAL_HALF_WIDTH + 0.5);
                heading = Math.atan2(gy - y, gx - x);
            } else {
                heading = rnd.nextDouble(-Math.PI, Math.PI);
            }
            double speed = rnd.nextDouble(0, 35);
            double el = Math.toRadians(rnd.nextDouble(0, 60));
            double h = speed * Math.cos(el);
            b.set(x, y, R, h * Math.cos(heading), h * Math.sin(heading), speed * Math.sin(el),
                    rnd.nextDouble(-15, 15));
            for (int i = 0; i < 200; i++) {
                int f = ph.step(b, 0.05);
                if ((f & (BallPhysics.GOAL_PLUS_X | BallPhysics.GOAL_MINUS_X)) != 0) {
                    goals++;
                }
                if ((f & BallPhysics.POST) != 0) {
                    posts++;
                }
                assertInside(frame, b, k, i);
            }
        }
        assertTrue(goals > 100 && posts > 10, "goals " + goals + ", frame hits " + posts);
        assertEquals(0, ph.safetyCorrections(), "steps the contact handling let out");
    }

    private static void assertInside(Surfaces frame, Ball b, int kick, int step) {
        if (b.z < R - 1e-9 || !frame.contains(b.x, b.y, b.z, 1e-9)) {
            fail("kick " + kick + " step " + step + " outside: " + b);
        }
        for (int g = 0; g < 2; g++) {
            for (int k = Surfaces.POST_POS; k <= Surfaces.BAR; k++) {
                int e = Surfaces.GOAL_BASE + g * Surfaces.PER_GOAL + k;
                if (frame.value(e, b.x, b.y, b.z) < -1e-6) {
                    fail("kick " + kick + " step " + step + " inside the goal frame: " + b);
                }
            }
        }
    }
}
