package qsoccer.perception;

import java.util.Arrays;

/**
 * What one player knows of the world: for each other player and the ball, the last position he
 * perceived and when, and which sensor sees it right now. Actions aim with this, never with the truth.
 */
public final class Memory {
    /** Object index of the ball; players keep their match index 0-21. */
    public static final int BALL = 22;
    /** Number of objects a player can know about. */
    public static final int OBJECTS = 23;
    /** How old a sighting may be and still count as known (SPEC: memory younger than 3 s). */
    public static final double FRESH_SECONDS = 3.0;

    /** Sensor codes: which sense perceives an object now. */
    public static final byte NOT_SEEN = 0;
    public static final byte LEFT = 1;
    public static final byte CENTRE = 2;
    public static final byte RIGHT = 3;
    /** Felt by the short-range around-sense, outside the view cone. */
    public static final byte AROUND = 4;

    final double[] x = new double[OBJECTS];
    final double[] y = new double[OBJECTS];
    final double[] seenAt = new double[OBJECTS];
    final byte[] sensor = new byte[OBJECTS];
    double ballZ;
    double ballVx;
    double ballVy;

    /** An empty memory: nothing ever seen. */
    public Memory() {
        clear();
    }

    /** Forgets everything. */
    public void clear() {
        Arrays.fill(seenAt, Double.NEGATIVE_INFINITY);
        Arrays.fill(sensor, NOT_SEEN);
        Arrays.fill(x, 0);
        Arrays.fill(y, 0);
        ballZ = 0;
        ballVx = 0;
        ballVy = 0;
    }

    /** Remembered x of an object (world frame). */
    public double x(int obj) {
        return x[obj];
    }

    /** Remembered y of an object (world frame). */
    public double y(int obj) {
        return y[obj];
    }

    /** Remembered height of the ball. */
    public double ballZ() {
        return ballZ;
    }

    /** Estimated ball velocity along x, from the last two sightings. */
    public double ballVx() {
        return ballVx;
    }

    /** Estimated ball velocity along y. */
    public double ballVy() {
        return ballVy;
    }

    /** Time of the last sighting, or negative infinity if never seen. */
    public double seenAt(int obj) {
        return seenAt[obj];
    }

    /** Age of the memory of an object at time now. */
    public double age(int obj, double now) {
        return now - seenAt[obj];
    }

    /** Whether the object was perceived within {@link #FRESH_SECONDS}. */
    public boolean known(int obj, double now) {
        return now - seenAt[obj] < FRESH_SECONDS;
    }

    /** The sense that perceived the object at the last perception, or {@link #NOT_SEEN}. */
    public byte sensor(int obj) {
        return sensor[obj];
    }

    /** Whether the object is perceived at the last perception (by any sense). */
    public boolean seenNow(int obj) {
        return sensor[obj] != NOT_SEEN;
    }

    /** Stores a sighting; used by the sensors and by constructed test situations. */
    public void see(int obj, double px, double py, double now, byte sense) {
        x[obj] = px;
        y[obj] = py;
        seenAt[obj] = now;
        sensor[obj] = sense;
    }

    /** Stores the ball's height and estimated velocity along with its sighting. */
    public void seeBallMotion(double z, double vx, double vy) {
        ballZ = z;
        ballVx = vx;
        ballVy = vy;
    }

    /** Forgets what the senses report now, keeping the remembered positions. */
    void startPerception(double now) {
        Arrays.fill(sensor, NOT_SEEN);
    }
}
