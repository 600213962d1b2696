package qsoccer.nn;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.lang.management.ManagementFactory;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The fast binary paths agree bit for bit with the reference ones, and the network is what it says. */
class NetworkTest {
    private static final int IN = 35;
    private static final int HID = 35;
    private static final int OUT = 28;

    /** A network with weights uniform in [-scale, scale): large scales saturate units. */
    static Network randomNetwork(SplittableRandom rng, int in, int hid, int out, double scale) {
        double[][] hiddenRows = new double[hid][in + 1];
        double[][] outputRows = new double[out][hid + 1];
        for (double[] row : hiddenRows) {
            fill(row, rng, scale);
        }
        for (double[] row : outputRows) {
            fill(row, rng, scale);
        }
        return Network.fromRows(hiddenRows, outputRows);
    }

    private static void fill(double[] row, SplittableRandom rng, double scale) {
        for (int i = 0; i < row.length; i++) {
            row[i] = scale * (2 * rng.nextDouble() - 1);
        }
    }

    /** Random bits, sometimes sparse, sometimes dense, sometimes none or all. */
    static long randomBits(SplittableRandom rng, int n) {
        long mask = n == 64 ? -1L : (1L << n) - 1;
        switch (rng.nextInt(6)) {
            case 0:
                return 0L;
            case 1:
                return mask;
            case 2:
                return rng.nextLong() & rng.nextLong() & mask;
            case 3:
                return (rng.nextLong() | rng.nextLong()) & mask;
            default:
                return rng.nextLong() & mask;
        }
    }

