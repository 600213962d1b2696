package qsoccer.geom;

import java.util.SplittableRandom;

/**
 * Cheap standard-normal draws for the hot loop: one of 4096 equally likely quantiles of the
 * normal distribution picked by 12 random bits, so that two draws cost one {@code nextLong}.
 * The quantiles reach +-3.5 sigma; the variance is within 0.2 % of one.
 */
public final class Gaussian {
    private static final int BITS = 12;
    private static final double[] QUANTILES = new double[1 << BITS];

    static {
        for (int i = 0; i < QUANTILES.length; i++) {
            QUANTILES[i] = inverseNormal((i + 0.5) / QUANTILES.length);
        }
    }

    private Gaussian() {}

    /** One draw. */
    public static double next(SplittableRandom rng) {
        return QUANTILES[rng.nextInt() >>> (32 - BITS)];
    }

    /** The first of two independent draws packed in one random long (see {@link #second}). */
    public static double first(long bits) {
        return QUANTILES[(int) (bits >>> (64 - BITS))];
    }

    /** The second of two independent draws packed in one random long. */
    public static double second(long bits) {
        return QUANTILES[(int) bits & ((1 << BITS) - 1)];
    }

    /** The standard normal quantile of p in (0, 1), by Acklam's rational approximation (rel. error 1e-9). */
    static double inverseNormal(double p) {
        final double[] a = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
            1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
        final double[] b = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
            6.680131188771972e+01, -1.328068155288572e+01};
        final double[] c = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
            -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
        final double[] d = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
            3.754408661907416e+00};
        double q;
        if (p < 0.02425) {
            q = Math.sqrt(-2 * Math.log(p));
            return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5])
                    / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        }
        if (p > 1 - 0.02425) {
            q = Math.sqrt(-2 * Math.log(1 - p));
            return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5])
                    / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        }
        q = p - 0.5;
        double r = q * q;
        return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q
                / (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
}
