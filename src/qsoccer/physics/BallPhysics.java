package qsoccer.physics;

import static qsoccer.physics.Flight.SPIN;
import static qsoccer.physics.Flight.VX;
import static qsoccer.physics.Flight.VY;
import static qsoccer.physics.Flight.VZ;
import static qsoccer.physics.Flight.X;
import static qsoccer.physics.Flight.Y;
import static qsoccer.physics.Flight.Z;

import qsoccer.geom.Num;

/**
 * Moves the ball through the closed field: RK4 flight with drag and Magnus, exact rolling, and
 * every contact (ground, walls, nets, posts, bar) resolved at its true time inside the step, so
 * results barely depend on the step length. One instance per match: it keeps preallocated
 * scratch state and is not thread-safe.
 *
 * <p>{@link #step} allocates nothing. A goal flag is reported on the step in which the ball's
 * centre goes from short of the goal line plus one radius to at or beyond it inside the mouth,
 * i.e. the step the whole ball has crossed the line: once per crossing.
 */
public final class BallPhysics {
    /** The ball touched the ground (a bounce, or a landing that settled into rolling). */
    public static final int GROUND_BOUNCE = 1;
    /** The ball bounced off a side wall or an end wall outside the goal mouth. */
    public static final int WALL = 1 << 1;
    /** The ball hit a post or the crossbar. */
    public static final int POST = 1 << 2;
    /** The ball was caught by a net's back, side or roof. */
    public static final int NET = 1 << 3;
    /** The whole ball crossed the goal line at x = +55 between the posts and under the bar. */
    public static final int GOAL_PLUS_X = 1 << 4;
    /** The whole ball crossed the goal line at x = -55 between the posts and under the bar. */
    public static final int GOAL_MINUS_X = 1 << 5;

    /** Slack in the on-ground test; only absorbs rounding of states set from outside. */
    static final double GROUND_TOLERANCE = 1e-6;

    /** Contacts resolved in one step before the rest of it is integrated without any. */
    private static final int MAX_EVENTS = 16;
    /** Near a goal frame the path is sampled at least this often (m) to find post contacts. */
    private static final double FRAME_SAMPLE_SPACING = 0.05;
    private static final int MAX_SAMPLES = 256;
    /** Step of the simulated flights behind launchSpeedForCarry. */
    private static final double CARRY_DT = 0.02;
    private static final double MAX_LAUNCH_SPEED = 80;
    private static final double TOL = Surfaces.TOLERANCE;

    private final BallParameters params;
    private final Flight flight;
    private final Surfaces surfaces;
    private final double r;
    private final Rolling roll;
    private final double groundSpinDecay;

    // State at the start and at the end of the current sub-step (Flight slot layout).
    private final double[] s0 = new double[Flight.SIZE];
    private final double[] s1 = new double[Flight.SIZE];
    private final double[] gPrev = new double[Surfaces.COUNT];
    private final Ball scratch = new Ball();
    private final Ball contact = new Ball();

    // The motion over the current sub-step: either flight (Hermite between s0 and s1) or
    // rolling (closed form along a fixed direction).
    private boolean rolling;
    private double segH;
    private double rollUx;
    private double rollUy;
    // Output of positionAt().
    private double px;
    private double py;
    private double pz;
    // Output of findEvent(): when the contact it found happens, seconds into the sub-step.
    private double eventTime;

    private double contactTime = Double.NaN;
    private long corrections;

    /** A physics engine for a ball with these constants. */
    public BallPhysics(BallParameters params) {
        this.params = params;
        this.flight = new Flight(params);
        this.surfaces = new Surfaces(params);
        this.r = params.radius();
        this.roll = new Rolling(params.rollingDeceleration(), params.drag());
        this.groundSpinDecay = params.groundSpinDecay();
    }

    /** The constants this engine uses. */
    public BallParameters parameters() {
        return params;
    }

    /** The goal flag for the goal at x = goalSign * 55. */
    public static int goalFlag(int goalSign) {
        return goalSign > 0 ? GOAL_PLUS_X : GOAL_MINUS_X;
    }

