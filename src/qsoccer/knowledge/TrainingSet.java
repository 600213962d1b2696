package qsoccer.knowledge;

/**
 * The network's training set (thesis 4.2, steps 2-5): one example per distinct input vector,
 * holding the action with the highest average reward, ties broken by the highest frequency, then
 * by the lowest action id; sorted like the experience file.
 *
 * <p>Step 1 (merging the role's or the player's data) and step 3 (merging duplicates) are the
 * caller's {@link Transfer#merge} and the table itself, which holds each pair once.
 *
 * <p>States whose best average reward is 0 are kept. The network stands in for the greedy table
 * policy, and in such a state the table too plays its best-known action (see
 * {@link QTable#best}); the thesis's step 4 likewise keeps one example for every distinct input
 * vector. Dropping them would leave those states to whatever the network generalises, which the
 * table policy never does. As a result the set's size is the table's {@link QTable#states()}.
 */
public final class TrainingSet {
    private final long[] inputs;
    private final int[] actions;
    private final double[] rewards;
    private final int[] frequencies;
    private final int[] stateVisits;

    private TrainingSet(long[] inputs, int[] actions, double[] rewards, int[] frequencies, int[] stateVisits) {
        this.inputs = inputs;
        this.actions = actions;
        this.rewards = rewards;
        this.frequencies = frequencies;
        this.stateVisits = stateVisits;
    }

    /** Filters a (merged) table into a training set. */
    public static TrainingSet build(QTable merged) {
        Filter f = new Filter(merged.states());
        merged.forEach(f);
        f.flush();
        return new TrainingSet(f.inputs, f.actions, f.rewards, f.frequencies, f.stateVisits);
    }

    /**
     * Filters a table keeping, for each distinct input vector, the action {@code choice} picks
     * over all its seen actions; with {@link ActionChoice#GREEDY} the same as {@link #build(QTable)}.
     */
    public static TrainingSet build(QTable merged, ActionChoice choice) {
        if (choice == ActionChoice.GREEDY) {
            return build(merged);
        }
        int n = merged.states();
        long[] inputs = new long[n];
        int[] actions = new int[n];
        double[] rewards = new double[n];
        int[] frequencies = new int[n];
        int[] stateVisits = new int[n];
        int[] at = {-1};
        long[] current = {0};
        merged.forEach((in, a, f, q) -> {
            int i = at[0];
            if (i < 0 || in != current[0]) {
                i = ++at[0];
                current[0] = in;
                inputs[i] = in;
                actions[i] = choice.choose(merged, in, QTable.ALL_ACTIONS);
            }
            stateVisits[i] = (int) Math.min(Integer.MAX_VALUE, (long) stateVisits[i] + f);
            if (a == actions[i]) {
                rewards[i] = q;
                frequencies[i] = f;
            }
        });
        return new TrainingSet(inputs, actions, rewards, frequencies, stateVisits);
    }

    /** The number of examples. */
    public int size() {
        return inputs.length;
    }

    /** The input vector of example i (sorted by input text, distinct). */
    public long inputs(int i) {
        return inputs[i];
    }

    /** The chosen action of example i, 1-28. */
    public int action(int i) {
        return actions[i];
    }

    /** The average reward of example i's chosen action. */
    public double reward(int i) {
        return rewards[i];
    }

    /** The frequency of example i's chosen action. */
    public int frequency(int i) {
        return frequencies[i];
    }

    /** How often example i's input vector was met: the frequencies of all its actions summed. */
    public int stateVisits(int i) {
        return stateVisits[i];
    }

    /** Example i as a datum. */
    public Datum datum(int i) {
        return new Datum(inputs[i], actions[i], frequencies[i], rewards[i]);
    }

    /** A copy of every example's input vector. */
    public long[] inputs() {
        return inputs.clone();
    }

    /** A copy of every example's action. */
    public int[] actions() {
        return actions.clone();
    }

    /** A copy of every example's average reward. */
    public double[] rewards() {
        return rewards.clone();
    }

    /** A copy of every example's frequency. */
    public int[] frequencies() {
        return frequencies.clone();
    }

    /** A copy of every example's state visits (see {@link #stateVisits(int)}). */
    public int[] stateVisits() {
        return stateVisits.clone();
    }

    /** Scans data sorted by inputs then action and keeps the preferred datum of each run of equal inputs. */
    private static final class Filter implements QTable.Visitor {
        final long[] inputs;
        final int[] actions;
        final double[] rewards;
        final int[] frequencies;
        final int[] stateVisits;
        private int n;
        private int curVisits;
        private boolean open;
        private long curInputs;
        private int curAction;
        private int curFrequency;
        private double curReward;

        Filter(int states) {
            inputs = new long[states];
            actions = new int[states];
            rewards = new double[states];
            frequencies = new int[states];
            stateVisits = new int[states];
        }

        @Override
        public void accept(long in, int action, int frequency, double reward) {
            if (open && in == curInputs) {
                curVisits = (int) Math.min(Integer.MAX_VALUE, (long) curVisits + frequency);
                // Actions ascend within a run, so only a strict preference replaces: ties keep the lowest id.
                if (QTable.prefer(reward, frequency, curReward, curFrequency)) {
                    curAction = action;
                    curFrequency = frequency;
                    curReward = reward;
                }
                return;
            }
            flush();
            open = true;
            curInputs = in;
            curAction = action;
            curFrequency = frequency;
            curReward = reward;
            curVisits = frequency;
        }

        void flush() {
            if (open) {
                inputs[n] = curInputs;
                actions[n] = curAction;
                rewards[n] = curReward;
                frequencies[n] = curFrequency;
                stateVisits[n] = curVisits;
                n++;
                open = false;
            }
        }
    }

    @Override
    public String toString() {
        return "training set of " + size() + " examples";
    }
}
