package qsoccer.knowledge;

/**
 * How a state's best action is chosen from its data, and so what the state is worth: the one rule
 * behind the greedy table policy, the training-set filter and the chain's next-state value.
 */
public interface ActionChoice {
    /**
     * The chosen legal action among those seen in a state, 0 if no legal action was seen.
     *
     * @param legalMask bit id-1 set for each legal action
     */
    int choose(QTable table, long inputs, int legalMask);

    /** What the state is worth: the Q of the action chosen over all its seen actions, 0 if none. */
    double value(QTable table, long inputs);

    /** The thesis's rule: the highest average reward, ties to the most visited, then the lowest id. */
    ActionChoice GREEDY = new ActionChoice() {
        @Override
        public int choose(QTable table, long inputs, int legalMask) {
            return table.best(inputs, legalMask);
        }

        @Override
        public double value(QTable table, long inputs) {
            return table.maxQ(inputs);
        }

        @Override
        public String toString() {
            return "greedy";
        }
    };

    /**
     * qsoccer's evidence-aware rule (not the thesis's), an incumbent rule: a state's most visited
     * action (ties: the higher average, then the lowest id) is kept unless another action's lower
     * confidence bound, its average minus {@code c / sqrt(frequency)}, is above the incumbent's
     * average; of those that are, the highest bound wins (ties: the lowest id).
     *
     * <p>Why: an average over a few visits is mostly luck (one pass that happened to be taken is
     * worth 90 on one visit), and the plain maximum picks the luckiest. The most visited action is
     * the one the state's evidence is about (early on, what the teacher or the opponents did
     * there); a rarely tried action replaces it only when it is better even at its pessimistic
     * bound. With {@code c} = 60 on the 0-100 scale, an action tried once must beat the incumbent
     * by 60, one tried 36 times by 10.
     */
    static ActionChoice evidence(double c) {
        return new Evidence(c, null);
    }

    /**
     * The evidence rule with a teacher: the incumbent is the action most often seen taken in the
     * state in {@code taught} (the opponents' decisions the learners observed; ties: the higher
     * average, then the lowest id), when some legal action of the state was; otherwise, and for
     * the challengers' bounds, as {@link #evidence}. Counting the learners' own visits would let
     * them vote for their own habits: an action the network plays in a state gains visits there
     * match after match, becomes the incumbent, and the team drifts away from what the teacher
     * does and from what the evidence says.
     */
    static ActionChoice evidence(double c, QTable taught) {
        return new Evidence(c, taught);
    }

    /** The rule of {@link #evidence}; {@code taught} null for none. */
    record Evidence(double c, QTable taught) implements ActionChoice {
        @Override
        public int choose(QTable table, long inputs, int legalMask) {
            int m = table.actionsSeen(inputs) & legalMask;
            if (m == 0) {
                return 0;
            }
            // With a teacher seen in this state, his votes pick the incumbent; else the visits.
            QTable votes = taught != null && (taught.actionsSeen(inputs) & m) != 0 ? taught : table;
            int incumbent = 0;
            int incVisits = 0;
            double incQ = 0;
            for (int s = m; s != 0; s &= s - 1) {
                int a = Integer.numberOfTrailingZeros(s) + 1;
                int v = votes.visits(inputs, a);
                double q = table.q(inputs, a);
                if (incumbent == 0 || v > incVisits || (v == incVisits && q > incQ)) {
                    incumbent = a;
                    incVisits = v;
                    incQ = q;
                }
            }
            int best = incumbent;
            double bound = incQ;
            for (int s = m; s != 0; s &= s - 1) {
                int a = Integer.numberOfTrailingZeros(s) + 1;
                if (a == incumbent) {
                    continue;
                }
                double lcb = table.q(inputs, a) - c / Math.sqrt(table.visits(inputs, a));
                if (lcb > bound) {
                    best = a;
                    bound = lcb;
                }
            }
            return best;
        }

        @Override
        public double value(QTable table, long inputs) {
            int a = choose(table, inputs, QTable.ALL_ACTIONS);
            return a == 0 ? 0.0 : table.q(inputs, a);
        }
    }
}
