package qsoccer.nn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The trainer learns, stops on its stated rule, keeps the best epoch and is deterministic. */
class TrainerTest {
    private static final int IN = 35;
    private static final int HID = 35;
    private static final int OUT = 28;
    private static final long ALL_INPUTS = (1L << IN) - 1;

    /** {@code n} distinct random 35-bit vectors. */
    static long[] distinctInputs(SplittableRandom rng, int n) {
        Set<Long> seen = new HashSet<>();
        long[] inputs = new long[n];
        for (int e = 0; e < n; ) {
            long bits = rng.nextLong() & ALL_INPUTS;
            if (seen.add(bits)) {
                inputs[e++] = bits;
            }
        }
        return inputs;
    }

    @Test
    void learnsFortyRandomVectorsMappedToRandomClassesCompletely() {
        SplittableRandom data = new SplittableRandom(31);
        long[] inputs = distinctInputs(data, 40);
        int[] targets = new int[40];
        for (int e = 0; e < 40; e++) {
            targets[e] = data.nextInt(OUT);
        }
        Network net = new Network(IN, HID, OUT, new SplittableRandom(32));
        Evaluation before = Trainer.evaluate(net, inputs, targets, null);
        TrainingReport r = Trainer.defaults().train(net, inputs, targets, null, new SplittableRandom(33));
        assertEquals(1.0, r.agreement(), "report " + r);
        assertTrue(r.mae() < 0.15, "report " + r);
        assertFalse(r.stoppedByCap(), "report " + r);
        assertEquals(40L * r.epochs(), r.examplesSeen());
        assertTrue(before.agreement() < 0.2, "untrained " + before);
        Evaluation after = Trainer.evaluate(net, inputs, targets, null);
        assertEquals(r.mae(), after.mae(), "report describes the weights kept");
        assertEquals(r.agreement(), after.agreement());
        for (int e = 0; e < 40; e++) {
            assertEquals(targets[e], net.bestAction(inputs[e], (1 << OUT) - 1));
        }
    }

    @Test
    void learnsAStructuredRuleWithLegalMasksAndGeneralisesToUnseenVectors() {
        // Target: the lowest output k whose input bit k is set and which is legal; each legal
        // mask excludes one random output (the network does not see the masks). Trained on 600
        // vectors, tested on 200 others.
        SplittableRandom data = new SplittableRandom(34);
        long[] all = distinctInputs(data, 800);
        int[] masks = new int[800];
        int[] targets = new int[800];
        for (int e = 0; e < 800; e++) {
            long bits = all[e] | 1L << 27; // output 28 is always legal and a candidate
            all[e] = bits;
            int mask = ~(1 << data.nextInt(OUT - 1)) & ((1 << OUT) - 1);
            int candidates = (int) (bits & ((1L << OUT) - 1)) & mask;
            targets[e] = Integer.numberOfTrailingZeros(candidates);
            masks[e] = mask | 1 << targets[e];
        }
        long[] train = Arrays.copyOf(all, 600);
        Network net = new Network(IN, HID, OUT, new SplittableRandom(35));
        TrainingReport r = Trainer.defaults().train(net, train, Arrays.copyOf(targets, 600),
                Arrays.copyOf(masks, 600), new SplittableRandom(36));
        assertTrue(r.agreement() > 0.9, "report " + r);
        assertTrue(r.mae() < 0.15, "report " + r);
        Evaluation unseen = Trainer.evaluate(net, Arrays.copyOfRange(all, 600, 800),
                Arrays.copyOfRange(targets, 600, 800), Arrays.copyOfRange(masks, 600, 800));
        assertTrue(unseen.agreement() > 0.6, "unseen " + unseen);
    }

