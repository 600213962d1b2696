package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** Each surface's bounce law, on the contact itself: restitution along the normal, what happens along the surface, and spin. */
class SurfaceResponseTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final double R = STD.radius();
    private final Surfaces surfaces = new Surfaces(STD);

    private static double[] state(double x, double y, double z, double vx, double vy, double vz, double spin) {
        return new double[] {x, y, z, vx, vy, vz, spin};
    }

    @Test
    void aSteepBounceKeepsTheTangentialRetentionOfItsHorizontalSpeed() {
        // vz -5: friction could take 0.5 * (1 + 0.6) * 5 = 4 m/s, more than the 20 % of 10 m/s.
        double[] s = state(0, 0, R, 10, 0, -5, 0);
        surfaces.respond(Surfaces.GROUND, s);
        assertEquals(STD.groundTangentialRetention() * 10, s[Flight.VX], 1e-12);
        assertEquals(STD.groundRestitution() * 5, s[Flight.VZ], 1e-12);
    }

    @Test
    void aShallowBounceLosesOnlyWhatFrictionCanTakeFromTheNormalImpulse() {
        // vz -2: friction takes at most mu (1 + e) |vz| = 0.5 * 1.6 * 2 = 1.6 m/s, under 20 % of 10.
        double[] s = state(0, 0, R, 6, 8, -2, 0);
        surfaces.respond(Surfaces.GROUND, s);
        double cap = STD.bounceFriction() * (1 + STD.groundRestitution()) * 2;
        assertEquals(10 - cap, Math.hypot(s[Flight.VX], s[Flight.VY]), 1e-12, "horizontal speed");
        assertEquals(8.0 / 6.0, s[Flight.VY] / s[Flight.VX], 1e-12, "its direction unchanged");
        assertEquals(STD.groundRestitution() * 2, s[Flight.VZ], 1e-12);
    }

    @Test
    void aHopBelowTheSettleSpeedBecomesARoll() {
        double slow = STD.settleSpeed() / STD.groundRestitution() * 0.9;
        double[] s = state(0, 0, R, 3, 0, -slow, 0);
        surfaces.respond(Surfaces.GROUND, s);
        assertEquals(0, s[Flight.VZ], 0);
    }

    @Test
    void theSideWallReturnsTheNormalSpeedAtItsRestitutionAndKeepsTheRest() {
        double[] s = state(10, Pitch.HALF_WIDTH - R, 0.5, 4, 12, -1, 6);
        int flag = surfaces.respond(Surfaces.SIDE_POS, s);
        assertEquals(BallPhysics.WALL, flag);
        assertEquals(-STD.wallRestitution() * 12, s[Flight.VY], 1e-12);
        assertEquals(4, s[Flight.VX], 0, "along the wall: untouched");
        assertEquals(-1, s[Flight.VZ], 0);
        assertEquals(0, s[Flight.SPIN], 0, "a wall's friction stops the sidespin");
    }

    @Test
    void aPostReturnsTheNormalSpeedAtItsRestitutionAndKeepsTheTangentialSpeed() {
        // A ball touching the +y post of the +x goal from the field side, 45 degrees round it.
        double axisX = Pitch.HALF_LENGTH;
        double axisY = Pitch.GOAL_HALF_WIDTH + Pitch.POST_RADIUS;
        double reach = R + Pitch.POST_RADIUS;
        double nx = -Math.sqrt(0.5);
        double ny = Math.sqrt(0.5);
        double[] s = state(axisX + nx * reach, axisY + ny * reach, 1.0, 10, 0, 0, 3);
        int flag = surfaces.respond(Surfaces.GOAL_BASE + Surfaces.POST_POS, s);
        assertEquals(BallPhysics.POST, flag);
        double vn = s[Flight.VX] * nx + s[Flight.VY] * ny;
        double vt = s[Flight.VX] * ny - s[Flight.VY] * nx;
        double vnIn = 10 * nx;
        double vtIn = 10 * ny;
        assertEquals(-STD.postRestitution() * vnIn, vn, 1e-12, "normal speed reversed at e = 0.7");
        assertEquals(vtIn, vt, 1e-12, "tangential speed kept");
        assertEquals(0, s[Flight.VZ], 0);
        assertEquals(0, s[Flight.SPIN], 0);
    }

    @Test
    void theNetStopsTheBallMostlyAndDragsItAlong() {
        double backX = Pitch.HALF_LENGTH + Pitch.GOAL_DEPTH - R;
        double[] s = state(backX, 0.5, 1.0, 20, 4, -2, 0);
        int flag = surfaces.respond(Surfaces.GOAL_BASE + Surfaces.NET_BACK, s);
        assertEquals(BallPhysics.NET, flag);
        assertEquals(-STD.netRestitution() * 20, s[Flight.VX], 1e-12, "3 m/s back out of 20");
        assertEquals(STD.netTangentialRetention() * 4, s[Flight.VY], 1e-12);
        assertEquals(STD.netTangentialRetention() * -2, s[Flight.VZ], 1e-12);
    }

    @Test
    void aBallAlreadyLeavingASurfaceIsLeftAlone() {
        double[] s = state(10, Pitch.HALF_WIDTH - R, 0.5, 4, -12, 0, 0);
        surfaces.respond(Surfaces.SIDE_POS, s);
        assertEquals(-12, s[Flight.VY], 0);
        double[] g = state(0, 0, R, 5, 0, 3, 0);
        surfaces.respond(Surfaces.GROUND, g);
        assertEquals(3, g[Flight.VZ], 0);
        assertEquals(5, g[Flight.VX], 0);
    }
}
