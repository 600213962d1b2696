package qsoccer.replay;

import java.util.Arrays;
import java.util.Objects;

import qsoccer.action.Action;
import qsoccer.perception.Inputs;

/**
 * One recorded decision: when, who, the 35 inputs he perceived, the action he chose and, for a
 * learned policy, the scores behind the choice.
 *
 * @param time   match time in seconds
 * @param player match index 0-21
 * @param inputs the 35 inputs, input n at bit n-1
 * @param action the chosen action id 1-28
 * @param scores 28 scores (network outputs or Q values), index id-1, NaN where none; null when
 *               the policy gave none (rule, random)
 */
public record DecisionRecord(double time, int player, long inputs, int action, float[] scores) {
    /** Whether the policy left scores to explain the choice. */
    public boolean hasScores() {
        return scores != null;
    }

    /** Whether input n (1-35) was set. */
    public boolean input(int n) {
        return Inputs.get(inputs, n);
    }

    /** Equal when every field is, the scores compared by content (a record alone compares the array's identity). */
    @Override
    public boolean equals(Object o) {
        return o instanceof DecisionRecord d && Double.compare(time, d.time) == 0 && player == d.player
                && inputs == d.inputs && action == d.action && Arrays.equals(scores, d.scores);
    }

    @Override
    public int hashCode() {
        return Objects.hash(time, player, inputs, action) * 31 + Arrays.hashCode(scores);
    }

    @Override
    public String toString() {
        return "DecisionRecord[time=" + time + ", player=" + player + ", inputs=" + Inputs.toString(inputs)
                + ", action=" + action + ", scores=" + Arrays.toString(scores) + "]";
    }

    /** Whether action id was legal: the legality rule reads only input 3 (I have ball). */
    public boolean legal(int id) {
        return Action.of(id).legal(input(Inputs.I_HAVE_BALL));
    }
}
