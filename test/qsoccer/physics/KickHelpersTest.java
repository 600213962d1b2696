package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The inverse helpers behind passes and lofted balls hit their targets when simulated. */
class KickHelpersTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final double R = STD.radius();

    @Test
    void groundSpeedToReachStopsTheBallAtTheDistance() {
        for (BallParameters p : new BallParameters[] {STD, STD.withoutDrag()}) {
            BallPhysics ph = new BallPhysics(p);
            for (double d : new double[] {3, 12, 30, 60}) {
                Ball b = new Ball();
                b.set(-50, 0, R, ph.groundSpeedToReach(d, 0), 0, 0);
                for (int i = 0; i < 600; i++) {
                    ph.step(b, 0.05);
                }
                assertEquals(d, b.x + 50, 0.02 * d, "stop distance " + d);
            }
        }
    }

    @Test
    void groundSpeedToReachArrivesWithTheAskedSpeed() {
        BallPhysics ph = new BallPhysics(STD);
        double d = 25;
        double arrive = 6;
        Ball b = new Ball();
        b.set(-50, 0, R, ph.groundSpeedToReach(d, arrive), 0, 0);
        double dt = 0.001;
        while (b.x + 50 < d) {
            ph.step(b, dt);
        }
        assertEquals(arrive, b.vx, 0.02 * arrive);
        assertTrue(ph.groundSpeedToReach(d, arrive) > Math.sqrt(arrive * arrive + 2 * STD.rollingDeceleration() * d),
                "drag asks for more than friction alone");
    }

    @Test
    void launchSpeedForCarryLandsTheBallAtTheDistance() {
        BallPhysics ph = new BallPhysics(STD);
        Ball out = new Ball();
        for (double deg : new double[] {15, 30, 45, 60}) {
            for (double d : new double[] {10, 30, 55}) {
                double el = Math.toRadians(deg);
                double v = ph.launchSpeedForCarry(d, el);
                Ball b = new Ball();
                b.set(-50, 0, R, v * Math.cos(el), 0, v * Math.sin(el));
                ph.landing(b, 0.05, out);
                assertEquals(d, out.x + 50, 0.02 * d, "carry " + d + " at " + deg + " deg, v " + v);
                double vacuum = Math.sqrt(d * STD.gravity() / Math.sin(2 * el));
                assertTrue(v > vacuum, "drag needs more than the vacuum speed");
            }
        }
        assertThrows(IllegalArgumentException.class, () -> ph.launchSpeedForCarry(10, 0));
    }

    @Test
    void launchSpeedForCarryInVacuumIsTheTextbookFormula() {
        BallPhysics ph = new BallPhysics(STD.withoutDrag());
        double el = Math.toRadians(35);
        double v = ph.launchSpeedForCarry(40, el);
        assertEquals(Math.sqrt(40 * STD.gravity() / Math.sin(2 * el)), v, 1e-6);
    }
}
