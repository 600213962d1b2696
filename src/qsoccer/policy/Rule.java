package qsoccer.policy;

import qsoccer.perception.Inputs;

/**
 * One expert rule: when every input in {@code when} is set and every input in {@code unless} is
 * clear, play {@code action} (if legal). Rules are read top to bottom; the first that fires wins.
 *
 * @param name   what a football person would call it
 * @param when   inputs (1-35) that must be 1, as a bit mask
 * @param unless inputs that must be 0, as a bit mask
 * @param action the action id to play
 * @param chance the probability that the rule fires when its inputs match (1 for a firm rule),
 *               which varies the choice between near-equal options
 */
public record Rule(String name, long when, long unless, int action, double chance) {
    /** Whether the rule's inputs match (before its chance is drawn). */
    public boolean matches(long inputs) {
        return (inputs & when) == when && (inputs & unless) == 0;
    }

    /** A bit mask of the given input numbers. */
    public static long inputs(int... numbers) {
        long m = 0;
        for (int n : numbers) {
            if (n < 1 || n > Inputs.COUNT) {
                throw new IllegalArgumentException("input must be 1-35, got " + n);
            }
            m |= 1L << (n - 1);
        }
        return m;
    }
}
