package qsoccer.experiment;

/** Confidence intervals for the summary and the charts' bands. */
public final class Stats {
    private Stats() {}

    /** z for a two-sided 95 % interval. */
    public static final double Z95 = 1.959963984540054;

    /** A value with a two-sided 95 % interval. */
    public record Interval(double mean, double low, double high) {
    }

    /**
     * Wilson score interval for a proportion (k successes of n), which unlike the normal
     * approximation stays inside [0, 1] and behaves at 0 and n.
     */
    public static Interval wilson(int k, int n) {
        if (n == 0) {
            return new Interval(Double.NaN, Double.NaN, Double.NaN);
        }
        double p = (double) k / n;
        double z2 = Z95 * Z95;
        double denom = 1 + z2 / n;
        double centre = (p + z2 / (2 * n)) / denom;
        double half = Z95 * Math.sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / denom;
        return new Interval(p, Math.max(0, centre - half), Math.min(1, centre + half));
    }

    /** Two-sided 95 % Student t quantile for the given degrees of freedom (exact table to 30, then normal). */
    public static double t95(int df) {
        final double[] t = {Double.NaN, 12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
            2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
            2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
        if (df < 1) {
            return Double.NaN;
        }
        return df < t.length ? t[df] : Z95;
    }

    /** Mean of values with a t interval over them (a single value has no width). */
    public static Interval meanInterval(double[] values) {
        int n = values.length;
        if (n == 0) {
            return new Interval(Double.NaN, Double.NaN, Double.NaN);
        }
        double sum = 0;
        for (double v : values) {
            sum += v;
        }
        double mean = sum / n;
        if (n == 1) {
            return new Interval(mean, mean, mean);
        }
        double ss = 0;
        for (double v : values) {
            ss += (v - mean) * (v - mean);
        }
        double sd = Math.sqrt(ss / (n - 1));
        double half = t95(n - 1) * sd / Math.sqrt(n);
        return new Interval(mean, mean - half, mean + half);
    }
}