    /**
     * Advances the ball by dt seconds and returns the events of that time as a bit set of
     * {@link #GROUND_BOUNCE}, {@link #WALL}, {@link #POST}, {@link #NET}, {@link #GOAL_PLUS_X} and
     * {@link #GOAL_MINUS_X}. Allocation-free.
     */
    public int step(Ball b, double dt) {
        contactTime = Double.NaN;
        load(b);
        // A state placed from outside (a kick, a restart) may sit a hair outside; not counted.
        surfaces.confine(s0);
        int flags = 0;
        double done = 0;
        double remaining = dt;
        int events = 0;
        while (remaining > 0) {
            beginSegment(remaining);
            int e = events < MAX_EVENTS ? findEvent() : -1;
            if (e < 0) {
                flags |= goalCrossing();
                Flight.copy(s1, s0);
                break;
            }
            double t = eventTime;
            advanceTo(t);
            if (e == Surfaces.GROUND && Double.isNaN(contactTime)) {
                contactTime = done + t;
                contact.set(s1[X], s1[Y], r, s1[VX], s1[VY], s1[VZ], s1[SPIN]);
            }
            flags |= surfaces.respond(e, s1);
            flags |= goalCrossing();
            Flight.copy(s1, s0);
            remaining -= t;
            done += t;
            events++;
        }
        if (surfaces.confine(s0)) {
            corrections++;
        }
        store(b);
        return flags;
    }

    /** Seconds into the most recent step of its first ground contact; NaN if it had none. */
    public double groundContactTime() {
        return contactTime;
    }

    /** x of the first ground contact in the most recent step; NaN if it had none. */
    public double groundContactX() {
        return Double.isNaN(contactTime) ? Double.NaN : contact.x;
    }

    /** y of the first ground contact in the most recent step; NaN if it had none. */
    public double groundContactY() {
        return Double.isNaN(contactTime) ? Double.NaN : contact.y;
    }

    /**
     * How many steps ended with the ball outside the field or the ground and had to be clamped
     * back. The contact handling should keep this at zero; it is here so tests can say so.
     */
    public long safetyCorrections() {
        return corrections;
    }

    // ---------------------------------------------------------------- helpers for kicks

    /**
     * Initial ground speed (m/s) for a rolling ball to cover distance (m) and still roll at
     * arrivalSpeed there, with friction and drag; exact for this model.
     */
    public double groundSpeedToReach(double distance, double arrivalSpeed) {
        return roll.speedToReach(distance, arrivalSpeed);
    }

    /** Distance (m) a ball rolling at speed covers before it stops, with friction and drag. */
    public double rollingDistance(double speed) {
        return roll.stopDistance(speed);
    }

    /**
     * Launch speed (m/s) so that a kick from the ground at this elevation (radians, strictly
     * between 0 and pi/2), without spin, first touches the ground at this horizontal distance,
     * drag included. Starts from the vacuum formula and refines by secant iterations over
     * simulated flights (a few hundred RK4 steps: fine for kicks, not for the inner loop). A
     * distance beyond reach at 80 m/s returns 80.
     */
    public double launchSpeedForCarry(double distance, double elevationRad) {
        if (!(elevationRad > 0 && elevationRad < Math.PI / 2)) {
            throw new IllegalArgumentException("elevation must be in (0, pi/2): " + elevationRad);
        }
        if (!(distance > 0)) {
            return 0;
        }
        double g = params.gravity();
        double va = Num.min(MAX_LAUNCH_SPEED, Math.sqrt(distance * g / Math.sin(2 * elevationRad)));
        double fa = freeCarry(va, elevationRad) - distance;
        if (Math.abs(fa) <= 1e-6 * distance) {
            return va;
        }
        // Carry grows roughly as v^2, which gives a second guess close to the answer.
        double vb = Num.min(MAX_LAUNCH_SPEED, va * Math.sqrt(distance / Num.max(1e-9, fa + distance)));
        if (vb == va) {
            return va;
        }
        double fb = freeCarry(vb, elevationRad) - distance;
        for (int i = 0; i < 30 && Math.abs(fb) > 1e-5 * distance && fb != fa; i++) {
            double vc = vb - fb * (vb - va) / (fb - fa);
            vc = Num.max(0.5 * vb, Num.min(Num.min(2 * vb, MAX_LAUNCH_SPEED), vc));
            va = vb;
            fa = fb;
            vb = vc;
            fb = freeCarry(vb, elevationRad) - distance;
            if (vb == MAX_LAUNCH_SPEED && fb < 0) {
                break;
            }
        }
        return vb;
    }

