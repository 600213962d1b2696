package qsoccer.nn;

/**
 * The outcome of {@link Trainer#train}: epochs run, the mean absolute error and agreement of the
 * weights kept (those of the best-agreement epoch), whether the epoch cap stopped it, and the
 * number of training steps taken (epochs times examples).
 */
public record TrainingReport(
        int epochs, double mae, double agreement, boolean stoppedByCap, long examplesSeen) {}
