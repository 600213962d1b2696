package qsoccer.geom;

/**
 * {@code Math.max} and {@code Math.min} for doubles, with the same result for every pair of
 * arguments (NaN and signed zeros included), written as comparisons: on the JDK 17 HotSpot here
 * the library versions cost two to three times as much in the hot loops of a step.
 */
public final class Num {
    private Num() {}

    /** Exactly {@code Math.max(a, b)}. */
    public static double max(double a, double b) {
        if (a > b) {
            return a;
        }
        if (b > a) {
            return b;
        }
        // Equal, or one is NaN.
        if (a != a) {
            return a;
        }
        if (b != b) {
            return b;
        }
        // Equal: only the zeros differ, and +0.0 is the larger.
        return Double.doubleToRawLongBits(a) == Double.doubleToRawLongBits(-0.0) ? b : a;
    }

    /** Exactly {@code Math.min(a, b)}. */
    public static double min(double a, double b) {
        if (a < b) {
            return a;
        }
        if (b < a) {
            return b;
        }
        if (a != a) {
            return a;
        }
        if (b != b) {
            return b;
        }
        // Equal: only the zeros differ, and -0.0 is the smaller.
        return Double.doubleToRawLongBits(b) == Double.doubleToRawLongBits(-0.0) ? b : a;
    }
}
