package qsoccer.nn;

import java.util.SplittableRandom;

/**
 * Trains a network on binary inputs with one-hot targets by online back-propagation over epochs
 * in a seeded shuffled order, and stops on a rule a reader can defend.
 *
 * <p>The thesis stops when the mean absolute error (MAE) is below 0.15, but with one-hot targets
 * over many outputs that holds almost at once (all outputs near 0 already give about
 * {@code 1/outputs} per output), so it says little. After every epoch the network is therefore
 * evaluated with fixed weights (MAE and agreement, see {@link #evaluate}), and training stops after
 * epoch {@code e} when the MAE is below {@code maeTarget} and either
 * <ul>
 *   <li>the agreement is 100 % (it cannot improve), or
 *   <li>the plateau rule: {@code e >= minEpochs} and the best agreement so far has gained at most
 *       {@code minGain} over the last {@code w} epochs (best after {@code e} minus best after
 *       {@code e - w}), where {@code w = max(patience, ceil(patienceSteps / examples))};
 * </ul>
 * or else at {@code maxEpochs}. Why the warm-up and the least window in steps: from small random
 * weights training starts on a plateau of its own, where the hidden units are still nearly alike
 * and all outputs fall together towards their 0 targets before they separate. Agreement stays flat
 * there (measured: about 1,500 steps for 40 random examples at rate 0.5, about 10 epochs for 8,000),
 * so without them a five-epoch plateau would end training before it has begun.
 *
 * <p>The weights kept are those of the epoch with the best agreement (ties: the lower MAE, then the
 * earlier epoch), not necessarily the last; the report gives their MAE and agreement.
 *
 * <p>A filtered training set holds each input vector once, but different vectors may still be
 * indistinguishable to a small network, so 100 % agreement is reachable only if the network can
 * separate them all; the plateau rule ends training when it stops getting closer.
 *
 * @param rate learning rate alpha, positive
 * @param maeTarget the thesis's MAE threshold
 * @param minEpochs epochs before the plateau rule applies
 * @param patience epochs over which the agreement must have stopped improving
 * @param patienceSteps training steps the plateau must span at least
 * @param minGain the gain in agreement (a share, 0.005 = 0.5 percentage points) that still counts
 *     as improving
 * @param maxEpochs the epoch cap
 */
