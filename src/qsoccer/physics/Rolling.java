package qsoccer.physics;

import qsoccer.geom.Num;


/**
 * Exact straight-line rolling under dv/dt = -(a + k v^2): constant friction deceleration a plus
 * quadratic drag k. Closed forms rather than integration, so a rolling ball stops exactly where
 * the physics says whatever the time step, and never creeps backwards.
 *
 * <p>With both terms, v(t) = s tan(phi0 - w t) and x(t) = ln(cos(phi0 - w t) / cos phi0) / k,
 * where s = sqrt(a/k), w = sqrt(a k) and tan phi0 = v0 / s. One instance per engine holds the
 * derived constants and the roll begun last; {@link #at} leaves its answer in fields.
 */
final class Rolling {
    private final double a;
    private final double k;
    private final double s;
    private final double w;

    private double v0;
    private double v0OverS;

    /** Distance covered and speed at the time last given to {@link #at}. */
    double distance;
    double speed;

    Rolling(double a, double k) {
        this.a = a;
        this.k = k;
        this.s = a > 0 && k > 0 ? Math.sqrt(a / k) : 0;
        this.w = Math.sqrt(a * k);
    }

    /** Starts a roll at speed v0 (m/s). */
    void begin(double speed0) {
        v0 = Num.max(0, speed0);
        v0OverS = s > 0 ? v0 / s : 0;
    }

    /** Whether the roll begun last is a ball at rest. */
    boolean isStill() {
        return v0 == 0;
    }

    /** Distance and speed t seconds into the roll; both stay put once the ball has stopped. */
    void at(double t) {
        if (v0 == 0 || t <= 0) {
            distance = 0;
            speed = v0;
            return;
        }
        if (k <= 0) {
            if (a <= 0) {
                distance = v0 * t;
                speed = v0;
                return;
            }
            double tt = Num.min(t, v0 / a);
            distance = v0 * tt - 0.5 * a * tt * tt;
            speed = Num.max(0, v0 - a * tt);
            return;
        }
        if (a <= 0) {
            distance = Math.log1p(k * v0 * t) / k;
            speed = v0 / (1 + k * v0 * t);
            return;
        }
        double x = w * t;
        // phi0 < pi/2, so past a quarter turn the ball has certainly stopped.
        if (x < 0.5 * Math.PI) {
            double sh = Math.sin(0.5 * x);
            double ch = Math.cos(0.5 * x);
            double sinX = 2 * sh * ch;
            double oneMinusCos = 2 * sh * sh;
            double tan = sinX / (1 - oneMinusCos);
            double num = v0 - s * tan;
            if (num > 0) {
                // cos(phi0 - x) / cos(phi0) = cos x + tan(phi0) sin x; log1p keeps small k exact.
                distance = log1p(v0OverS * sinX - oneMinusCos) / k;
                speed = num / (1 + v0OverS * tan);
                return;
            }
        }
        // Only now: most sub-steps end with the ball still rolling.
        distance = stopDistance(v0);
        speed = 0;
    }

    /** Time until a ball rolling at v stops (infinite without friction). */
    double stopTime(double v) {
        if (v <= 0) {
            return 0;
        }
        if (a <= 0) {
            return Double.POSITIVE_INFINITY;
        }
        if (k <= 0) {
            return v / a;
        }
        return Math.atan(v / s) / w;
    }

    /** Distance a ball rolling at v covers before it stops. */
    double stopDistance(double v) {
        if (v <= 0) {
            return 0;
        }
        if (a <= 0) {
            return Double.POSITIVE_INFINITY;
        }
        if (k <= 0) {
            return v * v / (2 * a);
        }
        return log1p(k * v * v / a) / (2 * k);
    }

    /** ln(1 + x): Math.log where that keeps full precision (it is much faster than log1p). */
    private static double log1p(double x) {
        return x > 1e-3 ? Math.log(1 + x) : Math.log1p(x);
    }

    /**
     * Initial speed so that the ball still rolls at v1 after distance d: from
     * dv/dx = -(a + k v^2)/v, a + k v0^2 = (a + k v1^2) e^{2kd}.
     */
    double speedToReach(double d, double v1) {
        double u = Num.max(0, v1);
        if (d <= 0) {
            return u;
        }
        if (k <= 0) {
            return Math.sqrt(u * u + 2 * a * d);
        }
        // (a + k u^2) e^{2kd} - a = a (e^{2kd} - 1) + k u^2 e^{2kd}; expm1 keeps small k exact.
        double e2 = Math.expm1(2 * k * d);
        return Math.sqrt((a * e2 + k * u * u * (e2 + 1)) / k);
    }
}
