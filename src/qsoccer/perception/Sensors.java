package qsoccer.perception;

import java.util.SplittableRandom;

import qsoccer.geom.Angles;
import qsoccer.geom.Gaussian;
import qsoccer.geom.Num;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.physics.Ball;

/**
 * A player's senses (SPEC Perception): three view sectors in front of him (left, centre, right;
 * a 120 degree cone out to a range set by Flair), a short around-sense in every direction, and
 * noise that grows with distance. Near the range limit an object may be missed. Results go to
 * the player's {@link Memory}.
 */
public final class Sensors {
    /** Half the opening of the whole view cone. */
    public static final double CONE_HALF_ANGLE = Angles.rad(60);
    /** Boundary between the centre sector and the side sectors. */
    public static final double CENTRE_HALF_ANGLE = Angles.rad(20);
    /** Radius of the around-sense, which needs no line of sight. */
    public static final double AROUND_RANGE = 4.0;
    /** Position noise: standard deviation of 5 cm plus 2.5 % of the distance. */
    public static final double NOISE_BASE = 0.05;
    public static final double NOISE_PER_METRE = 0.025;
    /** Beyond this share of the range, the chance to miss an object grows linearly to MISS_AT_LIMIT. */
    public static final double MISS_FROM = 0.8;
    public static final double MISS_AT_LIMIT = 0.6;
    /** A ball velocity estimate is made from two sightings at most this far apart in time. */
    static final double VELOCITY_WINDOW = 1.0;

    private Sensors() {}

    /** Perceives the world for player {@code self} now, updating his memory. */
    public static void perceive(Match m, int self, Memory mem, SplittableRandom rng) {
        Player me = m.player(self);
        perceive(m, self, mem, rng, me.cosHeading(), me.sinHeading());
    }

    /**
     * The same, given the cosine and sine of his heading ({@link Player#cosHeading()} and
     * {@link Player#sinHeading()}), which a decision computes once for this and the encoder.
     */
    public static void perceive(Match m, int self, Memory mem, SplittableRandom rng, double hx, double hy) {
        double now = m.time();
        Player me = m.player(self);
        mem.startPerception(now);
        mem.see(self, me.x, me.y, now, Memory.AROUND);
        for (int j = 0; j < Match.PLAYERS; j++) {
            if (j == self) {
                continue;
            }
            Player o = m.player(j);
            sense(me, hx, hy, j, o.x, o.y, mem, now, rng);
        }
        Ball b = m.ball();
        double prevX = mem.x[Memory.BALL];
        double prevY = mem.y[Memory.BALL];
        double prevT = mem.seenAt[Memory.BALL];
        boolean seen;
        if (m.controller() == self) {
            // The ball at his own feet is known exactly, and sits straight ahead: the centre sector.
            mem.see(Memory.BALL, b.x, b.y, now, Memory.CENTRE);
            seen = true;
        } else {
            seen = sense(me, hx, hy, Memory.BALL, b.x, b.y, mem, now, rng);
        }
        if (seen) {
            double dt = now - prevT;
            double vx = 0;
            double vy = 0;
            if (dt > 1e-9 && dt <= VELOCITY_WINDOW) {
                vx = (mem.x[Memory.BALL] - prevX) / dt;
                vy = (mem.y[Memory.BALL] - prevY) / dt;
            }
            double dist = Math.sqrt((b.x - me.x) * (b.x - me.x) + (b.y - me.y) * (b.y - me.y));
            double z = b.z + Gaussian.next(rng) * 0.5 * sigma(dist);
            mem.seeBallMotion(Num.max(0, z), vx, vy);
        }
    }

    /** Senses one object at (ox, oy); returns whether it was perceived. */
    private static boolean sense(Player me, double hx, double hy, int obj, double ox, double oy, Memory mem,
                                 double now, SplittableRandom rng) {
        double dx = ox - me.x;
        double dy = oy - me.y;
        double along = dx * hx + dy * hy;
        double d2 = dx * dx + dy * dy;
        // Behind him and beyond the all-round range: outside the cone and not around, so not
        // perceived, which the full test below would find too (no draw, nothing remembered).
        if (along < 0 && d2 > BEHIND_SKIP_D2) {
            return false;
        }
        double dist = Math.sqrt(d2);
        byte sense = sectorOf(along, hx * dy - hy * dx, dist);
        if (dist > AROUND_RANGE) {
            if (sense == Memory.NOT_SEEN || dist > me.viewRange) {
                return false;
            }
            double share = dist / me.viewRange;
            if (share > MISS_FROM) {
                double pMiss = (share - MISS_FROM) / (1 - MISS_FROM) * MISS_AT_LIMIT;
                if (rng.nextDouble() < pMiss) {
                    return false;
                }
            }
        } else if (sense == Memory.NOT_SEEN) {
            sense = Memory.AROUND;
        }
        double s = sigma(dist);
        long bits = rng.nextLong();
        mem.see(obj, ox + Gaussian.first(bits) * s, oy + Gaussian.second(bits) * s, now, sense);
        return true;
    }

    private static final double COS_CONE = Math.cos(CONE_HALF_ANGLE);
    // A little beyond AROUND_RANGE squared, so that the square root of anything above it is
    // beyond AROUND_RANGE whatever its rounding; the cone (under 90 degrees) never reaches behind.
    private static final double BEHIND_SKIP_D2 = (AROUND_RANGE + 0.01) * (AROUND_RANGE + 0.01);
    private static final double COS_CENTRE = Math.cos(CENTRE_HALF_ANGLE);

    /**
     * The view sector of an object from its offset along the heading ({@code along}), across it
     * to the left ({@code left}) and its distance, without trigonometry: the same answer as
     * {@link #sectorOf(double)} on the relative bearing.
     */
    static byte sectorOf(double along, double left, double dist) {
        if (along < dist * COS_CONE) {
            return Memory.NOT_SEEN;
        }
        if (along >= dist * COS_CENTRE) {
            return Memory.CENTRE;
        }
        return left > 0 ? Memory.LEFT : Memory.RIGHT;
    }

    /** The view sector of a bearing relative to the heading, or NOT_SEEN outside the cone. */
    public static byte sectorOf(double relativeBearing) {
        if (relativeBearing > CONE_HALF_ANGLE || relativeBearing < -CONE_HALF_ANGLE) {
            return Memory.NOT_SEEN;
        }
        if (relativeBearing > CENTRE_HALF_ANGLE) {
            return Memory.LEFT;
        }
        if (relativeBearing < -CENTRE_HALF_ANGLE) {
            return Memory.RIGHT;
        }
        return Memory.CENTRE;
    }

    /** Standard deviation of a sighting's position error at a distance. */
    public static double sigma(double dist) {
        return NOISE_BASE + NOISE_PER_METRE * dist;
    }
}
