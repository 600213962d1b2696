package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Laws of the airborne ball: vacuum projectile, drag only dissipating, step independence, Magnus. */
class FlightTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final BallParameters VACUUM = STD.withoutDrag();
    private static final double R = STD.radius();
    private static final double G = STD.gravity();

    private static Ball kick(double x, double speed, double elevationDeg, double spin) {
        double el = Math.toRadians(elevationDeg);
        Ball b = new Ball();
        b.set(x, 0, R, speed * Math.cos(el), 0, speed * Math.sin(el), spin);
        return b;
    }

    @Test
    void vacuumApexAndFlightTimeMatchTheProjectileFormulas() {
        double v = 20;
        double el = Math.toRadians(40);
        double vz = v * Math.sin(el);
        double apex = vz * vz / (2 * G);
        double time = 2 * vz / G;
        double range = v * Math.cos(el) * time;

        BallPhysics ph = new BallPhysics(VACUUM);
        Ball b = kick(-30, 20, 40, 0);
        double maxZ = b.z;
        for (int i = 0; i < 1000; i++) {
            int f = ph.step(b, 0.01);
            if ((f & BallPhysics.GROUND_BOUNCE) != 0) {
                break;
            }
            maxZ = Math.max(maxZ, b.z);
        }
        assertEquals(apex, maxZ - R, 0.01 * apex, "apex height");

        Ball out = new Ball();
        double t = new BallPhysics(VACUUM).landing(kick(-30, 20, 40, 0), 0.05, out);
        assertEquals(time, t, 0.01 * time, "flight time");
        assertEquals(range, out.x + 30, 0.01 * range, "range");
    }

    @Test
    void dragShortensTheRangeAndOnlyTakesEnergyAway() {
        Ball out = new Ball();
        double vacuum = new BallPhysics(VACUUM).landing(kick(-40, 25, 30, 0), 0.01, out);
        double vacuumRange = out.x + 40;
        new BallPhysics(STD).landing(kick(-40, 25, 30, 0), 0.01, out);
        double dragRange = out.x + 40;
        assertTrue(vacuum > 0 && dragRange < 0.95 * vacuumRange,
                "drag range " + dragRange + " vs vacuum " + vacuumRange);

        BallPhysics ph = new BallPhysics(STD);
        Ball b = kick(-40, 25, 30, 0);
        double lastH = b.horizontalSpeed();
        double lastE = energy(b);
        int steps = 0;
        while ((ph.step(b, 0.01) & BallPhysics.GROUND_BOUNCE) == 0) {
            double h = b.horizontalSpeed();
            double e = energy(b);
            assertTrue(h < lastH, "horizontal speed must drop at step " + steps);
            assertTrue(e < lastE, "mechanical energy must drop at step " + steps);
            lastH = h;
            lastE = e;
            steps++;
        }
        assertTrue(steps > 100, "flight lasted " + steps + " steps");
    }

    private static double energy(Ball b) {
        double v = b.speed();
        return 0.5 * v * v + G * b.z;
    }

    @Test
    void landingPointBarelyDependsOnTheStep() {
        assertSameLanding(0.05, 0.0125);
        assertSameLanding(0.02, 0.005);
    }

    private static void assertSameLanding(double coarse, double fine) {
        Ball a = new Ball();
        Ball b = new Ball();
        new BallPhysics(STD).landing(kick(-45, 25, 30, 0), coarse, a);
        new BallPhysics(STD).landing(kick(-45, 25, 30, 0), fine, b);
        double da = a.x + 45;
        double db = b.x + 45;
        assertEquals(db, da, 0.01 * db, "dt " + coarse + " vs " + fine);
        // Far better than asked: the contact time is found inside the step.
        assertEquals(db, da, 1e-4, "dt " + coarse + " vs " + fine);
    }

    @Test
    void bouncesAreResolvedAtTheirTrueContactTime() {
        double[] coarse = bounceXs(0.05);
        double[] fine = bounceXs(0.001);
        for (int i = 0; i < coarse.length; i++) {
            assertEquals(fine[i], coarse[i], 0.01, "bounce " + i + " x");
        }
    }

    /** x of the first three ground contacts of a 22 m/s kick at 35 degrees. */
    private static double[] bounceXs(double dt) {
        BallPhysics ph = new BallPhysics(STD);
        Ball b = kick(-50, 22, 35, 0);
        double[] xs = new double[3];
        int found = 0;
        for (int i = 0; i < 20 / dt && found < xs.length; i++) {
            if ((ph.step(b, dt) & BallPhysics.GROUND_BOUNCE) != 0) {
                xs[found++] = ph.groundContactX();
            }
        }
        assertEquals(xs.length, found, "bounces at dt " + dt);
        return xs;
    }

    @Test
    void positiveSpinCurlsTheBallToTheLeftOfItsPath() {
        Ball out = new Ball();
        new BallPhysics(STD).landing(kick(-40, 25, 10, 0), 0.02, out);
        assertEquals(0, out.y, 1e-12, "no spin flies straight");

        new BallPhysics(STD).landing(kick(-40, 25, 10, 8), 0.02, out);
        double left = out.y;
        assertTrue(left > 0.3, "spin +8 should curl left (+y): " + left);
        new BallPhysics(STD).landing(kick(-40, 25, 10, -8), 0.02, out);
        assertEquals(-left, out.y, 1e-9, "spin -8 curls right by the same amount");

        // The bend over a 25 m shot with a few rad/s of spin is of the order of metres.
        BallPhysics ph = new BallPhysics(STD);
        Ball b = new Ball();
        b.set(-30, 0, 1.5, 25, 0, 2.5, 8);
        while (b.x < -5) {
            ph.step(b, 0.01);
        }
        assertTrue(b.y > 1 && b.y < 3, "bend over 25 m: " + b.y);
    }

    @Test
    void theMagnusForceAloneTurnsTheBallOnACircleAtConstantSpeed() {
        // No gravity, drag or spin decay: a = k w (-vy, vx) turns the velocity at k w rad/s and
        // leaves the speed alone, so the ball runs on a circle of radius v / (k w).
        BallParameters p = new BallParameters(STD.radius(), STD.mass(), 0, 0, STD.rollingFriction(),
                STD.groundRestitution(), STD.groundTangentialRetention(), STD.bounceFriction(),
                STD.settleSpeed(), STD.wallRestitution(), STD.postRestitution(), STD.netRestitution(),
                STD.netTangentialRetention(), STD.magnus(), 0, STD.groundSpinDecay());
        Flight f = new Flight(p);
        double v = 25;
        double w = 8;
        double rate = STD.magnus() * w;
        assertEquals(0.16, rate, 1e-12, "k = 0.02 per rad: 0.16 rad/s of turn at 8 rad/s of spin");
        double[] a = {0, 0, 5, v, 0, 0, w};
        double[] b = new double[Flight.SIZE];
        double dt = 0.01;
        for (int i = 0; i < 100; i++) {
            f.rk4(a, dt, b);
            Flight.copy(b, a);
        }
        double t = 1.0;
        double radius = v / rate;
        assertEquals(v, Math.hypot(a[Flight.VX], a[Flight.VY]), 1e-9, "speed kept");
        assertEquals(rate * t, Math.atan2(a[Flight.VY], a[Flight.VX]), 1e-9, "turned by k w t");
        assertEquals(radius * Math.sin(rate * t), a[Flight.X], 1e-6, "on the circle: x");
        assertEquals(radius * (1 - Math.cos(rate * t)), a[Flight.Y], 1e-6, "on the circle: y (2.0 m of bend)");
        assertEquals(5, a[Flight.Z], 0, "the curl is horizontal");
    }

    @Test
    void aFallingBallFollowsQuadraticDragToItsTerminalVelocity() {
        // Falling from rest with a = -g + k v^2: v(t) = vt tanh(g t / vt), vt = sqrt(g / k).
        double k = STD.drag();
        double vt = Math.sqrt(G / k);
        assertEquals(27.2, vt, 0.05, "a size-5 ball's terminal velocity with Cd 0.25");
        BallPhysics ph = new BallPhysics(STD);
        Ball b = new Ball();
        b.set(0, 0, 2000, 0, 0, 0, 0);
        double dt = 0.01;
        for (int step = 1; step <= 3000; step++) {
            ph.step(b, dt);
            double t = step * dt;
            if (step == 100 || step == 200 || step == 3000) {
                double expected = vt * Math.tanh(G * t / vt);
                assertEquals(-expected, b.vz, 2e-3 * expected, "fall speed after " + t + " s");
            }
        }
    }

    @Test
    void spinDecaysExponentiallyInFlight() {
        BallPhysics ph = new BallPhysics(STD);
        Ball b = new Ball();
        b.set(0, 0, 500, 0, 0, 0, 10);
        double dt = 0.01;
        for (int step = 0; step < 200; step++) {
            ph.step(b, dt);
        }
        assertEquals(10 * Math.exp(-STD.spinDecay() * 2.0), b.spin, 0.005 * 10 * Math.exp(-STD.spinDecay() * 2.0),
                "spin after 2 s in the air");
    }
}