    @Test
    void sameSeedAndDataGiveIdenticalWeightsAndReports() {
        SplittableRandom data = new SplittableRandom(37);
        long[] inputs = distinctInputs(data, 300);
        int[] targets = new int[300];
        for (int e = 0; e < 300; e++) {
            targets[e] = Long.bitCount(inputs[e]) % OUT;
        }
        Trainer trainer = Trainer.defaults().withMaxEpochs(15);
        Network a = new Network(IN, HID, OUT, new SplittableRandom(38));
        Network b = new Network(IN, HID, OUT, new SplittableRandom(38));
        Network c = new Network(IN, HID, OUT, new SplittableRandom(38));
        TrainingReport ra = trainer.train(a, inputs, targets, null, new SplittableRandom(39));
        TrainingReport rb = trainer.train(b, inputs, targets, null, new SplittableRandom(39));
        TrainingReport rc = trainer.train(c, inputs, targets, null, new SplittableRandom(40));
        assertTrue(a.sameWeights(b));
        assertEquals(ra, rb);
        assertFalse(a.sameWeights(c), "another shuffle seed gives other weights");
    }

    @Test
    void keepsTheBestAgreementEpochAndReportsIt() {
        SplittableRandom data = new SplittableRandom(41);
        long[] inputs = distinctInputs(data, 200);
        int[] targets = new int[200];
        for (int e = 0; e < 200; e++) {
            targets[e] = data.nextInt(OUT);
        }
        List<double[]> epochs = new ArrayList<>();
        Network net = new Network(IN, HID, OUT, new SplittableRandom(42));
        // A large rate makes agreement jumpy, so the best epoch is often not the last.
        Trainer trainer = new Trainer(4.0, 0.15, 0, 3, 0, 0.005, 40);
        TrainingReport r = trainer.train(net, inputs, targets, null, new SplittableRandom(43),
                (epoch, mae, agreement) -> epochs.add(new double[] {epoch, mae, agreement}));
        assertEquals(r.epochs(), epochs.size());
        double best = epochs.stream().mapToDouble(e -> e[2]).max().orElseThrow();
        assertTrue(epochs.get(epochs.size() - 1)[2] < best, "this run's last epoch is not its best");
        assertEquals(best, r.agreement());
        double bestMae = epochs.stream().filter(e -> e[2] == best).mapToDouble(e -> e[1]).min().orElseThrow();
        assertEquals(bestMae, r.mae());
        Evaluation kept = Trainer.evaluate(net, inputs, targets, null);
        assertEquals(r.agreement(), kept.agreement());
        assertEquals(r.mae(), kept.mae());
        for (int i = 0; i < epochs.size(); i++) {
            assertEquals(i + 1, (int) epochs.get(i)[0]);
        }
    }

    @Test
    void stopsOnThePlateauRuleWhenInconsistentDataCapsAgreement() {
        // Every vector appears twice, with two different targets: at most half can agree.
        SplittableRandom data = new SplittableRandom(44);
        long[] distinct = distinctInputs(data, 1000);
        long[] inputs = new long[2000];
        int[] targets = new int[2000];
        for (int e = 0; e < 1000; e++) {
            int rule = Math.min(OUT - 1, Long.numberOfTrailingZeros(distinct[e]));
            inputs[2 * e] = distinct[e];
            inputs[2 * e + 1] = distinct[e];
            targets[2 * e] = rule;
            targets[2 * e + 1] = (rule + 1) % OUT;
        }
        List<double[]> epochs = new ArrayList<>();
        Network net = new Network(IN, HID, OUT, new SplittableRandom(45));
        Trainer trainer = Trainer.defaults();
        TrainingReport r = trainer.train(net, inputs, targets, null, new SplittableRandom(46),
                (epoch, mae, agreement) -> epochs.add(new double[] {epoch, mae, agreement}));
        assertFalse(r.stoppedByCap(), "report " + r);
        assertTrue(r.agreement() <= 0.5, "report " + r);
        assertTrue(r.agreement() >= 0.4, "report " + r);
        // The rule: MAE below 0.15, at least 20 epochs, and the best agreement gained at most
        // 0.5 points over the last 5 epochs (10,000 steps are 5 epochs of 2,000 examples).
        assertEquals(5, trainer.window(2000));
        int last = epochs.size();
        assertTrue(last >= 20, "stopped at " + last);
        assertTrue(epochs.get(last - 1)[1] < 0.15);
        assertTrue(gain(epochs, last, 5) <= 0.005, "stopped at epoch " + last);
        for (int e = 20; e < last; e++) {
            assertTrue(gain(epochs, e, 5) > 0.005 || epochs.get(e - 1)[1] >= 0.15, "should have stopped at " + e);
        }
    }

