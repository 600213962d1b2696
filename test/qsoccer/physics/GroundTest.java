package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Laws of the ball on the ground: restitution at a bounce, settling, friction stopping a roll. */
class GroundTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final BallParameters VACUUM = STD.withoutDrag();
    private static final double R = STD.radius();

    @Test
    void droppedBallReboundsToRestitutionSquaredAndLosesHorizontalSpeed() {
        double h = 2;
        double e = VACUUM.groundRestitution();
        BallPhysics ph = new BallPhysics(VACUUM);
        Ball b = new Ball();
        b.set(0, 0, R + h, 1.5, 0, 0);
        boolean bounced = false;
        double maxAfter = 0;
        for (int i = 0; i < 300; i++) {
            int f = ph.step(b, 0.01);
            if ((f & BallPhysics.GROUND_BOUNCE) != 0) {
                if (bounced) {
                    break;
                }
                bounced = true;
                assertEquals(1.5 * VACUUM.groundTangentialRetention(), b.vx, 1e-12, "horizontal speed kept");
            }
            if (bounced) {
                maxAfter = Math.max(maxAfter, b.z - R);
            }
        }
        assertTrue(bounced);
        assertEquals(e * e * h, maxAfter, 0.01 * e * e * h, "rebound height");
    }

    @Test
    void aFeebleBounceSettlesIntoRolling() {
        BallPhysics ph = new BallPhysics(STD);
        Ball b = new Ball();
        b.set(0, 0, R + 0.01, 3, 0, 0);
        int flags = 0;
        for (int i = 0; i < 10; i++) {
            flags |= ph.step(b, 0.02);
        }
        assertTrue((flags & BallPhysics.GROUND_BOUNCE) != 0);
        assertTrue(b.onGround(STD), "settled: " + b);
        assertEquals(R, b.z, 0);
        assertEquals(0, b.vz, 0);
    }

    @Test
    void rollingBallStopsAtTheFrictionDistanceAndNeverReverses() {
        double v0 = 10;
        double expected = v0 * v0 / (2 * VACUUM.rollingDeceleration());
        BallPhysics ph = new BallPhysics(VACUUM);
        Ball b = new Ball();
        double ux = 0.8;
        double uy = 0.6;
        b.set(-50, -30, R, v0 * ux, v0 * uy, 0);
        double last = 0;
        for (int i = 0; i < 400; i++) {
            ph.step(b, 0.05);
            double along = (b.x + 50) * ux + (b.y + 30) * uy;
            assertTrue(along >= last, "never rolls back");
            assertTrue(b.vx * ux + b.vy * uy >= 0, "never reverses");
            last = along;
        }
        assertEquals(0, b.horizontalSpeed(), 0, "stopped");
        assertEquals(expected, last, 1e-3 * expected, "stopping distance");
        assertEquals(expected, ph.rollingDistance(v0), 1e-9 * expected);
    }

    @Test
    void rollingWithDragStopsWhereTheClosedFormSaysWhateverTheStep() {
        double coarse = rollDistance(0.05);
        double fine = rollDistance(0.001);
        double exact = new BallPhysics(STD).rollingDistance(10);
        assertEquals(exact, coarse, 1e-6);
        assertEquals(exact, fine, 1e-6);
        assertTrue(exact > 30 && exact < 40, "a 10 m/s pass rolls 30-40 m: " + exact);
    }

    private static double rollDistance(double dt) {
        BallPhysics ph = new BallPhysics(STD);
        Ball b = new Ball();
        b.set(-50, 0, R, 10, 0, 0);
        for (int i = 0; i < 30 / dt; i++) {
            ph.step(b, dt);
        }
        return b.x + 50;
    }
}