    static double[] vector(long bits, int n) {
        double[] x = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = (bits >>> i & 1) == 1 ? 1.0 : 0.0;
        }
        return x;
    }

    private static void assertBitsEqual(double[] expected, double[] actual, String what) {
        assertEquals(expected.length, actual.length);
        for (int i = 0; i < expected.length; i++) {
            if (Double.doubleToRawLongBits(expected[i]) != Double.doubleToRawLongBits(actual[i])) {
                fail(what + ": index " + i + " differs: " + expected[i] + " vs " + actual[i]);
            }
        }
    }

    @Test
    void sigmoidIsTheLogisticFunctionAndIgnoresTheSignOfZero() {
        assertEquals(0.5, Network.sigmoid(0.0));
        assertEquals(Double.doubleToRawLongBits(Network.sigmoid(0.0)),
                Double.doubleToRawLongBits(Network.sigmoid(-0.0)));
        assertEquals(1 / (1 + Math.exp(-2.0)), Network.sigmoid(2.0));
        assertEquals(1.0, Network.sigmoid(40));
        assertEquals(0.0, Network.sigmoid(-800));
    }

    @Test
    void forwardBinaryIsBitIdenticalToForwardOnTheZeroOneVector() {
        SplittableRandom rng = new SplittableRandom(11);
        double[] ref = new double[OUT];
        double[] fast = new double[OUT];
        double[] viewer = new double[OUT];
        double[] hRef = new double[HID];
        double[] hFast = new double[HID];
        int checked = 0;
        for (double scale : new double[] {0.1, 1.0, 5.0, 50.0}) {
            for (int n = 0; n < 40; n++) {
                Network net = randomNetwork(rng, IN, HID, OUT, scale);
                for (int t = 0; t < 100; t++) {
                    long bits = randomBits(rng, IN);
                    net.forward(vector(bits, IN), ref);
                    net.lastHidden(hRef);
                    net.forwardBinary(bits, fast);
                    net.lastHidden(hFast);
                    net.scores(bits, viewer);
                    assertBitsEqual(ref, fast, "outputs for " + Long.toBinaryString(bits));
                    assertBitsEqual(hRef, hFast, "hidden for " + Long.toBinaryString(bits));
                    assertBitsEqual(ref, viewer, "scores");
                    checked++;
                }
            }
        }
        assertEquals(16_000, checked);
    }

    @Test
    void forwardBinaryAgreesWithForwardEvenWhenZeroSumsMeetNegativeZeros() {
        // A hidden bias of -0.0 read as +0.0, and weights of +-0.0, are the cases where skipping
        // a 0*w term could change the sign of a zero pre-activation; the outputs must not change.
        SplittableRandom rng = new SplittableRandom(12);
        double[][] hiddenRows = new double[4][6];
        for (double[] row : hiddenRows) {
            for (int i = 0; i < row.length; i++) {
                row[i] = rng.nextBoolean() ? -0.0 : 0.0;
            }
        }
        hiddenRows[1][3] = 0.75;
        double[][] outputRows = {{-0.0, 1, -1, 0.5, 0.25}, {0.0, -0.0, 0.0, -0.0, 0.0}};
        Network net = Network.fromRows(hiddenRows, outputRows);
        double[] a = new double[2];
        double[] b = new double[2];
        for (long bits = 0; bits < 32; bits++) {
            net.forward(vector(bits, 5), a);
            net.forwardBinary(bits, b);
            assertBitsEqual(a, b, "bits " + bits);
        }
    }

    /** The argmax of the legal sigmoid outputs, ties to the lowest index, by definition. */
    private static int referenceBest(Network net, long bits, int mask) {
        double[] y = new double[net.outputs()];
        net.forward(vector(bits, net.inputs()), y);
        int best = -1;
        for (int k = 0; k < y.length; k++) {
            if ((mask >>> k & 1) == 1 && (best < 0 || y[k] > y[best])) {
                best = k;
            }
        }
        return best;
    }

    private static int randomMask(SplittableRandom rng, int outputs) {
        int all = outputs == 32 ? -1 : (1 << outputs) - 1;
        int m = rng.nextInt(4) == 0 ? all : rng.nextInt() & all;
        return m == 0 ? 1 << rng.nextInt(outputs) : m;
    }

    @Test
    void bestActionIsTheArgmaxOfTheLegalSigmoidOutputs() {
        SplittableRandom rng = new SplittableRandom(13);
        int checked = 0;
        for (double scale : new double[] {0.1, 1.0, 5.0, 50.0}) {
            for (int n = 0; n < 30; n++) {
                Network net = randomNetwork(rng, IN, HID, OUT, scale);
                for (int t = 0; t < 200; t++) {
                    long bits = randomBits(rng, IN);
                    int mask = randomMask(rng, OUT);
                    assertEquals(referenceBest(net, bits, mask), net.bestAction(bits, mask), "scale " + scale);
                    checked++;
                }
            }
        }
        assertEquals(24_000, checked);
    }

    @Test
    void bestActionBreaksTiesToTheLowestLegalIndex() {
        // Output rows 0, 3 and 5 are identical, so their outputs tie exactly.
        SplittableRandom rng = new SplittableRandom(14);
        double[][] hiddenRows = new double[6][9];
        for (double[] row : hiddenRows) {
            fill(row, rng, 1);
        }
        double[][] outputRows = new double[7][7];
        for (double[] row : outputRows) {
            fill(row, rng, 0.1);
        }
        double[] top = {5, 1, 1, 1, 1, 1, 1};
        outputRows[0] = top.clone();
        outputRows[3] = top.clone();
        outputRows[5] = top.clone();
        Network net = Network.fromRows(hiddenRows, outputRows);
        for (long bits = 0; bits < 256; bits++) {
            assertEquals(0, net.bestAction(bits, 0b1111111));
            assertEquals(3, net.bestAction(bits, 0b1111110));
            assertEquals(5, net.bestAction(bits, 0b0110110 | 0b100000));
            assertEquals(referenceBest(net, bits, 0b1010110), net.bestAction(bits, 0b1010110));
        }
    }

    @Test
    void bestActionFollowsTheSigmoidWhereDifferentPreActivationsRoundToTheSameOutput() {
        // Saturated: biases 40..50 all give sigmoid 1.0, so the lowest legal one wins although its
        // pre-activation is the smallest; very negative: all give 0.0; and pre-activations one ulp
        // apart near 0 and near 20, where the sigmoid may or may not tell them apart.
        double[][] hiddenRows = {{0, 0}};
        double[][][] cases = {
            {{40, 0}, {45, 0}, {50, 0}, {-3, 0}},
            {{-800, 0}, {-750, 0}, {-900, 0}},
            {{Math.nextUp(0.3), 0}, {0.3, 0}, {Math.nextUp(Math.nextUp(0.3)), 0}},
            {{20, 0}, {Math.nextUp(20.0), 0}, {Math.nextDown(20.0), 0}, {20 + 1e-13, 0}},
            {{31, 0}, {33, 0}, {36.5, 0}, {37, 0}},
        };
        for (double[][] outputRows : cases) {
            Network net = Network.fromRows(hiddenRows, outputRows);
            int all = (1 << outputRows.length) - 1;
            for (int mask = 1; mask <= all; mask++) {
                assertEquals(referenceBest(net, 0L, mask), net.bestAction(0L, mask),
                        "outputs " + outputRows.length);
                assertEquals(referenceBest(net, 1L, mask), net.bestAction(1L, mask));
            }
        }
        Network saturated = Network.fromRows(hiddenRows, cases[0]);
        assertEquals(0, saturated.bestAction(0L, 0b1111));
        assertEquals(1, saturated.bestAction(0L, 0b1110));
        assertEquals(0, Network.fromRows(hiddenRows, cases[1]).bestAction(0L, 0b111));
    }

    @Test
    void binaryTrainingStepIsBitIdenticalToTheGeneralStepOnTheOneHotTarget() {
        SplittableRandom rng = new SplittableRandom(15);
        for (double scale : new double[] {0.1, 1.0, 4.0}) {
            for (int n = 0; n < 10; n++) {
                Network fast = randomNetwork(rng, IN, HID, OUT, scale);
                Network general = fast.copy();
                for (int step = 0; step < 300; step++) {
                    long bits = randomBits(rng, IN);
                    int target = rng.nextInt(OUT);
                    double[] t = new double[OUT];
                    t[target] = 1.0;
                    double rate = step % 2 == 0 ? 0.5 : 0.05 + rng.nextDouble();
                    fast.trainExample(bits, target, rate);
                    general.trainExample(vector(bits, IN), t, rate);
                    if (!fast.sameWeights(general)) {
                        fail("weights differ after step " + step + " at scale " + scale);
                    }
                }
                assertFalse(fast.sameWeights(randomNetwork(rng, IN, HID, OUT, scale)));
            }
        }
    }

    @Test
    void maskedTrainingStepIsBitIdenticalToTheGeneralMaskedStepAndLeavesMaskedOutputsAlone() {
        SplittableRandom rng = new SplittableRandom(16);
        for (int n = 0; n < 10; n++) {
            Network fast = randomNetwork(rng, IN, HID, OUT, 1.0);
            Network general = fast.copy();
            for (int step = 0; step < 300; step++) {
                long bits = randomBits(rng, IN);
                int target = rng.nextInt(OUT);
                int mask = (rng.nextInt() & ((1 << OUT) - 1)) | 1 << target;
                double[] t = new double[OUT];
                t[target] = 1.0;
                Network before = fast.copy();
                fast.trainExample(bits, target, mask, 0.7);
                general.trainExample(vector(bits, IN), t, mask, 0.7);
                if (!fast.sameWeights(general)) {
                    fail("weights differ after step " + step);
                }
                for (int k = 0; k < OUT; k++) {
                    if ((mask & 1 << k) == 0) {
                        assertEquals(before.outputBias(k), fast.outputBias(k));
                        for (int j = 0; j < HID; j++) {
                            assertEquals(before.outputWeight(k, j), fast.outputWeight(k, j));
                        }
                    }
                }
            }
        }
    }

    @Test
    void aFullMaskIsThePlainStep() {
        SplittableRandom rng = new SplittableRandom(17);
        Network a = randomNetwork(rng, IN, HID, OUT, 1.0);
        Network b = a.copy();
        for (int step = 0; step < 100; step++) {
            long bits = randomBits(rng, IN);
            int target = rng.nextInt(OUT);
            a.trainExample(bits, target, 0.5);
            b.trainExample(bits, target, (1 << OUT) - 1, 0.5);
        }
        assertTrue(a.sameWeights(b));
    }

    @Test
    void aMaskWithoutItsTargetIsRefused() {
        Network net = randomNetwork(new SplittableRandom(18), IN, HID, OUT, 1.0);
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(1L, 3, 0b0111, 0.5));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(1L, 3, 1 << 3 | 1 << OUT, 0.5));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(new double[IN], new double[OUT], 0, 0.5));
    }

    /** E = 1/2 sum (t - y)^2 of the network given as rows, at input x. */
    private static double loss(double[][] hiddenRows, double[][] outputRows, double[] x, double[] t) {
        Network net = Network.fromRows(hiddenRows, outputRows);
        double[] y = new double[t.length];
        net.forward(x, y);
        double e = 0;
        for (int k = 0; k < t.length; k++) {
            e += 0.5 * (t[k] - y[k]) * (t[k] - y[k]);
        }
        return e;
    }

    @Test
    void backPropagationFollowsTheGradientOfTheSquaredError() {
        SplittableRandom rng = new SplittableRandom(16);
        int in = 6;
        int hid = 5;
        int out = 4;
        double rate = 0.5;
        int compared = 0;
        for (int trial = 0; trial < 8; trial++) {
            Network net = randomNetwork(rng, in, hid, out, 1.5);
            double[] x = new double[in];
            for (int i = 0; i < in; i++) {
                x[i] = trial % 2 == 0 ? rng.nextInt(2) : 2 * rng.nextDouble() - 1;
            }
            double[] t = new double[out];
            for (int k = 0; k < out; k++) {
                t[k] = rng.nextDouble();
            }
            double[][] hiddenBefore = net.hiddenRows();
            double[][] outputBefore = net.outputRows();
            Network stepped = net.copy();
            stepped.trainExample(x, t, rate);
            double[][] hiddenAfter = stepped.hiddenRows();
            double[][] outputAfter = stepped.outputRows();
            // Both layers, every weight and bias: dE/dw = -dW / rate against a central difference.
            for (int layer = 0; layer < 2; layer++) {
                double[][] before = layer == 0 ? hiddenBefore : outputBefore;
                double[][] after = layer == 0 ? hiddenAfter : outputAfter;
                for (int u = 0; u < before.length; u++) {
                    for (int w = 0; w < before[u].length; w++) {
                        double analytic = -(after[u][w] - before[u][w]) / rate;
                        double h = 1e-6;
                        double[][] hr = deepCopy(hiddenBefore);
                        double[][] or = deepCopy(outputBefore);
                        double[][] target = layer == 0 ? hr : or;
                        double w0 = target[u][w];
                        target[u][w] = w0 + h;
                        double plus = loss(hr, or, x, t);
                        target[u][w] = w0 - h;
                        double minus = loss(hr, or, x, t);
                        double numeric = (plus - minus) / (2 * h);
                        if (layer == 0 && w > 0 && x[w - 1] == 0.0) {
                            assertEquals(0.0, analytic, 0.0, "no update for a zero input");
                            assertEquals(0.0, numeric, 1e-15);
                            continue;
                        }
                        double scale = Math.max(Math.abs(analytic) + Math.abs(numeric), 1e-7);
                        double rel = Math.abs(analytic - numeric) / scale;
                        assertTrue(rel < 1e-5, "layer " + layer + " unit " + u + " weight " + w + ": analytic "
                                + analytic + " numeric " + numeric + " relative error " + rel);
                        compared++;
                    }
                }
            }
        }
        assertTrue(compared > 150, "compared " + compared);
    }

    private static double[][] deepCopy(double[][] a) {
        double[][] c = new double[a.length][];
        for (int i = 0; i < a.length; i++) {
            c[i] = a[i].clone();
        }
        return c;
    }

    @Test
    void trainingMovesTheTargetOutputUpAndTheOthersDown() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(17));
        long bits = 0b1011_0000_0000_1111_0000_0000_0000_0101_1L;
        double[] before = new double[OUT];
        double[] after = new double[OUT];
        net.forwardBinary(bits, before);
        net.trainExample(bits, 7, 0.5);
        net.forwardBinary(bits, after);
        for (int k = 0; k < OUT; k++) {
            if (k == 7) {
                assertTrue(after[k] > before[k]);
            } else {
                assertTrue(after[k] < before[k], "output " + k);
            }
        }
    }

    @Test
    void initialWeightsAreSmallSeededAndNeverNegativeZero() {
        Network a = new Network(IN, HID, OUT, new SplittableRandom(18));
        Network b = new Network(IN, HID, OUT, new SplittableRandom(18));
        Network c = new Network(IN, HID, OUT, new SplittableRandom(19));
        assertTrue(a.sameWeights(b));
        assertFalse(a.sameWeights(c));
        double limitHidden = 0.5 / Math.sqrt(IN + 1);
        double limitOutput = 0.5 / Math.sqrt(HID + 1);
        for (double[] row : a.hiddenRows()) {
            for (double w : row) {
                assertTrue(Math.abs(w) <= limitHidden && Double.doubleToRawLongBits(w) != Long.MIN_VALUE);
            }
        }
        for (double[] row : a.outputRows()) {
            for (double w : row) {
                assertTrue(Math.abs(w) <= limitOutput && Double.doubleToRawLongBits(w) != Long.MIN_VALUE);
            }
        }
    }

    @Test
    void rowsAccessorsCopiesAndShapeAgree() {
        SplittableRandom rng = new SplittableRandom(20);
        Network net = randomNetwork(rng, 7, 3, 5, 1);
        assertEquals(7, net.inputs());
        assertEquals(3, net.hidden());
        assertEquals(5, net.outputs());
        assertEquals("7-3-5", net.shape());
        double[][] hr = net.hiddenRows();
        double[][] or = net.outputRows();
        assertEquals(hr[2][0], net.hiddenBias(2));
        assertEquals(hr[2][5], net.hiddenWeight(2, 4));
        assertEquals(or[4][0], net.outputBias(4));
        assertEquals(or[4][3], net.outputWeight(4, 2));
        Network again = Network.fromRows(hr, or);
        assertTrue(again.sameWeights(net));
        Network copy = net.copy();
        assertTrue(copy.sameWeights(net));
        copy.trainExample(0b101L, 1, 0.5);
        assertFalse(copy.sameWeights(net));
        assertArrayEquals(hr[0], net.hiddenRows()[0], "training a copy leaves the original alone");
        net.copyWeightsFrom(copy);
        assertTrue(net.sameWeights(copy));
        hr[0][0] = -0.0;
        assertEquals(0L, Double.doubleToRawLongBits(Network.fromRows(hr, or).hiddenBias(0)),
                "-0.0 stored as +0.0");
        assertThrows(IllegalArgumentException.class, () -> net.copyWeightsFrom(randomNetwork(rng, 7, 4, 5, 1)));
    }

    @Test
    void badArgumentsAreRefused() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(21));
        double[] out = new double[OUT];
        assertThrows(IllegalArgumentException.class, () -> net.forwardBinary(1L << IN, out));
        assertThrows(IllegalArgumentException.class, () -> net.forwardBinary(0L, new double[OUT - 1]));
        assertThrows(IllegalArgumentException.class, () -> net.forward(new double[IN - 1], out));
        assertThrows(IllegalArgumentException.class, () -> net.bestAction(0L, 0));
        assertThrows(IllegalArgumentException.class, () -> net.bestAction(0L, 1 << OUT));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(0L, OUT, 0.5));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(0L, -1, 0.5));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(0L, 0, 0.0));
        assertThrows(IllegalArgumentException.class, () -> net.trainExample(0L, 0, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new Network(65, 3, 3, new SplittableRandom(1)));
        assertThrows(IllegalArgumentException.class, () -> new Network(3, 3, 33, new SplittableRandom(1)));
        assertThrows(IllegalArgumentException.class,
                () -> Network.fromRows(new double[][] {{0, Double.NaN}}, new double[][] {{0, 1}}));
        assertThrows(IllegalArgumentException.class,
                () -> Network.fromRows(new double[][] {{0, 1}}, new double[][] {{0, 1, 2}}));
        // A network of 64 inputs and 32 outputs uses every bit of the long and of the int.
        Network wide = randomNetwork(new SplittableRandom(22), 64, 4, 32, 1);
        double[] y = new double[32];
        wide.forwardBinary(-1L, y);
        assertNotEquals(-1, wide.bestAction(-1L, -1));
        assertEquals(referenceBest(wide, -1L, -1), wide.bestAction(-1L, -1));
        assertEquals(referenceBest(wide, Long.MIN_VALUE, Integer.MIN_VALUE),
                wide.bestAction(Long.MIN_VALUE, Integer.MIN_VALUE));
    }

    @Test
    void forwardPassesAndTrainingStepsAllocateNothing() {
        assumeTrue(ManagementFactory.getThreadMXBean() instanceof com.sun.management.ThreadMXBean);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        assumeTrue(mx.isThreadAllocatedMemorySupported() && mx.isThreadAllocatedMemoryEnabled());
        Network net = new Network(IN, HID, OUT, new SplittableRandom(23));
        SplittableRandom rng = new SplittableRandom(24);
        long[] bits = new long[256];
        for (int i = 0; i < bits.length; i++) {
            bits[i] = randomBits(rng, IN);
        }
        double[] out = new double[OUT];
        double[] x = vector(bits[3], IN);
        double[] t = new double[OUT];
        t[5] = 1;
        long sum = 0;
        long thread = Thread.currentThread().getId();
        long before = mx.getThreadAllocatedBytes(thread);
        for (int i = 0; i < 20_000; i++) {
            long b = bits[i & 255];
            sum += net.bestAction(b, ((int) b | 1) & ((1 << OUT) - 1));
            net.forwardBinary(b, out);
            net.trainExample(b, i % OUT, 0.5);
            if (i % 100 == 0) {
                net.forward(x, out);
                net.trainExample(x, t, 0.5);
            }
        }
        long allocated = mx.getThreadAllocatedBytes(thread) - before;
        // Reading the counter itself may allocate a little; 60,000 calls allocating even 16 bytes
        // each would be almost a megabyte.
        assertTrue(allocated < 16_384, "allocated " + allocated + " bytes (" + sum + ")");
    }
}