    /** The gain of the best agreement so far from epoch {@code e - w} to epoch {@code e}. */
    private static double gain(List<double[]> epochs, int e, int w) {
        double now = 0;
        double before = 0;
        for (int i = 0; i < e; i++) {
            now = Math.max(now, epochs.get(i)[2]);
            if (i < e - w) {
                before = Math.max(before, epochs.get(i)[2]);
            }
        }
        return now - before;
    }

    @Test
    void smallSetsAreNotStoppedDuringTheInitialPlateau() {
        // 40 examples: 10,000 steps are 250 epochs, so only 100 % agreement or the cap can stop it.
        assertEquals(250, Trainer.defaults().window(40));
        assertEquals(5, Trainer.defaults().window(100_000));
        assertEquals(5, Trainer.defaults().window(0));
    }

    @Test
    void stopsAtTheEpochCapWhenTheRuleIsNotMet() {
        SplittableRandom data = new SplittableRandom(47);
        long[] inputs = distinctInputs(data, 500);
        int[] targets = new int[500];
        for (int e = 0; e < 500; e++) {
            targets[e] = data.nextInt(OUT);
        }
        Network net = new Network(IN, HID, OUT, new SplittableRandom(48));
        TrainingReport r = Trainer.defaults().withMaxEpochs(3)
                .train(net, inputs, targets, null, new SplittableRandom(49));
        assertTrue(r.stoppedByCap());
        assertEquals(3, r.epochs());
        assertEquals(1500L, r.examplesSeen());
    }

