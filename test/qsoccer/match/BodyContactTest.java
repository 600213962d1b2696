package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** Bodies never pass through each other: not when they overlap, not when they close faster than two radii a step. */
class BodyContactTest {
    private static final double MIN_D = 2 * Player.BODY_RADIUS;

    private final Match match = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(1));
    private final Player a = match.player(7);
    private final Player b = match.player(18);

    /** Places a and b where a step began and where it ended, at the velocities of that step. */
    private void step(double ax0, double ay0, double ax1, double ay1, double bx0, double by0, double bx1, double by1) {
        place(a, ax0, ay0, ax1, ay1);
        place(b, bx0, by0, bx1, by1);
        Motion.separate(new Player[] {a, b});
    }

    private static void place(Player p, double x0, double y0, double x1, double y1) {
        p.stepStartX = x0;
        p.stepStartY = y0;
        p.x = x1;
        p.y = y1;
        p.vx = (x1 - x0) / Match.DT;
        p.vy = (y1 - y0) / Match.DT;
    }

    @Test
    void twoSprintersHeadOnWhoseCentresPassWithinAStepArePushedBackToTheSideTheyMetOn() {
        // 9 m/s each, 0.75 m apart: 0.9 m of closing in one step puts b's centre 0.15 m behind a's.
        step(0, 0, 0.45, 0, 0.75, 0, 0.30, 0);
        assertTrue(b.x > a.x, "b stays on the +x side: a " + a.x + ", b " + b.x);
        assertEquals(MIN_D, b.x - a.x, 1e-9, "and just touches a");
        assertTrue(b.vx - a.vx >= -1e-9, "their closing speed is taken out: " + (b.vx - a.vx));
    }

    @Test
    void aPairThatTunnelsRightThroughInOneStepIsCaughtToo() {
        // So fast that the bodies do not even overlap at the end of the step.
        step(0, 0, 0.9, 0, 0.75, 0, -0.15, 0);
        assertTrue(b.x - a.x >= MIN_D - 1e-9, "b back on the +x side, apart: " + (b.x - a.x));
    }

    @Test
    void anObliqueCrossingEndsOnTheContactSideButKeepsItsSideways() {
        // b comes in at 0.3 m to the side; their centres pass the contact tangent within the step.
        step(0, 0, 0, 0, 1.0, 0.3, -0.4, 0.3);
        double dx = b.x - a.x;
        double dy = b.y - a.y;
        // First contact where |(x, 0.3)| = 0.7 on the way in: x = sqrt(0.49 - 0.09).
        double cx = Math.sqrt(MIN_D * MIN_D - 0.09) / MIN_D;
        double cy = 0.3 / MIN_D;
        assertEquals(MIN_D, dx * cx + dy * cy, 1e-9, "exactly touching along the contact normal");
        assertTrue(Math.hypot(dx, dy) >= MIN_D - 1e-9, "no overlap: " + Math.hypot(dx, dy));
    }

    @Test
    void anOrdinaryOverlapIsStillPushedApartAlongTheLineBetweenTheCentres() {
        // A slow contact: the centres do not cross, so the old rule holds to the last digit.
        step(0, 0, 0.1, 0, 0.8, 0.2, 0.6, 0.2);
        double dx = b.x - a.x;
        double dy = b.y - a.y;
        assertEquals(MIN_D, Math.hypot(dx, dy), 1e-9, "touching");
        assertEquals(0.2 / 0.5, dy / dx, 1e-9, "along the end-of-step line (0.5, 0.2)");
    }

    @Test
    void playersRunningFlatOutAtEachOtherGoRoundEachOtherNotThrough() {
        a.x = -10;
        a.y = 0.1;
        a.vx = a.topSpeed;
        a.vy = 0;
        a.heading = 0;
        a.runTo(30, 0.1, a.topSpeed);
        b.x = 10;
        b.y = 0;
        b.vx = -b.topSpeed;
        b.vy = 0;
        b.heading = Math.PI;
        b.runTo(-30, 0, b.topSpeed);
        assertTrue(a.topSpeed + b.topSpeed > 14, "closing faster than two radii a step: " + (a.topSpeed + b.topSpeed));
        Player[] two = {a, b};
        double px = b.x - a.x;
        double py = b.y - a.y;
        for (int s = 1; s <= 60; s++) {
            Motion.move(a, s * Match.DT, false);
            Motion.move(b, s * Match.DT, false);
            Motion.separate(two);
            double dx = b.x - a.x;
            double dy = b.y - a.y;
            assertTrue(Math.hypot(dx, dy) >= MIN_D - 1e-9, "step " + s + ": overlap " + Math.hypot(dx, dy));
            // From one step's end to the next, b moves round a, never through him: the straight
            // line between the two relative positions stays outside a's body but for a chord's sag.
            double ex = dx - px;
            double ey = dy - py;
            double ee = ex * ex + ey * ey;
            double t = ee == 0 ? 0 : Math.max(0, Math.min(1, -(px * ex + py * ey) / ee));
            double closest = Math.hypot(px + ex * t, py + ey * t);
            assertTrue(closest >= MIN_D - 0.05, "step " + s + ": the centres came " + closest + " m apart");
            px = dx;
            py = dy;
        }
    }
}
