package qsoccer.policy;

/** The untrained learner: a uniformly random legal action. */
public final class RandomPolicy implements Policy {
    @Override
    public int choose(Decision d) {
        d.hasScores = false;
        return pickUniform(d.legalMask, d.rng.nextInt(Integer.bitCount(d.legalMask)));
    }

    /** The action id of the k-th (0-based) set bit of a mask. */
    public static int pickUniform(int mask, int k) {
        int m = mask;
        for (int i = 0; i < k; i++) {
            m &= m - 1;
        }
        return Integer.numberOfTrailingZeros(m) + 1;
    }

    @Override
    public String name() {
        return "random";
    }

    /** A random choice needs only the legal actions. */
    @Override
    public boolean readsInputs() {
        return false;
    }
}
