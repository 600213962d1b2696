package qsoccer.nn;

/**
 * How well a network fits a one-hot training set: the mean absolute error over all examples and
 * outputs, and the agreement, the share of examples whose best (legal) output is the target.
 */
public record Evaluation(double mae, double agreement) {}
