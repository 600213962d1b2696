package qsoccer.nn;

import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * A three-layer perceptron (inputs, one sigmoid hidden layer, sigmoid outputs) trained by online
 * back-propagation as in thesis section 2.6.
 *
 * <p>Binary inputs are packed in a {@code long}: input {@code i+1} (0-based index {@code i}) is
 * bit {@code i}. Output {@code k} is bit {@code k} of a legal-output mask. Hence at most 64 inputs
 * and 32 outputs.
 *
 * <p>Not thread-safe: a forward pass writes preallocated scratch arrays inside the network, so
 * that neither a forward pass nor a training step allocates. Give each thread its own
 * {@link #copy()}.
 *
 * <p>Weight layout, chosen for speed: the hidden weights are stored per input
 * ({@code hcol[i][j]} is input {@code i} to hidden unit {@code j}) so that the binary pass adds
 * one contiguous column per active input; the output weights per hidden unit
 * ({@code orow[j][k]}) so that the forward pass adds {@code h_j} times one contiguous row and
 * the backward pass reads and updates one row per hidden unit in a single sweep. Rows are arrays
 * of their own rather than slices of one flat array: HotSpot's C2 (JDK 17) vectorizes
 * {@code acc[j] += col[j]} but not {@code acc[j] += w[base + j]}, since it cannot rule out that
 * {@code acc} and {@code w} are one array (measured 2 to 5 times faster here). Every sum adds its
 * terms in increasing index order, bias first, in every path, so the paths agree bit for bit.
 */
public final class Network {
    /** Most inputs: a binary input vector is one {@code long}. */
    public static final int MAX_INPUTS = 64;
    /** Most outputs: a legal-output mask is one {@code int}. */
    public static final int MAX_OUTPUTS = 32;

    private final int inputs;
    private final int hidden;
    private final int outputs;
    private final long inputBits;
    private final int outputBits;

    private final double[] hb;
    private final double[][] hcol;
    private final double[] ob;
    private final double[][] orow;

    // Scratch of the last forward pass and training step.
    private final double[] h;
    private final double[] zo;
    private final double[] y;
    private final double[] dOut;
    private final double[] rdOut;
    private final double[] rdHid;

    private Network(int inputs, int hidden, int outputs) {
        if (inputs < 1 || inputs > MAX_INPUTS) {
            throw new IllegalArgumentException("inputs must be 1.." + MAX_INPUTS + ": " + inputs);
        }
        if (hidden < 1) {
            throw new IllegalArgumentException("hidden must be at least 1: " + hidden);
        }
        if (outputs < 1 || outputs > MAX_OUTPUTS) {
            throw new IllegalArgumentException("outputs must be 1.." + MAX_OUTPUTS + ": " + outputs);
        }
        this.inputs = inputs;
        this.hidden = hidden;
        this.outputs = outputs;
        this.inputBits = inputs == 64 ? -1L : (1L << inputs) - 1;
        this.outputBits = outputs == 32 ? -1 : (1 << outputs) - 1;
        hb = new double[hidden];
        hcol = new double[inputs][hidden];
        ob = new double[outputs];
        orow = new double[hidden][outputs];
        h = new double[hidden];
        zo = new double[outputs];
        y = new double[outputs];
        dOut = new double[outputs];
        rdOut = new double[outputs];
        rdHid = new double[hidden];
    }

    /**
     * A network with small random weights: each bias and weight is uniform in
     * {@code [-a, a)} with {@code a = 0.5 / sqrt(fanIn)}, where {@code fanIn} counts the unit's
     * incoming weights including its bias ({@code inputs+1} for a hidden unit, {@code hidden+1}
     * for an output unit). That keeps pre-activations around 0, where the sigmoid is steepest,
     * whatever the layer sizes. Values are drawn in file order: hidden unit 1 (bias, then inputs 1
     * to n), hidden unit 2, ..., then output unit 1, and so on.
     */
    public Network(int inputs, int hidden, int outputs, SplittableRandom rng) {
        this(inputs, hidden, outputs);
        double ah = 0.5 / Math.sqrt(inputs + 1.0);
        for (int j = 0; j < hidden; j++) {
            hb[j] = uniform(rng, ah);
            for (int i = 0; i < inputs; i++) {
                hcol[i][j] = uniform(rng, ah);
            }
        }
        double ao = 0.5 / Math.sqrt(hidden + 1.0);
        for (int k = 0; k < outputs; k++) {
            ob[k] = uniform(rng, ao);
            for (int j = 0; j < hidden; j++) {
                orow[j][k] = uniform(rng, ao);
            }
        }
    }

    // (2u - 1) is +0.0, never -0.0, when u = 0.5, so no weight starts as -0.0 (see fromRows).
    private static double uniform(SplittableRandom rng, double a) {
        return a * (2.0 * rng.nextDouble() - 1.0);
    }

    /**
     * A network with the given weights, one row per unit as in the network file: hidden row
     * {@code j} is {@code bias, w_1 .. w_inputs}, output row {@code k} is
     * {@code bias, w_1 .. w_hidden}. The dimensions follow from the rows. Weights must be finite.
     * A weight of {@code -0.0} is stored as {@code +0.0} (the same number): weights are then never
     * {@code -0.0}, which is what makes the binary training step bit-identical to the general one.
     */
    public static Network fromRows(double[][] hiddenRows, double[][] outputRows) {
        if (hiddenRows.length == 0 || outputRows.length == 0) {
            throw new IllegalArgumentException("no hidden or no output units");
        }
        int in = hiddenRows[0].length - 1;
        int hid = hiddenRows.length;
        Network n = new Network(in, hid, outputRows.length);
        for (int j = 0; j < hid; j++) {
            double[] row = checkRow(hiddenRows[j], in + 1, "hidden", j);
            n.hb[j] = row[0] + 0.0;
            for (int i = 0; i < in; i++) {
                n.hcol[i][j] = row[i + 1] + 0.0;
            }
        }
        for (int k = 0; k < n.outputs; k++) {
            double[] row = checkRow(outputRows[k], hid + 1, "output", k);
            n.ob[k] = row[0] + 0.0;
            for (int j = 0; j < hid; j++) {
                n.orow[j][k] = row[j + 1] + 0.0;
            }
        }
        return n;
    }

    private static double[] checkRow(double[] row, int length, String layer, int index) {
        if (row.length != length) {
            throw new IllegalArgumentException(
                    layer + " row " + index + " has " + row.length + " values, expected " + length);
        }
        for (double v : row) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException(layer + " row " + index + " has a non-finite weight");
            }
        }
        return row;
    }

    /** A network with the same dimensions and weights and its own scratch space. */
    public Network copy() {
        Network n = new Network(inputs, hidden, outputs);
        n.copyWeightsFrom(this);
        return n;
    }

    /** Overwrites this network's weights with those of {@code other}, which has the same dimensions. */
    public void copyWeightsFrom(Network other) {
        if (!sameShape(other)) {
            throw new IllegalArgumentException("networks differ in shape: " + shape() + " vs "
                    + other.shape());
        }
        System.arraycopy(other.hb, 0, hb, 0, hb.length);
        copyRows(other.hcol, hcol);
        System.arraycopy(other.ob, 0, ob, 0, ob.length);
        copyRows(other.orow, orow);
    }

    /** Whether {@code other} has the same dimensions and bit-identical weights. */
    public boolean sameWeights(Network other) {
        return sameShape(other)
                && Arrays.equals(hb, other.hb)
                && Arrays.deepEquals(hcol, other.hcol)
                && Arrays.equals(ob, other.ob)
                && Arrays.deepEquals(orow, other.orow);
    }

    private boolean sameShape(Network other) {
        return inputs == other.inputs && hidden == other.hidden && outputs == other.outputs;
    }

    /** The dimensions as {@code inputs-hidden-outputs}, for messages. */
    public String shape() {
        return inputs + "-" + hidden + "-" + outputs;
    }

    /** The number of inputs. */
    public int inputs() {
        return inputs;
    }

    /** The number of hidden units. */
    public int hidden() {
        return hidden;
    }

    /** The number of outputs. */
    public int outputs() {
        return outputs;
    }

    /** The bias of hidden unit {@code j} (0-based). */
    public double hiddenBias(int j) {
        return hb[j];
    }

    /** The weight from input {@code i} to hidden unit {@code j} (both 0-based). */
    public double hiddenWeight(int j, int i) {
        return hcol[i][j];
    }

    /** The bias of output unit {@code k} (0-based). */
    public double outputBias(int k) {
        return ob[k];
    }

    /** The weight from hidden unit {@code j} to output unit {@code k} (both 0-based). */
    public double outputWeight(int k, int j) {
        return orow[j][k];
    }

    private static void copyRows(double[][] from, double[][] to) {
        for (int r = 0; r < from.length; r++) {
            System.arraycopy(from[r], 0, to[r], 0, from[r].length);
        }
    }

    /** The hidden layer as rows {@code bias, w_1 .. w_inputs}, one per unit (a fresh array). */
    public double[][] hiddenRows() {
        double[][] rows = new double[hidden][inputs + 1];
        for (int j = 0; j < hidden; j++) {
            rows[j][0] = hb[j];
            for (int i = 0; i < inputs; i++) {
                rows[j][i + 1] = hcol[i][j];
            }
        }
        return rows;
    }

    /** The output layer as rows {@code bias, w_1 .. w_hidden}, one per unit (a fresh array). */
    public double[][] outputRows() {
        double[][] rows = new double[outputs][hidden + 1];
        for (int k = 0; k < outputs; k++) {
            rows[k][0] = ob[k];
            for (int j = 0; j < hidden; j++) {
                rows[k][j + 1] = orow[j][k];
            }
        }
        return rows;
    }

    /** The logistic function {@code 1 / (1 + e^-z)} used by every unit. */
    // Math.exp, not StrictMath.exp: about 1.7 times faster here, and HotSpot runs interpreted and
    // compiled code through the same exp stub, so results repeat within one JVM build and CPU
    // (checked: -Xint, C1 and C2 gave identical bits on 3 million arguments). Another JVM or CPU
    // family may differ in the last bit, which can change a tie but nothing else.
    public static double sigmoid(double z) {
        return 1.0 / (1.0 + Math.exp(-z));
    }

    // ------------------------------------------------------------------ forward

    /**
     * The reference forward pass: {@code out[k]} becomes output {@code k} for input vector
     * {@code x}. Each pre-activation is the bias plus {@code x_i w_i} for every input in increasing
     * index order, zero inputs included.
     */
    public void forward(double[] x, double[] out) {
        if (x.length != inputs || out.length != outputs) {
            throw new IllegalArgumentException("expected " + inputs + " inputs and " + outputs
                    + " outputs, got " + x.length + " and " + out.length);
        }
        for (int j = 0; j < hidden; j++) {
            double z = hb[j];
            for (int i = 0; i < inputs; i++) {
                z += x[i] * hcol[i][j];
            }
            h[j] = sigmoid(z);
        }
        for (int k = 0; k < outputs; k++) {
            double z = ob[k];
            for (int j = 0; j < hidden; j++) {
                z += h[j] * orow[j][k];
            }
            out[k] = sigmoid(z);
        }
    }

    /**
     * The forward pass for binary inputs (input {@code i+1} is bit {@code i} of {@code bits}),
     * bit-identical to {@link #forward} on the 0/1 vector. Each hidden pre-activation is the bias
     * plus the weights of the set bits, in increasing input order. Why that equals
     * {@code forward}: {@code 1.0 * w == w} exactly, and a skipped term {@code 0.0 * w} is a zero,
     * and adding a zero to a sum leaves it unchanged except that {@code -0.0 + +0.0} is
     * {@code +0.0}; so the two pre-activations are equal and can differ only in the sign of a zero,
     * which the sigmoid does not see ({@code e^0 = e^-0 = 1}). From the hidden layer on, both
     * paths run the same arithmetic in the same order.
     */
    public void forwardBinary(long bits, double[] out) {
        if (out.length != outputs) {
            throw new IllegalArgumentException("expected " + outputs + " outputs, got " + out.length);
        }
        hiddenFromBits(bits);
        outputPreActivations();
        for (int k = 0; k < outputs; k++) {
            out[k] = sigmoid(zo[k]);
        }
    }

    /** The outputs (sigmoid applied) for binary inputs, for a viewer; same as {@link #forwardBinary}. */
    public void scores(long bits, double[] out) {
        forwardBinary(bits, out);
    }

    /** Copies the hidden activations of the last forward pass into {@code out}, for a viewer. */
    public void lastHidden(double[] out) {
        System.arraycopy(h, 0, out, 0, hidden);
    }

    private void hiddenFromBits(long bits) {
        if ((bits & ~inputBits) != 0) {
            throw new IllegalArgumentException("input bits beyond input " + inputs + ": "
                    + Long.toHexString(bits));
        }
        final double[] acc = h;
        final int n = hidden;
        System.arraycopy(hb, 0, acc, 0, n);
        // Up to four columns per pass over acc, fewer passes of a short loop; written left to
        // right, ((acc + c0) + c1) + ... keeps the one-column-at-a-time order of summation.
        long b = bits;
        while (b != 0) {
            double[] c0 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            if (b == 0) {
                for (int j = 0; j < n; j++) {
                    acc[j] += c0[j];
                }
                break;
            }
            double[] c1 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            if (b == 0) {
                for (int j = 0; j < n; j++) {
                    acc[j] = acc[j] + c0[j] + c1[j];
                }
                break;
            }
            double[] c2 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            if (b == 0) {
                for (int j = 0; j < n; j++) {
                    acc[j] = acc[j] + c0[j] + c1[j] + c2[j];
                }
                break;
            }
            double[] c3 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            for (int j = 0; j < n; j++) {
                acc[j] = acc[j] + c0[j] + c1[j] + c2[j] + c3[j];
            }
        }
        for (int j = 0; j < n; j++) {
            acc[j] = sigmoid(acc[j]);
        }
    }

    // Output pre-activations from h: bias, then h_j w_jk in increasing j, like forward(); four
    // hidden units per pass, summed left to right so the order is unchanged.
    private void outputPreActivations() {
        final double[] acc = zo;
        final double[] hh = h;
        final double[][] w = orow;
        final int m = outputs;
        final int n = hidden;
        System.arraycopy(ob, 0, acc, 0, m);
        int j = 0;
        for (; j + 4 <= n; j += 4) {
            double h0 = hh[j];
            double h1 = hh[j + 1];
            double h2 = hh[j + 2];
            double h3 = hh[j + 3];
            double[] r0 = w[j];
            double[] r1 = w[j + 1];
            double[] r2 = w[j + 2];
            double[] r3 = w[j + 3];
            for (int k = 0; k < m; k++) {
                acc[k] = acc[k] + h0 * r0[k] + h1 * r1[k] + h2 * r2[k] + h3 * r3[k];
            }
        }
        for (; j < n; j++) {
            double hj = hh[j];
            double[] r = w[j];
            for (int k = 0; k < m; k++) {
                acc[k] += hj * r[k];
            }
        }
    }

    /**
     * The index of the highest output among those whose bit is set in {@code legalMask}, ties to
     * the lowest index: exactly the argmax of the sigmoid outputs of {@link #forwardBinary}.
     * It compares pre-activations instead, which needs no exponential for the outputs; the
     * computed sigmoid is non-decreasing ({@code Math.exp} is semi-monotonic and rounding is
     * monotonic) but can map two different pre-activations to the same double, so a lower legal
     * output whose pre-activation lies close enough below the maximum to possibly round to the same
     * sigmoid is checked with the sigmoid itself.
     */
    public int bestAction(long bits, int legalMask) {
        if (legalMask == 0 || (legalMask & ~outputBits) != 0) {
            throw new IllegalArgumentException("legal mask must name some of outputs 0.." + (outputs - 1)
                    + ": " + Integer.toHexString(legalMask));
        }
        hiddenFromBits(bits);
        outputPreActivations();
        int best = Integer.numberOfTrailingZeros(legalMask);
        double zBest = zo[best];
        for (int m = legalMask & (legalMask - 1); m != 0; m &= m - 1) {
            int k = Integer.numberOfTrailingZeros(m);
            if (zo[k] > zBest) {
                zBest = zo[k];
                best = k;
            }
        }
        int lower = legalMask & ((1 << best) - 1);
        return lower == 0 ? best : lowestTie(lower, best, zBest);
    }

    /**
     * The lowest output in {@code lower} (the legal outputs below {@code best}) whose sigmoid
     * equals that of {@code zBest}, else {@code best}. No output above {@code best} can win and
     * none below can exceed it, because the computed sigmoid is non-decreasing. Only outputs
     * within {@code gap} below {@code zBest} can tie: the computed sigmoid is within
     * {@code E = 2^-51} of the exact one (exp within 1 ulp, then two roundings), so a tie needs
     * exact sigmoids within {@code 2E = 8.9e-16}, while over the gap the exact sigmoid rises by at
     * least {@code gap * e^-(|zBest|+gap) / 4}: {@code 8e-14} for {@code |zBest| <= 8} and gap
     * {@code 1e-9}, {@code 4.6e-15} for {@code |zBest| <= 30} and gap {@code 0.25}. Beyond 30
     * the sigmoid saturates and every lower legal output is checked.
     */
    private int lowestTie(int lower, int best, double zBest) {
        double a = Math.abs(zBest);
        double gap = a <= 8.0 ? 1e-9 : a <= 30.0 ? 0.25 : Double.POSITIVE_INFINITY;
        double sBest = Double.NaN;
        for (int m = lower; m != 0; m &= m - 1) {
            int k = Integer.numberOfTrailingZeros(m);
            if (zBest - zo[k] < gap) {
                if (Double.isNaN(sBest)) {
                    sBest = sigmoid(zBest);
                }
                if (sigmoid(zo[k]) == sBest) {
                    return k;
                }
            }
        }
        return best;
    }

    // ------------------------------------------------------------------ training

    /**
     * One online back-propagation step (thesis 2.6) for binary inputs and a one-hot target:
     * output {@code target} (0-based) should be 1, the others 0. Only the columns of the active
     * inputs get input-weight updates, which is exact because {@code x_i = 0} gives
     * {@code dW = 0}; the result is bit-identical to {@link #trainExample(double[], double[], double)}
     * on the 0/1 vector and the one-hot target vector.
     */
    public void trainExample(long bits, int target, double rate) {
        trainExample(bits, target, outputBits, rate);
    }

    /**
     * The same step with the error taken only on the outputs set in {@code errorMask} (which must
     * contain {@code target}): the others get delta 0, so their weights stay and they add nothing to
     * the hidden deltas. The training loop passes the actions legal in the example's state: the
     * player can never choose the others there, so the example says nothing about them. With every
     * bit set this is {@link #trainExample(long, int, double)}; it is bit-identical to
     * {@link #trainExample(double[], double[], int, double)} on the 0/1 and one-hot vectors.
     */
    public void trainExample(long bits, int target, int errorMask, double rate) {
        checkRate(rate);
        if (target < 0 || target >= outputs) {
            throw new IllegalArgumentException("target must be 0.." + (outputs - 1) + ": " + target);
        }
        checkErrorMask(errorMask, target);
        hiddenFromBits(bits);
        outputPreActivations();
        if (errorMask == outputBits) {
            for (int k = 0; k < outputs; k++) {
                dOut[k] = outputDelta(k == target ? 1.0 : 0.0, sigmoid(zo[k]));
            }
        } else {
            // A masked output needs no sigmoid: its delta is 0 whatever it is.
            for (int k = 0; k < outputs; k++) {
                dOut[k] = (errorMask & (1 << k)) == 0 ? 0.0 : outputDelta(k == target ? 1.0 : 0.0, sigmoid(zo[k]));
            }
        }
        backward(rate);
        final int n = hidden;
        final double[] rd = rdHid;
        for (int j = 0; j < n; j++) {
            hb[j] += rd[j];
        }
        // Two columns per pass: half the passes of a short loop.
        long b = bits;
        while (b != 0) {
            double[] c0 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            if (b == 0) {
                for (int j = 0; j < n; j++) {
                    c0[j] += rd[j];
                }
                break;
            }
            double[] c1 = hcol[Long.numberOfTrailingZeros(b)];
            b &= b - 1;
            for (int j = 0; j < n; j++) {
                double r = rd[j];
                c0[j] += r;
                c1[j] += r;
            }
        }
    }

    /**
     * One online back-propagation step (thesis 2.6) for any input vector {@code x} and target
     * vector {@code t}: output deltas {@code (t - y) f'(z)}, hidden deltas
     * {@code (sum_k delta_k w_k) f'(z)} with the weights before the step, then
     * {@code dW = rate * delta * x} and {@code dBias = rate * delta} for every unit.
     */
    public void trainExample(double[] x, double[] t, double rate) {
        trainExample(x, t, outputBits, rate);
    }

    /**
     * The reference step with the error taken only on the outputs set in {@code errorMask}: the
     * others get delta 0 (see {@link #trainExample(long, int, int, double)}).
     */
    public void trainExample(double[] x, double[] t, int errorMask, double rate) {
        checkRate(rate);
        if (t.length != outputs) {
            throw new IllegalArgumentException("expected " + outputs + " targets, got " + t.length);
        }
        if (errorMask == 0 || (errorMask & ~outputBits) != 0) {
            throw new IllegalArgumentException("error mask must name some of outputs 0.." + (outputs - 1)
                    + ": " + Integer.toHexString(errorMask));
        }
        forward(x, y);
        for (int k = 0; k < outputs; k++) {
            dOut[k] = (errorMask & (1 << k)) == 0 ? 0.0 : outputDelta(t[k], y[k]);
        }
        backward(rate);
        for (int j = 0; j < hidden; j++) {
            hb[j] += rdHid[j];
        }
        for (int i = 0; i < inputs; i++) {
            double xi = x[i];
            double[] c = hcol[i];
            for (int j = 0; j < hidden; j++) {
                c[j] += rdHid[j] * xi;
            }
        }
    }

    private void checkErrorMask(int errorMask, int target) {
        if ((errorMask & ~outputBits) != 0 || (errorMask & (1 << target)) == 0) {
            throw new IllegalArgumentException("error mask " + Integer.toHexString(errorMask)
                    + " must contain target " + target + " and only outputs 0.." + (outputs - 1));
        }
    }

    private static void checkRate(double rate) {
        if (!(rate > 0.0 && rate < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("learning rate must be positive and finite: " + rate);
        }
    }

    // f'(z) = f(z) (1 - f(z)), written in terms of the output y = f(z).
    private static double outputDelta(double t, double y) {
        return (t - y) * (y * (1.0 - y));
    }

    /**
     * From the output deltas in {@code dOut} and the activations in {@code h}: fills
     * {@code rdHid} with rate times the hidden deltas (using the output weights before the step)
     * and then updates the output layer. Shared by both training paths so they stay identical.
     */
    private void backward(double rate) {
        final int n = hidden;
        final int m = outputs;
        final double[] hh = h;
        final double[] d = dOut;
        final double[] rd = rdOut;
        for (int k = 0; k < m; k++) {
            rd[k] = rate * d[k];
            ob[k] += rd[k];
        }
        // One pass over each hidden unit's output weights: read the old weight for delta_in
        // (thesis 2.6 back-propagates through the weights before the step), then write the new.
        for (int j = 0; j < n; j++) {
            double hj = hh[j];
            double[] w = orow[j];
            double deltaIn = 0.0;
            for (int k = 0; k < m; k++) {
                double wk = w[k];
                deltaIn += d[k] * wk;
                w[k] = wk + rd[k] * hj;
            }
            rdHid[j] = rate * (deltaIn * (hj * (1.0 - hj)));
        }
    }
}
