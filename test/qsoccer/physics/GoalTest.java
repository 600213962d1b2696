package qsoccer.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** What counts as a goal, and how posts and bar decide by geometry alone. */
class GoalTest {
    private static final BallParameters STD = BallParameters.STANDARD;
    private static final double R = STD.radius();
    private static final double L = Pitch.HALF_LENGTH;
    private static final double POST_Y = Pitch.GOAL_HALF_WIDTH + Pitch.POST_RADIUS;
    private static final double BAR_Z = Pitch.GOAL_HEIGHT + Pitch.POST_RADIUS;

    /** Outcome of letting a ball go for some seconds. */
    private record Run(int goalsPlus, int goalsMinus, int flags, Ball end) {}

    private static Run run(Ball b, double seconds, double dt) {
        BallPhysics ph = new BallPhysics(STD);
        int plus = 0;
        int minus = 0;
        int all = 0;
        for (int i = 0; i < seconds / dt; i++) {
            int f = ph.step(b, dt);
            plus += (f & BallPhysics.GOAL_PLUS_X) != 0 ? 1 : 0;
            minus += (f & BallPhysics.GOAL_MINUS_X) != 0 ? 1 : 0;
            all |= f;
        }
        return new Run(plus, minus, all, b);
    }

    private static Ball roll(double x, double y, double vx, double vy) {
        Ball b = new Ball();
        b.set(x, y, R, vx, vy, 0);
        return b;
    }

    @Test
    void ballStoppingJustShortOfTheWholeLineIsNoGoal() {
        BallPhysics ph = new BallPhysics(STD);
        double target = L + R - 0.005 - 50;
        Run r = run(roll(50, 0.5, ph.groundSpeedToReach(target, 0), 0), 10, 0.05);
        assertEquals(0, r.goalsPlus());
        assertEquals(L + R - 0.005, r.end().x, 1e-6, "stopped over the line but not wholly");
    }

    @Test
    void ballWhollyOverTheLineBetweenThePostsIsOneGoal() {
        BallPhysics ph = new BallPhysics(STD);
        Run r = run(roll(50, 0.5, ph.groundSpeedToReach(L + R + 0.02 - 50, 0), 0), 10, 0.05);
        assertEquals(1, r.goalsPlus());
        assertEquals(0, r.goalsMinus());

        // A hard shot: caught by the net (it may dribble back out), still exactly one goal.
        Run hard = run(roll(40, -1, 30, 0), 10, 0.05);
        assertEquals(1, hard.goalsPlus());
        assertTrue((hard.flags() & BallPhysics.NET) != 0);
        assertTrue(hard.end().vx <= 0 && hard.end().speed() < 5, "the net took its pace: " + hard.end());

        Run other = run(roll(-40, 2, -25, 0), 10, 0.05);
        assertEquals(1, other.goalsMinus());
        assertEquals(0, other.goalsPlus());
    }

    @Test
    void ballRolledOverTheLineOutsideThePostsComesBackOffTheWall() {
        Run r = run(roll(50, POST_Y + 1, 8, 0), 3, 0.05);
        assertEquals(0, r.goalsPlus());
        assertTrue((r.flags() & BallPhysics.WALL) != 0);
        assertTrue(r.end().vx <= 0 && r.end().x < L - R + 1e-9, "back in the field: " + r.end());
    }

    @Test
    void ballOverTheBarIsNoGoal() {
        Ball b = new Ball();
        b.set(45, 0, 3.0, 20, 0, 3);
        Run r = run(b, 5, 0.05);
        assertEquals(0, r.goalsPlus());
        assertTrue((r.flags() & BallPhysics.WALL) != 0);
    }

    @Test
    void ballStraightAtThePostBouncesBackIntoTheField() {
        for (int rep = 0; rep < 2; rep++) {
            Run r = run(roll(48, POST_Y, 15, 0), 5, 0.05);
            assertEquals(0, r.goalsPlus(), "no goal off the post's face");
            assertTrue((r.flags() & BallPhysics.POST) != 0);
            assertTrue(r.end().x < L - 1, "back out: " + r.end());
        }
        assertFalse(new BallPhysics(STD).wouldScore(roll(48, POST_Y, 15, 0), 1, 5, 0.05));
        assertFalse(new BallPhysics(STD).wouldScore(roll(-48, -POST_Y, -15, 0), -1, 5, 0.05));
    }

    @Test
    void ballClippingTheInsideOfThePostGoesIn() {
        Ball first = null;
        for (int rep = 0; rep < 2; rep++) {
            Run r = run(roll(48, POST_Y - 0.13, 15, 0), 5, 0.05);
            assertEquals(1, r.goalsPlus(), "in off the post");
            assertTrue((r.flags() & BallPhysics.POST) != 0);
            if (first == null) {
                first = r.end();
            } else {
                assertEquals(first.toString(), r.end().toString(), "deterministic");
            }
        }
        assertTrue(new BallPhysics(STD).wouldScore(roll(48, POST_Y - 0.13, 15, 0), 1, 5, 0.05));
        // The mirror image at the other goal's other post.
        Run mirror = run(roll(-48, -(POST_Y - 0.13), -15, 0), 5, 0.05);
        assertEquals(1, mirror.goalsMinus());
    }

    @Test
    void ballHittingTheUndersideOfTheBarGoesDownIntoTheGoal() {
        Ball b = flatShotAt(BAR_Z - 0.14);
        Run r = run(b, 5, 0.01);
        assertTrue((r.flags() & BallPhysics.POST) != 0, "hit the bar");
        assertEquals(1, r.goalsPlus(), "in off the bar");
    }

    @Test
    void ballHittingTheTopOfTheBarGoesUpAndOut() {
        Run r = run(flatShotAt(BAR_Z + 0.08), 5, 0.01);
        assertTrue((r.flags() & BallPhysics.POST) != 0, "hit the bar");
        assertEquals(0, r.goalsPlus(), "up and out");
        assertTrue(r.end().x < L - R + 1e-9);
        assertFalse(new BallPhysics(STD).wouldScore(flatShotAt(BAR_Z + 0.08), 1, 5, 0.01));
    }

    /** A 20 m/s shot along +x whose centre is at height z as it reaches the goal frame. */
    private static Ball flatShotAt(double z) {
        // Vacuum-level rise over the last metre: start a metre out, aiming to peak at the bar.
        double t = 1.0 / 20;
        double vz = STD.gravity() * t;
        Ball b = new Ball();
        b.set(L - 1 - R, 0.3, z - 0.5 * STD.gravity() * t * t, 20, 0, vz);
        return b;
    }
}