    /**
     * Whether the ball, left alone from this state, would score in the goal at
     * x = goalSign * 55 within maxSeconds, simulated at step dt. Stops early once the ball
     * scores elsewhere, stops, or no longer moves toward that goal. Uses step() on internal
     * scratch, so it overwrites the ground-contact readings of the last step.
     */
    public boolean wouldScore(Ball from, int goalSign, double maxSeconds, double dt) {
        Ball s = scratch;
        s.copyFrom(from);
        int want = goalFlag(goalSign);
        double line = Pitch.HALF_LENGTH;
        int steps = (int) Math.ceil(maxSeconds / dt);
        for (int i = 0; i < steps; i++) {
            int f = step(s, dt);
            if ((f & want) != 0) {
                return true;
            }
            if ((f & (GOAL_PLUS_X | GOAL_MINUS_X)) != 0) {
                return false;
            }
            boolean inGoal = goalSign * s.x > line;
            if (!inGoal && goalSign * s.vx <= 0) {
                return false;
            }
        }
        return false;
    }

    /**
     * Simulates the ball from this state at step dt until it first touches the ground, writes
     * its state at that instant (velocity before the bounce) into out and returns the time in
     * seconds; 0 (and out = from) if it is already on the ground; NaN if it stays up for 60 s.
     * Uses step() on internal scratch, so walls, posts and nets take part.
     */
    public double landing(Ball from, double dt, Ball out) {
        Ball s = scratch;
        s.copyFrom(from);
        if (s.onGround(params)) {
            out.copyFrom(s);
            return 0;
        }
        double t = 0;
        int steps = (int) Math.ceil(60 / dt);
        for (int i = 0; i < steps; i++) {
            int f = step(s, dt);
            if ((f & GROUND_BOUNCE) != 0) {
                out.copyFrom(contact);
                return t + contactTime;
            }
            t += dt;
        }
        return Double.NaN;
    }

    // ---------------------------------------------------------------- one sub-step

    private void load(Ball b) {
        s0[X] = b.x;
        s0[Y] = b.y;
        s0[Z] = b.z;
        s0[VX] = b.vx;
        s0[VY] = b.vy;
        s0[VZ] = b.vz;
        s0[SPIN] = b.spin;
    }

    private void store(Ball b) {
        b.x = s0[X];
        b.y = s0[Y];
        b.z = s0[Z];
        b.vx = s0[VX];
        b.vy = s0[VY];
        b.vz = s0[VZ];
        b.spin = s0[SPIN];
    }

    /** Sets up the motion from s0 over h seconds and puts its end state, contacts ignored, in s1. */
    private void beginSegment(double h) {
        segH = h;
        rolling = s0[Z] - r <= GROUND_TOLERANCE && Math.abs(s0[VZ]) <= GROUND_TOLERANCE;
        if (rolling) {
            s0[Z] = r;
            s0[VZ] = 0;
            double v = Math.sqrt(s0[VX] * s0[VX] + s0[VY] * s0[VY]);
            rollUx = v > 0 ? s0[VX] / v : 0;
            rollUy = v > 0 ? s0[VY] / v : 0;
            roll.begin(v);
        }
        advanceTo(h);
    }

    /** Puts the state t seconds into the current motion, contacts ignored, in s1. */
    private void advanceTo(double t) {
        if (!rolling) {
            flight.rk4(s0, t, s1);
            return;
        }
        roll.at(t);
        double d = roll.distance;
        double v = roll.speed;
        s1[X] = s0[X] + rollUx * d;
        s1[Y] = s0[Y] + rollUy * d;
        s1[Z] = r;
        s1[VX] = rollUx * v;
        s1[VY] = rollUy * v;
        s1[VZ] = 0;
        // Sidespin does not curl a rolling ball (the ground grips it); it only dies away.
        double w = s0[SPIN];
        s1[SPIN] = w == 0 ? 0 : w * Math.exp(-groundSpinDecay * t);
    }

