package qsoccer.nn;

/**
 * Draws an example index in proportion to the examples' weights from a uniform draw, in about one
 * step: the same index as a binary search over all the cumulative weights, which it narrows to a
 * short range first.
 *
 * <p>The draws {@code 0 .. total-1} are cut into buckets of {@code width} ({@code total / n}
 * rounded up). A guide table holds, for each bucket's first draw, the example that draw picks;
 * the example of any draw in the bucket lies between its bucket's guide and the next one's, since
 * the pick never decreases with the draw. Why it pays: with tens of thousands of examples a full
 * binary search takes 15 unpredictable branches, a tenth of a training step.
 */
final class WeightedDraw {
    private final long[] cumulative;
    private final long width;
    private final int[] guide;

    /** @param cumulative the running sums of non-negative weights, the last one positive */
    WeightedDraw(long[] cumulative) {
        int n = cumulative.length;
        long total = n == 0 ? 0 : cumulative[n - 1];
        if (total <= 0) {
            throw new IllegalArgumentException("weights must add up to more than 0");
        }
        this.cumulative = cumulative;
        width = (total + n - 1) / n;
        int buckets = (int) ((total + width - 1) / width);
        guide = new int[buckets + 1];
        int e = 0;
        for (int g = 0; g <= buckets; g++) {
            long first = g * width;
            while (e < n - 1 && cumulative[e] <= first) {
                e++;
            }
            guide[g] = e;
        }
    }

    /** The example whose cumulative weight range holds {@code x} ({@code 0 <= x < total}): the first e with x < cumulative[e]. */
    int index(long x) {
        int g = (int) (x / width);
        return firstAbove(cumulative, x, guide[g], guide[g + 1]);
    }

    /**
     * The first e in {@code lo .. hi} with {@code x < cumulative[e]}, by binary search; that
     * example must lie in the range (hi if none before it does).
     */
    static int firstAbove(long[] cumulative, long x, int lo, int hi) {
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (cumulative[mid] > x) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }
}
