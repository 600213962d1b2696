package qsoccer.knowledge;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A learner's experience (or a merged one): for each (inputs, action) pair seen, its visit count
 * and its averaged Q value, with a per-state index of the actions seen.
 *
 * <p>Lookups and updates of known pairs allocate nothing. Not thread-safe: each learner owns its
 * table during a match.
 *
 * <p>Order: {@link #forEach} and everything built from it (the file, the training set) is sorted
 * by the 35-character input text (input 1 first, '0' before '1'), then by action.
 */
public final class QTable {
    /** Number of actions; action ids are 1..ACTIONS. */
    public static final int ACTIONS = 28;

    /** A mask with every action's bit (bit id-1) set. */
    public static final int ALL_ACTIONS = (1 << ACTIONS) - 1;

    /** Bits of the key that hold the action (28 < 32). */
    private static final int ACTION_BITS = 5;
    private static final long ACTION_MASK = (1L << ACTION_BITS) - 1;

    /** Receives the data of a table in order. */
    @FunctionalInterface
    public interface Visitor {
        /** One datum. */
        void accept(long inputs, int action, int frequency, double averageReward);
    }

    private LongIndex pairs;
    private int[] visits;
    private double[] q;
    private LongIndex states;
    private int[] seen;
    // The pairs changed since the last clearChanged(), in order of first change, with a mark per
    // dense index so that each is listed once: knowledge transfer merges only what a match added.
    private int[] changed;
    private int changedCount;
    private boolean[] isChanged;

    /** An empty table. */
    public QTable() {
        clear();
    }

    private QTable(QTable o) {
        assign(o);
    }

    /** The number of distinct data (distinct (inputs, action) pairs): the learner's knowledge. */
    public int size() {
        return pairs.size();
    }

    /** The number of distinct input vectors seen. */
    public int states() {
        return states.size();
    }

    /** The visits of (inputs, action), 0 if never seen. */
    public int visits(long inputs, int action) {
        int i = pairs.indexOf(key(inputs, action));
        return i < 0 ? 0 : visits[i];
    }

    /** The Q value (average reward) of (inputs, action), 0 if never seen. */
    public double q(long inputs, int action) {
        int i = pairs.indexOf(key(inputs, action));
        return i < 0 ? 0.0 : q[i];
    }

    /** The actions seen in a state, as a mask with bit id-1 set for action id. */
    public int actionsSeen(long inputs) {
        int i = states.indexOf(inputs);
        return i < 0 ? 0 : seen[i];
    }

    /** The highest Q over the actions seen in a state, or 0 if none was seen. */
    public double maxQ(long inputs) {
        int m = actionsSeen(inputs);
        if (m == 0) {
            return 0.0;
        }
        double best = Double.NEGATIVE_INFINITY;
        for (; m != 0; m &= m - 1) {
            int a = Integer.numberOfTrailingZeros(m) + 1;
            best = Math.max(best, q[pairs.indexOf(key(inputs, a))]);
        }
        return best;
    }

    /**
     * The legal action with the highest Q among those seen in a state; ties go to the most visited,
     * then to the lowest id. 0 if no legal action was seen.
     *
     * @param legalMask bit id-1 set for each legal action
     */
    public int best(long inputs, int legalMask) {
        int m = actionsSeen(inputs) & legalMask;
        int bestAction = 0;
        double bestQ = 0;
        int bestVisits = 0;
        // Ascending ids, replacing only on strict preference: full ties keep the lowest id.
        for (; m != 0; m &= m - 1) {
            int a = Integer.numberOfTrailingZeros(m) + 1;
            int i = pairs.indexOf(key(inputs, a));
            if (bestAction == 0 || prefer(q[i], visits[i], bestQ, bestVisits)) {
                bestAction = a;
                bestQ = q[i];
                bestVisits = visits[i];
            }
        }
        return bestAction;
    }

    /**
     * One averaged Q update of (inputs, action) towards {@code target}:
     * {@code Q <- (1-a) Q + a target} with {@code a = 1/(1+v)}, v the visits before this one.
     * The first visit sets Q to the target, the second averages the two, and so on: Q is the
     * running mean of the targets (the "average reward" of thesis Figure 4-3) and the visit count
     * is its frequency.
     */
    public void update(long inputs, int action, double target) {
        if (!Double.isFinite(target)) {
            throw new IllegalArgumentException("target " + target + " is not finite");
        }
        int i = slot(inputs, action);
        int v = visits[i];
        // The running-mean form of (1-a)Q + a*target with a = 1/(1+v): the same value, one rounding.
        q[i] += (target - q[i]) / (v + 1);
        visits[i] = v + 1;
        markChanged(i);
    }

    /** Sets the datum of (inputs, action), replacing any, e.g. from a file. */
    public void put(long inputs, int action, int frequency, double averageReward) {
        checkDatum(frequency, averageReward);
        int i = slot(inputs, action);
        visits[i] = frequency;
        q[i] = averageReward;
        markChanged(i);
    }

    /**
     * Adds a datum observed elsewhere: frequencies add and average rewards combine weighted by
     * frequency, {@code q = (v q + f r) / (v + f)}. Knowledge transfer is made of these.
     */
    public void absorb(long inputs, int action, int frequency, double averageReward) {
        checkDatum(frequency, averageReward);
        int i = slot(inputs, action);
        int v = visits[i];
        int total = Math.addExact(v, frequency);
        // A new pair takes the value as it is, and the incremental form adds exactly nothing when
        // the values agree: a pair that one table alone holds survives a merge bit for bit.
        q[i] = v == 0 ? averageReward : q[i] + (averageReward - q[i]) * frequency / total;
        visits[i] = total;
        markChanged(i);
    }

    /** The number of pairs changed (updated, put or absorbed) since the last {@link #clearChanged}. */
    public int changedCount() {
        return changedCount;
    }

    /**
     * Visits the pairs changed since the last {@link #clearChanged}, in the order they were first
     * changed (not sorted); the visitor must not modify this table.
     */
    public void forEachChanged(Visitor visitor) {
        for (int c = 0; c < changedCount; c++) {
            int i = changed[c];
            long k = pairs.key(i);
            visitor.accept(k >>> ACTION_BITS, (int) (k & ACTION_MASK), visits[i], q[i]);
        }
    }

    /** Forgets which pairs changed; the data stay. */
    public void clearChanged() {
        for (int c = 0; c < changedCount; c++) {
            isChanged[changed[c]] = false;
        }
        changedCount = 0;
    }

    private void markChanged(int i) {
        if (isChanged[i]) {
            return;
        }
        isChanged[i] = true;
        if (changedCount == changed.length) {
            changed = Arrays.copyOf(changed, Math.max(16, 2 * changedCount));
        }
        changed[changedCount++] = i;
    }

    /** Visits every datum in order (input text, then action); the visitor must not modify this table. */
    public void forEach(Visitor visitor) {
        int n = pairs.size();
        long[] order = new long[n];
        for (int i = 0; i < n; i++) {
            long k = pairs.key(i);
            order[i] = InputBits.textOrder(k >>> ACTION_BITS) << ACTION_BITS | (k & ACTION_MASK);
        }
        Arrays.sort(order);
        for (long o : order) {
            long inputs = InputBits.fromTextOrder(o >>> ACTION_BITS);
            int action = (int) (o & ACTION_MASK);
            int i = pairs.indexOf(key(inputs, action));
            visitor.accept(inputs, action, visits[i], q[i]);
        }
    }

    /** Every datum, in the order of {@link #forEach}. */
    public List<Datum> data() {
        List<Datum> out = new ArrayList<>(size());
        forEach((inputs, action, f, r) -> out.add(new Datum(inputs, action, f, r)));
        return out;
    }

    /** An independent copy. */
    public QTable copy() {
        return new QTable(this);
    }

    /** Replaces this table's contents with a copy of another's (a learner keeps its table object). */
    public void assign(QTable other) {
        if (other == this) {
            return;
        }
        pairs = other.pairs.copy();
        visits = other.visits.clone();
        q = other.q.clone();
        states = other.states.copy();
        seen = other.seen.clone();
        changed = other.changed.clone();
        changedCount = other.changedCount;
        isChanged = other.isChanged.clone();
    }

    /** Forgets everything. */
    public void clear() {
        pairs = new LongIndex();
        visits = new int[pairs.capacity()];
        q = new double[pairs.capacity()];
        states = new LongIndex();
        seen = new int[states.capacity()];
        changed = new int[16];
        changedCount = 0;
        isChanged = new boolean[pairs.capacity()];
    }

    /**
     * Whether a datum (q1, v1) is strictly preferred to (q2, v2): higher Q, then more visits. The
     * one choice rule of {@link #best} and of the training-set filter, so that the network learns
     * what the greedy table would play.
     */
    static boolean prefer(double q1, int v1, double q2, int v2) {
        return q1 > q2 || (q1 == q2 && v1 > v2);
    }

    /** Refuses inputs outside 35 bits and actions outside 1-28 (caller bugs, not user input). */
    static void check(long inputs, int action) {
        if (!InputBits.valid(inputs)) {
            throw new IllegalArgumentException("inputs " + Long.toHexString(inputs) + " use more than 35 bits");
        }
        if (action < 1 || action > ACTIONS) {
            throw new IllegalArgumentException("action " + action + " is not 1-28");
        }
    }

    private static long key(long inputs, int action) {
        return inputs << ACTION_BITS | action;
    }

    private static void checkDatum(int frequency, double averageReward) {
        if (frequency < 1) {
            throw new IllegalArgumentException("frequency " + frequency + " is not positive");
        }
        if (!Double.isFinite(averageReward)) {
            throw new IllegalArgumentException("average reward " + averageReward + " is not finite");
        }
    }

    /** The dense index of (inputs, action), creating an empty entry and indexing its state if new. */
    private int slot(long inputs, int action) {
        check(inputs, action);
        int before = pairs.size();
        int i = pairs.insert(key(inputs, action));
        if (i == before) {
            if (visits.length < pairs.capacity()) {
                visits = Arrays.copyOf(visits, pairs.capacity());
                q = Arrays.copyOf(q, pairs.capacity());
                isChanged = Arrays.copyOf(isChanged, pairs.capacity());
            }
            int sBefore = states.size();
            int s = states.insert(inputs);
            if (s == sBefore && seen.length < states.capacity()) {
                seen = Arrays.copyOf(seen, states.capacity());
            }
            seen[s] |= 1 << (action - 1);
        }
        return i;
    }
}