    /**
     * Ball centre t seconds into the current motion, into px, py, pz: the exact roll, or the
     * cubic Hermite curve through the sub-step's end states (exact for constant acceleration,
     * fourth order otherwise).
     */
    private void positionAt(double t) {
        if (rolling) {
            roll.at(t);
            double d = roll.distance;
            px = s0[X] + rollUx * d;
            py = s0[Y] + rollUy * d;
            pz = r;
            return;
        }
        double h = segH;
        double u = t / h;
        double u2 = u * u;
        double u3 = u2 * u;
        double h00 = 2 * u3 - 3 * u2 + 1;
        double h10 = (u3 - 2 * u2 + u) * h;
        double h01 = -2 * u3 + 3 * u2;
        double h11 = (u3 - u2) * h;
        px = h00 * s0[X] + h10 * s0[VX] + h01 * s1[X] + h11 * s1[VX];
        py = h00 * s0[Y] + h10 * s0[VY] + h01 * s1[Y] + h11 * s1[VY];
        pz = h00 * s0[Z] + h10 * s0[VZ] + h01 * s1[Z] + h11 * s1[VZ];
    }

    /**
     * The earliest contact within the current motion, or -1; its time goes to eventTime. The
     * path is sampled, each surface's contact function watched for a drop below zero, and the
     * drop pinned down by bisection. Without posts or bar nearby one sample suffices, because no
     * flat surface can be touched and left within one sub-step (the height has no minimum in
     * flight, and nothing but the Magnus curl turns the ball back from a wall).
     */
    private int findEvent() {
        if (rolling && roll.isStill()) {
            return -1;
        }
        int mask = relevantSurfaces();
        if (mask == 0) {
            return -1;
        }
        // Flat surfaces are crossed at most once per sub-step, so one sample finds them; the
        // posts and bar are small and round, so the path near them is sampled densely.
        int n = 1;
        if ((mask & Surfaces.CAPSULE_MASK) != 0) {
            double dx = s1[X] - s0[X];
            double dy = s1[Y] - s0[Y];
            double dz = s1[Z] - s0[Z];
            double chord = Math.sqrt(dx * dx + dy * dy + dz * dz);
            n = (int) Num.min(MAX_SAMPLES, Num.max(2, Math.ceil(chord / FRAME_SAMPLE_SPACING)));
        }
        for (int m = mask; m != 0; m &= m - 1) {
            int e = Integer.numberOfTrailingZeros(m);
            gPrev[e] = surfaces.value(e, s0[X], s0[Y], s0[Z]);
        }
        double tPrev = 0;
        double lx = s0[X];
        double ly = s0[Y];
        double lz = s0[Z];
        for (int i = 1; i <= n; i++) {
            double t = i == n ? segH : segH * i / n;
            positionAt(t);
            double qx = px;
            double qy = py;
            double qz = pz;
            double sx = qx - lx;
            double sy = qy - ly;
            double sz = qz - lz;
            double sampleGap = Math.sqrt(sx * sx + sy * sy + sz * sz);
            int best = -1;
            double bestT = Double.POSITIVE_INFINITY;
            for (int m = mask; m != 0; m &= m - 1) {
                int e = Integer.numberOfTrailingZeros(m);
                double g = surfaces.value(e, qx, qy, qz);
                double gp = gPrev[e];
                gPrev[e] = g;
                if (gp < -TOL) {
                    continue;
                }
                double hit = Double.NaN;
                if (g < -TOL) {
                    hit = bisect(e, tPrev, t);
                } else if (gp + g < sampleGap && Surfaces.isCapsule(e)) {
                    // Both samples clear, but the path between may graze the post: the distance
                    // to an axis is convex along the (nearly straight) path, so find its minimum.
                    double tm = closestApproach(e, tPrev, t);
                    if (!Double.isNaN(tm)) {
                        hit = bisect(e, tPrev, tm);
                    }
                }
                if (Double.isNaN(hit)) {
                    continue;
                }
                positionAt(hit);
                if (!surfaces.accepts(e, px, py, pz)) {
                    // Passing into the open mouth (or in front of the line): not a contact.
                    mask &= ~(1 << e);
                } else if (hit < bestT) {
                    best = e;
                    bestT = hit;
                }
            }
            if (best >= 0) {
                eventTime = bestT;
                return best;
            }
            tPrev = t;
            lx = qx;
            ly = qy;
            lz = qz;
        }
        return -1;
    }

