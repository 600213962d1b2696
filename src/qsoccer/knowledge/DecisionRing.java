package qsoccer.knowledge;

/**
 * The newest decisions of one player (inputs, action, match time) in fixed arrays: recording
 * allocates nothing, and when the ring is full the oldest decision is dropped. The chains that
 * credit decisions ({@link ExperienceLog}, {@link PossessionChain}) read and trim it directly.
 */
final class DecisionRing {
    final long[] inputs;
    final int[] actions;
    final double[] times;
    /** Ring position of the oldest kept decision. */
    int head;
    /** Decisions kept. */
    int count;

    DecisionRing(int capacity) {
        inputs = new long[capacity];
        actions = new int[capacity];
        times = new double[capacity];
    }

    /** The ring's size. */
    int capacity() {
        return inputs.length;
    }

    /** The ring position of the k-th kept decision, oldest first. */
    int at(int k) {
        return (head + k) % inputs.length;
    }

    /** Keeps a decision, dropping the oldest when full. */
    void record(long in, int action, double time) {
        QTable.check(in, action);
        int cap = inputs.length;
        int at;
        if (count < cap) {
            at = (head + count) % cap;
            count++;
        } else {
            at = head;
            head = (head + 1) % cap;
        }
        inputs[at] = in;
        actions[at] = action;
        times[at] = time;
    }

    /** Forgets every decision. */
    void clear() {
        head = 0;
        count = 0;
    }
}
