package qsoccer.physics;

/**
 * The ball's mutable state: centre position (m), velocity (m/s) and spin (rad/s about the
 * vertical axis, positive counter-clockwise seen from above, which curls the ball to its left).
 * Plain public fields so the hot loop reads and writes it without calls or allocation.
 */
public final class Ball {
    public double x;
    public double y;
    public double z;
    public double vx;
    public double vy;
    public double vz;
    public double spin;

    /** Sets position and velocity; spin is left as it is (set the field to change it). */
    public void set(double x, double y, double z, double vx, double vy, double vz) {
        this.x = x;
        this.y = y;
        this.z = z;
        this.vx = vx;
        this.vy = vy;
        this.vz = vz;
    }

    /** Sets position, velocity and spin. */
    public void set(double x, double y, double z, double vx, double vy, double vz, double spin) {
        set(x, y, z, vx, vy, vz);
        this.spin = spin;
    }

    /** Copies every field of another ball. */
    public void copyFrom(Ball o) {
        set(o.x, o.y, o.z, o.vx, o.vy, o.vz, o.spin);
    }

    /** Speed in m/s. */
    public double speed() {
        return Math.sqrt(vx * vx + vy * vy + vz * vz);
    }

    /** Speed along the ground plane in m/s. */
    public double horizontalSpeed() {
        return Math.sqrt(vx * vx + vy * vy);
    }

    /**
     * Whether the ball rests or rolls on the ground: centre at one radius and no vertical speed.
     * The tolerance only absorbs rounding; BallPhysics puts a settled ball exactly at z = radius.
     */
    public boolean onGround(BallParameters p) {
        return z - p.radius() <= BallPhysics.GROUND_TOLERANCE && Math.abs(vz) <= BallPhysics.GROUND_TOLERANCE;
    }

    @Override
    public String toString() {
        return String.format("Ball[p=(%.4f, %.4f, %.4f) v=(%.4f, %.4f, %.4f) spin=%.3f]", x, y, z, vx, vy, vz, spin);
    }
}
