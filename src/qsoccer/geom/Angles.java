package qsoccer.geom;

/** Angle helpers in radians; angles are counter-clockwise from +x. */
public final class Angles {
    private Angles() {}

    public static final double TWO_PI = 2 * Math.PI;

    /** Wraps an angle into (-pi, pi]. */
    public static double wrap(double a) {
        if (a > Math.PI || a <= -Math.PI) {
            a = a - TWO_PI * Math.floor((a + Math.PI) / TWO_PI);
            if (a <= -Math.PI) {
                a += TWO_PI;
            }
        }
        return a;
    }

    /** The signed smallest rotation from {@code from} to {@code to}, in (-pi, pi]. */
    public static double diff(double to, double from) {
        return wrap(to - from);
    }

    /** Degrees to radians. */
    public static double rad(double degrees) {
        return degrees * (Math.PI / 180.0);
    }

    /** Radians to degrees. */
    public static double deg(double radians) {
        return radians * (180.0 / Math.PI);
    }
}
