package qsoccer.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.function.LongSupplier;

import qsoccer.action.Action;
import qsoccer.experiment.ExperimentConfig;
import qsoccer.experiment.ExperimentRunner;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.TrainingRun;
import qsoccer.learn.Variant;
import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.nn.Network;
import qsoccer.perception.Inputs;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.replay.Recorder;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Seeds;
import qsoccer.sim.Simulation;

/**
 * The throughput figures of {@code bench}: each one warmed up, then measured several times in
 * this process, and reported as the median.
 */
public final class Benchmarks {
    /** Receives each figure as it is measured. */
    @FunctionalInterface
    public interface Sink {
        void figure(String key, String value);
    }

    /** Matches played through {@code serve} to warm it up before its figure is measured: at least ... */
    static final int SERVE_WARM_UP_MIN = 8;
    /** ... and at most. */
    static final int SERVE_WARM_UP_MAX = 20;
    /** Warm-up matches where the system does not tell the server's CPU time. */
    static final int SERVE_WARM_UP_BLIND = 12;

    private final int repeats;
    private final Sink sink;

    public Benchmarks(int repeats, Sink sink) {
        this.repeats = Math.max(1, repeats);
        this.sink = sink;
    }

    /** Median of {@code repeats} measurements, after one warm-up. */
    private double median(java.util.function.DoubleSupplier m) {
        m.getAsDouble();
        double[] v = new double[repeats];
        for (int i = 0; i < repeats; i++) {
            v[i] = m.getAsDouble();
        }
        Arrays.sort(v);
        return v[repeats / 2];
    }

    /** What one {@code System.nanoTime()} pair around nothing costs, in ns: the median of several rounds. */
    private static double clockPairNanos() {
        double[] rounds = new double[9];
        for (int r = 0; r < rounds.length; r++) {
            int n = 1_000_000;
            long total = 0;
            for (int i = 0; i < n; i++) {
                long t0 = System.nanoTime();
                total += System.nanoTime() - t0;
            }
            rounds[r] = (double) total / n;
        }
        Arrays.sort(rounds);
        return rounds[rounds.length / 2];
    }