    /**
     * Surfaces the ball could touch between s0 and s1, as a bit set over surface numbers: the
     * box around both ends, widened by how far a path can bow away from its chord
     * (a_max h^2 / 8), must reach them.
     */
    private int relevantSurfaces() {
        double margin;
        int mask = 0;
        if (rolling) {
            margin = 1e-6;
        } else {
            double v0 = s0[VX] * s0[VX] + s0[VY] * s0[VY] + s0[VZ] * s0[VZ];
            double v1 = s1[VX] * s1[VX] + s1[VY] * s1[VY] + s1[VZ] * s1[VZ];
            double w = Num.max(Math.abs(s0[SPIN]), Math.abs(s1[SPIN]));
            margin = 0.01 + 0.125 * flight.maxAccel(Math.sqrt(Num.max(v0, v1)), w) * segH * segH;
            if (s1[Z] < r - TOL) {
                mask |= Surfaces.GROUND_MASK;
            }
        }
        double maxY = Num.max(s0[Y], s1[Y]) + margin;
        double minY = Num.min(s0[Y], s1[Y]) - margin;
        if (maxY > surfaces.sideY) {
            mask |= Surfaces.SIDE_POS_MASK;
        }
        if (minY < -surfaces.sideY) {
            mask |= Surfaces.SIDE_NEG_MASK;
        }
        double maxX = Num.max(s0[X], s1[X]) + margin;
        double minX = Num.min(s0[X], s1[X]) - margin;
        double maxZ = Num.max(s0[Z], s1[Z]) + margin;
        double minZ = Num.min(s0[Z], s1[Z]) - margin;
        mask |= surfaces.goalSurfaces(0, minX, maxX, minY, maxY, minZ, maxZ);
        mask |= surfaces.goalSurfaces(1, -maxX, -minX, minY, maxY, minZ, maxZ);
        return mask;
    }

    /** Time in [lo, hi] where surface e's function first drops below -TOL (it does by hi). */
    private double bisect(int e, double lo, double hi) {
        for (int i = 0; i < 80 && hi - lo > 1e-13; i++) {
            double mid = 0.5 * (lo + hi);
            positionAt(mid);
            if (surfaces.value(e, px, py, pz) < -TOL) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        return lo;
    }

    /**
     * Golden-section search for a time in (lo, hi) where capsule e is penetrated; NaN if the
     * closest approach stays clear.
     */
    private double closestApproach(int e, double lo, double hi) {
        final double phi = 0.6180339887498949;
        double a = lo;
        double b = hi;
        double c = b - phi * (b - a);
        double d = a + phi * (b - a);
        double fc = valueAt(e, c);
        double fd = valueAt(e, d);
        for (int i = 0; i < 60 && b - a > 1e-12; i++) {
            if (fc < -TOL) {
                return c;
            }
            if (fd < -TOL) {
                return d;
            }
            if (fc < fd) {
                b = d;
                d = c;
                fd = fc;
                c = b - phi * (b - a);
                fc = valueAt(e, c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + phi * (b - a);
                fd = valueAt(e, d);
            }
        }
        return fc < -TOL ? c : (fd < -TOL ? d : Double.NaN);
    }

    private double valueAt(int e, double t) {
        positionAt(t);
        return surfaces.value(e, px, py, pz);
    }

    /** Goal flags for the sub-step from s0 to s1: the centre reaching line + radius in the mouth. */
    private int goalCrossing() {
        double lim = Pitch.HALF_LENGTH + r;
        if (Math.abs(s1[X]) < lim || Math.abs(s1[Y]) >= Pitch.GOAL_HALF_WIDTH || s1[Z] >= Pitch.GOAL_HEIGHT) {
            return 0;
        }
        if (s0[X] < lim && s1[X] >= lim) {
            return GOAL_PLUS_X;
        }
        if (s0[X] > -lim && s1[X] <= -lim) {
            return GOAL_MINUS_X;
        }
        return 0;
    }

    // ---------------------------------------------------------------- free flight for kicks

    /** Horizontal distance to the first ground contact of a spinless kick from the ground. */
    private double freeCarry(double speed, double elevation) {
        s0[X] = 0;
        s0[Y] = 0;
        s0[Z] = r;
        s0[VX] = speed * Math.cos(elevation);
        s0[VY] = 0;
        s0[VZ] = speed * Math.sin(elevation);
        s0[SPIN] = 0;
        rolling = false;
        segH = CARRY_DT;
        int maxSteps = (int) (120 / CARRY_DT);
        for (int i = 0; i < maxSteps; i++) {
            flight.rk4(s0, segH, s1);
            if (s1[Z] < r - TOL) {
                double t = bisect(Surfaces.GROUND, 0, segH);
                flight.rk4(s0, t, s1);
                return s1[X];
            }
            Flight.copy(s1, s0);
        }
        return s0[X];
    }
}
