package qsoccer.knowledge;

/**
 * One training datum of thesis Figure 4-3: an input vector, an action, how often it was visited
 * and its average reward (its Q value).
 *
 * @param inputs the 35 inputs, input n at bit n-1
 * @param action the action, 1-28
 * @param frequency the number of visits, at least 1
 * @param averageReward the Q value, finite
 */
public record Datum(long inputs, int action, int frequency, double averageReward) {
    /** Checks the ranges, so that every datum can be written to and read from a file. */
    public Datum {
        QTable.check(inputs, action);
        if (frequency < 1) {
            throw new IllegalArgumentException("frequency " + frequency + " is not positive");
        }
        if (!Double.isFinite(averageReward)) {
            throw new IllegalArgumentException("average reward " + averageReward + " is not finite");
        }
    }

    @Override
    public String toString() {
        return InputBits.toString(inputs) + "," + action + "," + frequency + "," + averageReward;
    }
}