    /** A trained network team, for the network-policy figures. */
    private static LearningTeam networkTeam() {
        LearningTeam t = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 1);
        for (int m = 0; m < 3; m++) {
            TrainingRun.trainOne(t, TeamSheet.defaultAway(), Seeds.derive(1, 99, m), 3);
        }
        return t;
    }

    private static Policy[] both(Policy[] home, Policy[] away) {
        Policy[] all = new Policy[Match.PLAYERS];
        System.arraycopy(home, 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(away, 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        return all;
    }

    static Policy[] side(String word) {
        return Lineups.side(word, TeamSheet.defaultHome());
    }

    /** Runs every figure. */
    public void run(Path scratch) {
        sink.figure("cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
        sink.figure("jvm", System.getProperty("java.vm.name") + " " + System.getProperty("java.version"));
        LearningTeam nets = networkTeam();
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        double minutes = 10;
        double rtNet = median(() -> {
            Simulation s = new Simulation(home, away, minutes, 7, both(nets.policies(0, false), nets.policies(0, false)));
            long t0 = System.nanoTime();
            s.run();
            return minutes * 60 / ((System.nanoTime() - t0) / 1e9);
        });
        sink.figure("sim_realtime_factor_1thread", String.format(java.util.Locale.ROOT, "%.0f", rtNet));
        double rtRandom = median(() -> {
            Simulation s = new Simulation(home, away, minutes, 7, both(side("random"), side("random")));
            long t0 = System.nanoTime();
            s.run();
            return minutes * 60 / ((System.nanoTime() - t0) / 1e9);
        });
        sink.figure("sim_realtime_factor_random_1thread", String.format(java.util.Locale.ROOT, "%.0f", rtRandom));
        // Decisions as they come in a whole match of network players, each clocked, less what the
        // two clock reads cost: repeating the decisions of one frozen moment instead would let
        // the policy's cache and the branch predictor answer most of the work.
        double clockPair = clockPairNanos();
        double decisions = median(() -> {
            Simulation s = new Simulation(home, away, minutes, 7, both(nets.policies(0, false), nets.policies(0, false)));
            s.timeDecisions();
            s.run();
            double n = s.decisionCount();
            return n / ((s.decisionNanos() - n * clockPair) / 1e9);
        });
        sink.figure("decisions_per_s_1thread", String.format(java.util.Locale.ROOT, "%.0f", decisions));
        sink.figure("serve_decisions_per_s_10_controlled", String.format(java.util.Locale.ROOT, "%.0f", serveDecisions(minutes)));
        Network net = new Network(Inputs.COUNT, LearningTeam.HIDDEN, Action.COUNT, new SplittableRandom(3));
        long[] bits = new long[4096];
        SplittableRandom r = new SplittableRandom(4);
        for (int i = 0; i < bits.length; i++) {
            bits[i] = r.nextLong() & ((1L << Inputs.COUNT) - 1);
        }
        double forward = median(() -> {
            int n = 2_000_000;
            long sink2 = 0;
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                long b = bits[i & 4095];
                sink2 += net.bestAction(b, Action.legalMask((b & 4) != 0));
            }
            double s = (System.nanoTime() - t0) / 1e9;
            return sink2 == Long.MIN_VALUE ? 0 : n / s;
        });
        sink.figure("network_forward_per_s", String.format(java.util.Locale.ROOT, "%.0f", forward));
        double train = median(() -> {
            int n = 500_000;
            long t0 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                long b = bits[i & 4095];
                net.trainExample(b, (int) (b % 28), 0.5);
            }
            return n / ((System.nanoTime() - t0) / 1e9);
        });
        sink.figure("network_train_examples_per_s", String.format(java.util.Locale.ROOT, "%.0f", train));
        // Matches in parallel as `evaluate --threads 2` plays them (an experiment runs its jobs
        // in parallel instead), on as many as a default experiment's evaluation block: with
        // only a few, the last match running alone on one thread weighs more than in real use.
        int matches = ExperimentConfig.defaults().evalMatches();
        LongSupplier one = () -> {
            long t0 = System.nanoTime();
            MatchSeries.play(home, i -> side("rule"), away, i -> side("rule"), matches, i -> Seeds.derive(5, i), minutes, 1);
            return System.nanoTime() - t0;
        };
        LongSupplier two = () -> {
            long t0 = System.nanoTime();
            MatchSeries.play(home, i -> side("rule"), away, i -> side("rule"), matches, i -> Seeds.derive(5, i), minutes, 2);
            return System.nanoTime() - t0;
        };
        // One thread and two timed back to back and the ratio taken per pair: this host's speed
        // drifts by tens of percent within a minute, and a pair sees the same drift. Which goes
        // first alternates, so that a steady drift does not favour either.
        one.getAsLong();
        two.getAsLong();
        double[] ratio = new double[repeats];
        double[] perSecond = new double[repeats];
        for (int i = 0; i < repeats; i++) {
            long t1;
            long t2;
            if (i % 2 == 0) {
                t1 = one.getAsLong();
                t2 = two.getAsLong();
            } else {
                t2 = two.getAsLong();
                t1 = one.getAsLong();
            }
            ratio[i] = (double) t1 / t2;
            perSecond[i] = matches / (t2 / 1e9);
        }
        Arrays.sort(ratio);
        Arrays.sort(perSecond);
        sink.figure("matches_per_s_10min_2threads", String.format(java.util.Locale.ROOT, "%.2f", perSecond[repeats / 2]));
        sink.figure("experiment_speedup_2threads", String.format(java.util.Locale.ROOT, "%.2f", ratio[repeats / 2]));
        Map<String, String> extra = new LinkedHashMap<>();
        extra.put("replay_write_mb_per_90min", String.format(java.util.Locale.ROOT, "%.2f", replayMb(scratch, home, away)));
        extra.put("heap_mb_experiment_quick", String.format(java.util.Locale.ROOT, "%.0f", quickHeap(scratch)));
        for (Map.Entry<String, String> e : extra.entrySet()) {
            sink.figure(e.getKey(), e.getValue());
        }
    }

    /**
     * Decisions per second through {@code serve}'s pipes: the command in a JVM of its own (one
     * thread), a client in this one choosing at random for all ten home outfielders against the
     * rule team, every answer parsed as JSON and every request written as a user's program
     * would; a whole match per measurement, the same seed each time, once the new JVM is warm
     * (see {@link #warmUp}).
     */
    double serveDecisions(double minutes) {
        try (ServeClient client = new ServeClient()) {
            warmUp(client, minutes);
            return median(() -> {
                long t0 = System.nanoTime();
                long n = client.playMatch(7, minutes);
                return n / ((System.nanoTime() - t0) / 1e9);
            });
        }
    }

    /**
     * Plays matches through a new {@code serve} until its JVM has compiled what it runs: at
     * least {@link #SERVE_WARM_UP_MIN} matches, then until the process's CPU time per match
     * (compiler threads included) has twice in a row not fallen a tenth below the best before
     * it, at most {@link #SERVE_WARM_UP_MAX} matches. Measured on a busy 2-core machine, the
     * first eight or so 10-minute matches cost the server two to twelve times the CPU of the
     * later ones (0.2 s), as the compiler, starved of a core, caught up; a warm-up of one or five
     * matches measured the compiler.
     */
    private static void warmUp(ServeClient client, double minutes) {
        long before = client.serverCpuNanos();
        long best = Long.MAX_VALUE;
        int flat = 0;
        for (int i = 1; i <= SERVE_WARM_UP_MAX; i++) {
            client.playMatch(7, minutes);
            long now = client.serverCpuNanos();
            if (now < 0) {
                // No CPU time to watch: as long a warm-up as the slowest measured one needed.
                if (i >= SERVE_WARM_UP_BLIND) {
                    return;
                }
                continue;
            }
            long cost = now - before;
            before = now;
            flat = cost > 0.9 * best ? flat + 1 : 0;
            best = Math.min(best, cost);
            if (i >= SERVE_WARM_UP_MIN && flat >= 2) {
                return;
            }
        }
    }

    /** Size in MB (10^6 bytes) of the replay file of a 90-minute rule-against-rule match. */
    static double replayMb(Path scratch, TeamSheet home, TeamSheet away) {
        Simulation sim = new Simulation(home, away, 90, 1, both(Lineups.side("rule", home), Lineups.side("rule", away)));
        Recorder recorder = Recorder.attach(sim, 1);
        sim.run();
        try {
            Path file = Files.createTempFile(scratch, "bench", ".qsr");
            recorder.write(file);
            return Files.size(file) / 1e6;
        } catch (java.io.IOException e) {
            return Double.NaN;
        }
    }

    /** Peak heap (all heap pools' peaks added up) while {@code experiment --quick} runs, in MB. */
    static double quickHeap(Path scratch) {
        System.gc();
        List<MemoryPoolMXBean> pools = ManagementFactory.getMemoryPoolMXBeans();
        for (MemoryPoolMXBean p : pools) {
            p.resetPeakUsage();
        }
        try {
            Path out = Files.createTempDirectory(scratch, "bench-quick");
            new ExperimentRunner(ExperimentConfig.quick(), out.resolve("q"), Runtime.getRuntime().availableProcessors(),
                    null, Recorder::record).run();
        } catch (java.io.IOException e) {
            return Double.NaN;
        }
        long peak = 0;
        for (MemoryPoolMXBean p : pools) {
            if (p.getType() == MemoryType.HEAP) {
                peak += p.getPeakUsage().getUsed();
            }
        }
        return peak / 1e6;
    }
}