public record Trainer(double rate, double maeTarget, int minEpochs, int patience, int patienceSteps,
        double minGain, int maxEpochs) {
    /**
     * Default learning rate. The thesis gives none. On one-hot sets of 40 to 8,000 examples
     * (random targets, and a rule with 5 % noise), under this stop rule, 1.0 reached the same or a
     * higher training agreement than 0.5 in fewer epochs; at 0.5 random sets of 2,000 or more
     * examples learned so slowly that the plateau rule ended them near 10 % agreement where 1.0
     * reached 35 % (2,000) and 17 % (8,000); 2.0 was faster on small sets but worse on large ones.
     */
    public static final double DEFAULT_RATE = 1.0;
    /** The thesis's stopping error. */
    public static final double DEFAULT_MAE_TARGET = 0.15;
    /** Default warm-up in epochs before the plateau rule applies. */
    public static final int DEFAULT_MIN_EPOCHS = 20;
    /** Default plateau length in epochs. */
    public static final int DEFAULT_PATIENCE = 5;
    /** Default least plateau length in training steps. */
    public static final int DEFAULT_PATIENCE_STEPS = 10_000;
    /** Default smallest gain in agreement that counts: half a percentage point. */
    public static final double DEFAULT_MIN_GAIN = 0.005;
    /** Default epoch cap. */
    public static final int DEFAULT_MAX_EPOCHS = 200;

    /** Called after every epoch with the evaluation of that epoch's weights. */
    @FunctionalInterface
    public interface EpochListener {
        void epochDone(int epoch, double mae, double agreement);
    }

    /** Checks the settings. */
    public Trainer {
        if (!(rate > 0.0 && rate < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("learning rate must be positive and finite: " + rate);
        }
        if (!(maeTarget > 0.0)) {
            throw new IllegalArgumentException("MAE target must be positive: " + maeTarget);
        }
        if (minEpochs < 0) {
            throw new IllegalArgumentException("minimum epochs must not be negative: " + minEpochs);
        }
        if (patience < 1) {
            throw new IllegalArgumentException("patience must be at least 1: " + patience);
        }
        if (patienceSteps < 0) {
            throw new IllegalArgumentException("patience in steps must not be negative: " + patienceSteps);
        }
        if (!(minGain >= 0.0 && minGain < 1.0)) {
            throw new IllegalArgumentException("minimum gain must be in [0, 1): " + minGain);
        }
        if (maxEpochs < 1) {
            throw new IllegalArgumentException("epoch cap must be at least 1: " + maxEpochs);
        }
    }

    /**
     * The defaults: rate 1.0, MAE below 0.15, at least 20 epochs, a plateau of 5 epochs and at
     * least 10,000 steps, gain 0.5 points, cap 200 epochs.
     */
    public static Trainer defaults() {
        return new Trainer(DEFAULT_RATE, DEFAULT_MAE_TARGET, DEFAULT_MIN_EPOCHS, DEFAULT_PATIENCE,
                DEFAULT_PATIENCE_STEPS, DEFAULT_MIN_GAIN, DEFAULT_MAX_EPOCHS);
    }

    /** The same settings with another epoch cap. */
    public Trainer withMaxEpochs(int cap) {
        return new Trainer(rate, maeTarget, minEpochs, patience, patienceSteps, minGain, cap);
    }

    /** The plateau window in epochs for a training set of {@code examples} examples. */
    public int window(int examples) {
        long bySteps = examples == 0 ? 0 : (patienceSteps + (long) examples - 1) / examples;
        return (int) Math.min(Integer.MAX_VALUE, Math.max(patience, bySteps));
    }

    /** {@link #train(Network, long[], int[], int[], SplittableRandom, EpochListener)} without a listener. */
    public TrainingReport train(Network net, long[] inputs, int[] targets, int[] legalMasks,
            SplittableRandom rng) {
        return train(net, inputs, targets, legalMasks, rng, null);
    }

    /**
     * Trains {@code net} in place on examples {@code (inputs[e], targets[e])}, targets 0-based
     * output indices, taking the error on every output; MAE and agreement count among the outputs
     * legal in {@code legalMasks[e]} if masks are given (each must contain its target), else among
     * all outputs. The order of every epoch
     * is a Fisher-Yates shuffle of the previous one drawn from {@code rng}, so the same seed and
     * data give the same weights. With no examples the network is left alone and the report has
     * zero epochs and NaN error and agreement.
     */
    public TrainingReport train(Network net, long[] inputs, int[] targets, int[] legalMasks,
            SplittableRandom rng, EpochListener listener) {
        int n = checkExamples(net, inputs, targets, legalMasks);
        if (n == 0) {
            return new TrainingReport(0, Double.NaN, Double.NaN, false, 0);
        }
        int[] order = new int[n];
        for (int e = 0; e < n; e++) {
            order[e] = e;
        }
        Tally tally = new Tally(net.outputs());
        int[] bestSoFar = new int[maxEpochs + 1];
        Network kept = net.copy();
        int keptCorrect = -1;
        double keptMae = Double.NaN;
        int keptEpoch = 0;
        long allowedGain = (long) Math.floor(minGain * n + 1e-9);
        int w = window(n);
        int epoch = 0;
        boolean byRule = false;
        while (epoch < maxEpochs && !byRule) {
            shuffle(order, rng);
            for (int e : order) {
                net.trainExample(inputs[e], targets[e], rate);
            }
            epoch++;
            tally.run(net, inputs, targets, legalMasks);
            int correct = tally.correct;
            double mae = tally.mae();
            if (listener != null) {
                listener.epochDone(epoch, mae, (double) correct / n);
            }
            if (correct > keptCorrect || (correct == keptCorrect && mae < keptMae)) {
                kept.copyWeightsFrom(net);
                keptCorrect = correct;
                keptMae = mae;
                keptEpoch = epoch;
            }
            bestSoFar[epoch] = keptCorrect;
            boolean plateau = correct == n
                    || (epoch >= minEpochs && epoch > w && keptCorrect - bestSoFar[epoch - w] <= allowedGain);
            byRule = mae < maeTarget && plateau;
        }
        if (keptEpoch != epoch) {
            net.copyWeightsFrom(kept);
        }
        return new TrainingReport(epoch, keptMae, (double) keptCorrect / n, !byRule, (long) epoch * n);
    }

    /**
     * Trains {@code net} in place by {@code steps} back-propagation steps, each on an example drawn
     * at random (with replacement) in proportion to its {@code weights[e]}. With masks, each step
     * takes the error only on the outputs legal in its example's mask
     * ({@link Network#trainExample(long, int, int, double)}); without, on all outputs. No
     * evaluation and no stop rule but the step cap: measure the result with {@link #evaluate}.
     * The training loop uses this after every match with a state's visits as its weight, because
     * what a player's brain must get right are the situations he meets, while most vectors of the
     * set were met once. The same seed and data give the same weights.
     *
     * @param weights non-negative, not all 0
     */
    public void trainSampled(Network net, long[] inputs, int[] targets, int[] legalMasks, int[] weights,
            long steps, SplittableRandom rng) {
        int n = checkExamples(net, inputs, targets, legalMasks);
        if (weights.length != n) {
            throw new IllegalArgumentException(n + " examples but " + weights.length + " weights");
        }
        if (steps < 0) {
            throw new IllegalArgumentException("steps " + steps + " is negative");
        }
        if (n == 0 || steps == 0) {
            return;
        }
        long[] cumulative = new long[n];
        long total = 0;
        for (int e = 0; e < n; e++) {
            if (weights[e] < 0) {
                throw new IllegalArgumentException("example " + e + " has weight " + weights[e]);
            }
            total += weights[e];
            cumulative[e] = total;
        }
        if (total == 0) {
            throw new IllegalArgumentException("every weight is 0");
        }
        WeightedDraw draw = new WeightedDraw(cumulative);
        for (long s = 0; s < steps; s++) {
            int e = draw.index(rng.nextLong(total));
            if (legalMasks == null) {
                net.trainExample(inputs[e], targets[e], rate);
            } else {
                net.trainExample(inputs[e], targets[e], legalMasks[e], rate);
            }
        }
    }

    /**
     * The mean absolute error ({@code |t - y|} with one-hot {@code t}) and the agreement of
     * {@code net} on these examples. With masks, both count only each example's legal outputs
     * (those a player could choose there, and the only ones {@link #trainSampled} trains);
     * without, every output. With no examples both are NaN.
     */
    public static Evaluation evaluate(Network net, long[] inputs, int[] targets, int[] legalMasks) {
        int n = checkExamples(net, inputs, targets, legalMasks);
        if (n == 0) {
            return new Evaluation(Double.NaN, Double.NaN);
        }
        Tally tally = new Tally(net.outputs());
        tally.run(net, inputs, targets, legalMasks);
        return new Evaluation(tally.mae(), (double) tally.correct / n);
    }

    /** The summed absolute error and the number of agreeing examples of one pass over a data set. */
    private static final class Tally {
        private final double[] out;
        double errorSum;
        int correct;
        /** Outputs the error was summed over: all of every example's, or only the legal ones. */
        long counted;

        Tally(int outputs) {
            out = new double[outputs];
        }

        double mae() {
            return errorSum / counted;
        }

        // Best means the highest sigmoid output, ties to the lowest index, as Network.bestAction.
        void run(Network net, long[] inputs, int[] targets, int[] legalMasks) {
            errorSum = 0.0;
            correct = 0;
            counted = 0;
            for (int e = 0; e < inputs.length; e++) {
                int target = targets[e];
                int mask = legalMasks == null ? -1 : legalMasks[e];
                net.forwardBinary(inputs[e], out);
                int best = -1;
                double yBest = Double.NEGATIVE_INFINITY;
                for (int k = 0; k < out.length; k++) {
                    if ((mask & (1 << k)) == 0) {
                        continue;
                    }
                    double yk = out[k];
                    errorSum += k == target ? 1.0 - yk : yk;
                    counted++;
                    if (yk > yBest) {
                        yBest = yk;
                        best = k;
                    }
                }
                if (best == target) {
                    correct++;
                }
            }
        }
    }

    private static void shuffle(int[] order, SplittableRandom rng) {
        for (int i = order.length - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = order[i];
            order[i] = order[j];
            order[j] = t;
        }
    }

    // Checks everything before the first step, so bad data never leaves a half-trained network.
    private static int checkExamples(Network net, long[] inputs, int[] targets, int[] legalMasks) {
        int n = inputs.length;
        if (targets.length != n || (legalMasks != null && legalMasks.length != n)) {
            throw new IllegalArgumentException("inputs, targets and masks differ in length: " + n + ", "
                    + targets.length + ", " + (legalMasks == null ? "none" : legalMasks.length));
        }
        long inputBits = net.inputs() == 64 ? -1L : (1L << net.inputs()) - 1;
        int outputBits = net.outputs() == 32 ? -1 : (1 << net.outputs()) - 1;
        for (int e = 0; e < n; e++) {
            if ((inputs[e] & ~inputBits) != 0) {
                throw new IllegalArgumentException("example " + e + " has input bits beyond " + net.inputs());
            }
            if (targets[e] < 0 || targets[e] >= net.outputs()) {
                throw new IllegalArgumentException("example " + e + " has target " + targets[e]
                        + ", outputs are 0.." + (net.outputs() - 1));
            }
            if (legalMasks != null) {
                int m = legalMasks[e];
                if ((m & ~outputBits) != 0 || (m & (1 << targets[e])) == 0) {
                    throw new IllegalArgumentException("example " + e + " has legal mask "
                            + Integer.toHexString(m) + " without its target " + targets[e]
                            + " or beyond the outputs");
                }
            }
        }
        return n;
    }
}
