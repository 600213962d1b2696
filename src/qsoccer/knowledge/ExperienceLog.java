package qsoccer.knowledge;

/**
 * One learner's chain of decisions since his previous reward event, during one match; a reward
 * updates the chain into his Q table, newest decision first, and starts a new chain.
 *
 * <p>The chain rule. With decisions d_1..d_n (d_n the newest) and reward r:
 * <ul>
 *   <li>d_n earned the reward and the reward event ends its episode, so its target is r;
 *   <li>each earlier d_k gets no immediate reward, so its target is
 *       {@code gamma * maxQ(s_{k+1})}, read after d_{k+1} was updated: walking backward carries
 *       the reward down the chain (thesis Figure 2-3, "update sequences of episodes"); with
 *       another {@link #valueRule} (qsoccer's evidence rule) the Q of that rule's choice instead;
 *   <li>each target enters the table through the averaged rule of {@link QTable#update}.
 * </ul>
 * On first visits a chain of three with r = 100 and gamma = 0.9 gets 81, 90, 100.
 *
 * <p>The cap. A player decides every fraction of a second, so the chain since the last reward
 * can be long and its early decisions had little to do with the reward. Only the newest
 * {@code maxDecisions} decisions (default 64) are kept, and of those only the ones at most
 * {@code maxSeconds} older than the newest decision (default: no time limit) are updated. Older
 * decisions are dropped unrewarded, as are decisions still pending when the match ends: a
 * decision is knowledge only once a reward reached it.
 *
 * <p>The SPEC's wording reads as {@code r + gamma maxQ(s')} for the rewarded decision too and as
 * the whole chain; both were built as worded and learned worse (measured in the README's
 * Learning section), so the reward ends its episode and the cap stays.
 *
 * <p>Recording allocates nothing (a ring buffer); a reward allocates nothing once the table has
 * seen the pairs.
 */
public final class ExperienceLog {
    /** The default chain length cap. */
    public static final int DEFAULT_MAX_DECISIONS = 64;

    /** The default discount. */
    public static final double DEFAULT_GAMMA = 0.9;

    private final DecisionRing ring;
    private final double maxSeconds;
    /** What a next state is worth in a chain's targets (the thesis's: its highest Q). */
    private ActionChoice valueRule = ActionChoice.GREEDY;

    /** A log with the default caps: 64 decisions, no time limit. */
    public ExperienceLog() {
        this(DEFAULT_MAX_DECISIONS, Double.POSITIVE_INFINITY);
    }

    /**
     * @param maxDecisions at most this many of the newest decisions are rewarded (at least 1)
     * @param maxSeconds only decisions at most this long before the newest one are rewarded
     *     (positive, or infinite for no limit)
     */
    public ExperienceLog(int maxDecisions, double maxSeconds) {
        if (maxDecisions < 1) {
            throw new IllegalArgumentException("maxDecisions " + maxDecisions + " is not positive");
        }
        if (!(maxSeconds > 0)) {
            throw new IllegalArgumentException("maxSeconds " + maxSeconds + " is not positive");
        }
        ring = new DecisionRing(maxDecisions);
        this.maxSeconds = maxSeconds;
    }

    /**
     * Sets what a next state is worth in the targets {@code gamma * V(s')}: {@link ActionChoice#GREEDY}
     * (the default) its highest Q, as the thesis's rule has it; another rule the Q of its choice.
     */
    public void valueRule(ActionChoice rule) {
        valueRule = rule;
    }

    /** The chain length cap. */
    public int maxDecisions() {
        return ring.capacity();
    }

    /** The chain age cap in seconds (infinite for none). */
    public double maxSeconds() {
        return maxSeconds;
    }

    /** The number of decisions waiting for a reward (at most {@link #maxDecisions()}). */
    public int size() {
        return ring.count;
    }

    /**
     * Logs a decision; when the chain is full, the oldest decision is dropped unrewarded.
     *
     * @param time match time in seconds, not decreasing within a match
     */
    public void record(long inputs, int action, double time) {
        ring.record(inputs, action, time);
    }

    /**
     * Gives reward {@code r} to the newest decision, propagates it back along the chain into
     * {@code table} (see the class comment) and empties the chain. A reward with no decision
     * pending reaches nothing.
     *
     * @return the number of decisions updated
     */
    public int reward(double r, QTable table, double gamma) {
        return rewardEarlier(0, r, table, gamma);
    }

    /**
     * Gives reward {@code r} to the decision {@code later} places before the newest (the one that
     * earned it, when the player has decided again since, e.g. after kicking a pass whose outcome
     * comes later), propagates it back along the chain before it, and drops that part of the
     * chain; the {@code later} newest decisions stay waiting for the next reward. With
     * {@code later} at least the chain's length nothing is rewarded.
     *
     * @return the number of decisions updated
     */
    public int rewardEarlier(int later, double r, QTable table, double gamma) {
        if (later < 0) {
            throw new IllegalArgumentException("later " + later + " is negative");
        }
        if (!Double.isFinite(r)) {
            throw new IllegalArgumentException("reward " + r + " is not finite");
        }
        if (!(gamma >= 0 && gamma <= 1)) {
            throw new IllegalArgumentException("gamma " + gamma + " is not in [0, 1]");
        }
        if (later >= ring.count) {
            return 0;
        }
        int keep = later;
        ring.count -= keep;
        int updated = rewardAll(r, table, gamma);
        // Bring back the kept newest decisions, which follow the rewarded part in the ring.
        ring.count = keep;
        return updated;
    }

    /** Rewards the whole chain as it stands ({@code count} decisions from {@code head}) and empties it. */
    private int rewardAll(double r, QTable table, double gamma) {
        int cap = ring.capacity();
        int updated = 0;
        if (ring.count > 0) {
            int newest = (ring.head + ring.count - 1) % cap;
            double newestTime = ring.times[newest];
            double target = r;
            long next = 0;
            for (int k = 0; k < ring.count; k++) {
                int at = (newest - k + cap) % cap;
                if (k > 0) {
                    // Times do not decrease along the chain, so everything further back is older still.
                    if (newestTime - ring.times[at] > maxSeconds) {
                        break;
                    }
                    target = gamma * valueRule.value(table, next);
                }
                table.update(ring.inputs[at], ring.actions[at], target);
                next = ring.inputs[at];
                updated++;
            }
            // The rewarded decisions leave the chain; what follows them (if any) starts it anew.
            ring.head = (ring.head + ring.count) % cap;
        }
        ring.count = 0;
        return updated;
    }

    /** Drops every pending decision unrewarded (end of match, or a new match). */
    public void clear() {
        ring.clear();
    }
}
