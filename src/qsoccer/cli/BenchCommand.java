package qsoccer.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;

import qsoccer.bench.Benchmarks;
import qsoccer.io.BadInputException;

/** {@code bench}: measures and prints the throughput figures, one {@code key=value} line each. */
final class BenchCommand implements Command {
    @Override
    public String name() {
        return "bench";
    }

    @Override
    public String summary() {
        return "measure the simulator's throughput figures";
    }

    @Override
    public String help() {
        return """
            usage: bench [--repeats N]

            Warms up, then measures each figure N times (default 5) in this process and
            prints the median as key=value: the simulated seconds per wall-clock second of
            a 10-minute match with network policies and with random ones, decisions per
            second, decisions per second through serve's pipes (serve in a process of its
            own, a client here deciding at random for all ten home outfielders; a 10-minute
            match against the rule team per measurement), network forward passes and
            training example-epochs per second, matches per second and the speed-up on two
            threads (30 matches on one thread and on two, back to back; the median of the
            ratios), the replay size of a 90-minute match, and the peak heap of
            experiment --quick. Run it on an idle machine; it takes one to two minutes.
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        // Its experiment --quick draws charts: no display needed.
        Headless.ensure();
        Options o = Options.parse(name(), args, Set.of("repeats"), Set.of("quiet"));
        o.noPositional();
        int repeats = (int) o.integer("repeats", 5, 1, 1000);
        Path scratch;
        try {
            scratch = Files.createTempDirectory("qsoccer-bench");
        } catch (IOException e) {
            throw new BadInputException("cannot create a temporary folder: " + e.getMessage());
        }
        try {
            new Benchmarks(repeats, (k, v) -> {
                out.println(k + "=" + v);
                out.flush();
            }).run(scratch);
        } finally {
            deleteTree(scratch);
        }
        return 0;
    }

    // The replay and the experiment written to measure them are of no use afterwards.
    private static void deleteTree(Path root) {
        try (var paths = Files.walk(root)) {
            for (Path p : paths.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        } catch (IOException | java.io.UncheckedIOException e) {
            // Left in the temporary folder, which the system clears.
        }
    }
}