    @Test
    void emptyTrainingSetLeavesTheNetworkAlone() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(50));
        Network before = net.copy();
        TrainingReport r = Trainer.defaults().train(net, new long[0], new int[0], null, new SplittableRandom(51));
        assertEquals(0, r.epochs());
        assertTrue(Double.isNaN(r.mae()) && Double.isNaN(r.agreement()));
        assertTrue(net.sameWeights(before));
        assertTrue(Double.isNaN(Trainer.evaluate(net, new long[0], new int[0], new int[0]).mae()));
    }

    @Test
    void badDataIsRefusedBeforeAnyTraining() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(52));
        Network before = net.copy();
        Trainer t = Trainer.defaults();
        SplittableRandom rng = new SplittableRandom(53);
        assertThrows(IllegalArgumentException.class,
                () -> t.train(net, new long[] {1, 2}, new int[] {1}, null, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.train(net, new long[] {1, 2}, new int[] {1, OUT}, null, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.train(net, new long[] {1, 1L << IN}, new int[] {1, 2}, null, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.train(net, new long[] {1, 2}, new int[] {1, 2}, new int[] {0b10, 0b10}, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.train(net, new long[] {1}, new int[] {1}, new int[] {0b10 | 1 << OUT}, rng));
        assertTrue(net.sameWeights(before));
        assertThrows(IllegalArgumentException.class, () -> new Trainer(0, 0.15, 20, 5, 10_000, 0.005, 200));
        assertThrows(IllegalArgumentException.class, () -> new Trainer(1, 0.15, 20, 0, 10_000, 0.005, 200));
        assertThrows(IllegalArgumentException.class, () -> new Trainer(1, 0.15, 20, 5, 10_000, 0.005, 0));
        assertThrows(IllegalArgumentException.class, () -> new Trainer(1, 0.15, -1, 5, 10_000, 0.005, 200));
        assertEquals(new Trainer(1.0, 0.15, 20, 5, 10_000, 0.005, 200), Trainer.defaults());
    }

    @Test
    void drawnFindsTheExampleWhoseCumulativeRangeHoldsTheDraw() {
        long[] cumulative = {2, 2, 5, 6};
        int[] expected = {0, 0, 2, 2, 2, 3};
        WeightedDraw draw = new WeightedDraw(cumulative);
        for (long x = 0; x < 6; x++) {
            assertEquals(expected[(int) x], WeightedDraw.firstAbove(cumulative, x, 0, cumulative.length - 1), "x = " + x);
            assertEquals(expected[(int) x], draw.index(x), "x = " + x);
        }
    }

    @Test
    void sampledTrainingLearnsTheWeightedExamplesAndNeverTrainsOnWeightZero() {
        SplittableRandom data = new SplittableRandom(61);
        long[] inputs = distinctInputs(data, 30);
        int[] targets = new int[30];
        int[] weights = new int[30];
        for (int e = 0; e < 30; e++) {
            targets[e] = data.nextInt(OUT);
            // The first ten are met often, the next ten once, the last ten never.
            weights[e] = e < 10 ? 50 : e < 20 ? 1 : 0;
        }
        Network net = new Network(IN, HID, OUT, new SplittableRandom(62));
        Network untouched = net.copy();
        Trainer.defaults().trainSampled(net, inputs, targets, null, weights, 20_000, new SplittableRandom(63));
        for (int e = 0; e < 10; e++) {
            assertEquals(targets[e], net.bestAction(inputs[e], (1 << OUT) - 1), "frequent example " + e);
        }
        // Weight-0 examples are never drawn: training on the twenty others alone gives the same weights.
        Network same = untouched.copy();
        Trainer.defaults().trainSampled(same, Arrays.copyOf(inputs, 20), Arrays.copyOf(targets, 20), null,
                Arrays.copyOf(weights, 20), 20_000, new SplittableRandom(63));
        assertTrue(net.sameWeights(same));
    }

    @Test
    void sampledTrainingRepeatsForTheSameSeedAndTakesTheErrorOnLegalOutputsOnly() {
        SplittableRandom data = new SplittableRandom(64);
        long[] inputs = distinctInputs(data, 50);
        int[] targets = new int[50];
        int[] masks = new int[50];
        int[] weights = new int[50];
        for (int e = 0; e < 50; e++) {
            targets[e] = data.nextInt(14);
            masks[e] = (1 << 14) - 1;
            weights[e] = 1 + data.nextInt(5);
        }
        Network a = new Network(IN, HID, OUT, new SplittableRandom(65));
        Network b = a.copy();
        Network before = a.copy();
        Trainer.defaults().trainSampled(a, inputs, targets, masks, weights, 3_000, new SplittableRandom(66));
        Trainer.defaults().trainSampled(b, inputs, targets, masks, weights, 3_000, new SplittableRandom(66));
        assertTrue(a.sameWeights(b));
        for (int k = 14; k < OUT; k++) {
            assertEquals(before.outputBias(k), a.outputBias(k), "output " + k + " is never legal");
        }
    }

    @Test
    void withMasksTheErrorCountsTheLegalOutputsOnly() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(67));
        long[] inputs = {5L, 9L};
        int[] targets = {0, 1};
        int[] masks = {0b11, 0b11};
        double[] out = new double[OUT];
        double sum = 0;
        for (int e = 0; e < 2; e++) {
            net.forwardBinary(inputs[e], out);
            sum += e == 0 ? (1 - out[0]) + out[1] : out[0] + (1 - out[1]);
        }
        assertEquals(sum / 4, Trainer.evaluate(net, inputs, targets, masks).mae(), 1e-15);
    }

    @Test
    void sampledTrainingRefusesBadWeights() {
        Network net = new Network(IN, HID, OUT, new SplittableRandom(68));
        Trainer t = Trainer.defaults();
        SplittableRandom rng = new SplittableRandom(69);
        assertThrows(IllegalArgumentException.class,
                () -> t.trainSampled(net, new long[] {1, 2}, new int[] {1, 2}, null, new int[] {1}, 10, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.trainSampled(net, new long[] {1, 2}, new int[] {1, 2}, null, new int[] {0, 0}, 10, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.trainSampled(net, new long[] {1, 2}, new int[] {1, 2}, null, new int[] {1, -1}, 10, rng));
        assertThrows(IllegalArgumentException.class,
                () -> t.trainSampled(net, new long[] {1}, new int[] {1}, null, new int[] {1}, -1, rng));
    }
}
