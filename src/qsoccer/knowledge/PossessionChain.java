package qsoccer.knowledge;

/**
 * One player's decisions since his side's possession began (qsoccer's goal credit, not the
 * thesis's): when the possession ends in a goal, each of them gets one more averaged update, with
 * target {@code g * decay^(seconds before the goal)}, and the decision that shot exactly {@code g}.
 * A scoring side's players get a positive {@code g}, the conceding side's a negative one (a cost).
 *
 * <p>A ring of the newest {@code capacity} decisions: at 0.9 per second a decision a minute before
 * the goal gets 0.2 % of it, so dropping older ones loses nothing that matters. Recording
 * allocates nothing.
 */
public final class PossessionChain {
    /** The default ring size. */
    public static final int DEFAULT_CAPACITY = 256;

    private final DecisionRing ring;
    /** Records since the start of the chain of the decision that shot, or -1 (see {@link #markShot}). */
    private long shotAt = -1;
    private long recorded;

    /** A chain of the default capacity. */
    public PossessionChain() {
        this(DEFAULT_CAPACITY);
    }

    /** A chain keeping at most {@code capacity} (at least 1) newest decisions. */
    public PossessionChain(int capacity) {
        if (capacity < 1) {
            throw new IllegalArgumentException("capacity " + capacity + " is not positive");
        }
        ring = new DecisionRing(capacity);
    }

    /** The decisions kept. */
    public int size() {
        return ring.count;
    }

    /** Logs a decision at match time {@code time} (not decreasing). */
    public void record(long in, int action, double time) {
        ring.record(in, action, time);
        recorded++;
    }

    /** His newest decision kicked a shot: if it scores, that decision's target is the goal's value itself. */
    public void markShot() {
        shotAt = recorded > 0 ? recorded - 1 : -1;
    }

    /**
     * The possession ended in a goal at {@code goalTime}: updates every kept decision into
     * {@code table} (see the class comment), then empties the chain.
     *
     * @param shot whether this player's marked shot scored it
     * @return the number of decisions updated
     */
    public int credit(double goalTime, double g, double decay, boolean shot, QTable table) {
        long firstKept = recorded - ring.count;
        for (int k = 0; k < ring.count; k++) {
            int at = ring.at(k);
            boolean isShot = shot && firstKept + k == shotAt;
            double target = isShot ? g : g * Math.pow(decay, Math.max(0, goalTime - ring.times[at]));
            table.update(ring.inputs[at], ring.actions[at], target);
        }
        int n = ring.count;
        clear();
        return n;
    }

    /** A new possession (or match): forgets the decisions. */
    public void clear() {
        ring.clear();
        shotAt = -1;
        recorded = 0;
    }
}
