package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * End to end, as a batch scheduler runs a sweep: each shard in a JVM of its own, all at once,
 * then the merge; the merged folder is the one a single process writes.
 */
class ShardIT {
    @TempDir
    Path tmp;

    static final List<String> ARGS = List.of("experiment", "--variants", "proposed,plain", "--seeds", "2", "--blocks",
            "2", "--train-per-block", "1", "--eval-matches", "2", "--minutes", "0.25", "--quiet");

    private Process start(List<String> args, String name) throws IOException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-jar");
        cmd.add(Path.of("target/qsoccer.jar").toAbsolutePath().toString());
        cmd.addAll(args);
        return new ProcessBuilder(cmd).directory(tmp.toFile()).redirectOutput(tmp.resolve(name + ".out").toFile())
                .redirectError(tmp.resolve(name + ".err").toFile()).start();
    }

    private int await(Process p) throws InterruptedException {
        assertTrue(p.waitFor(180, TimeUnit.SECONDS), "timed out");
        return p.exitValue();
    }

    /** Runs the experiment as N shards in N processes at once and merges them into {@code merged}. */
    private Path sharded(int n, String prefix) throws IOException, InterruptedException {
        List<Process> ps = new ArrayList<>();
        List<String> merge = new ArrayList<>(List.of("experiment", "--merge", "--out", prefix + "-merged"));
        for (int k = 1; k <= n; k++) {
            List<String> a = new ArrayList<>(ARGS);
            a.addAll(List.of("--shard", k + "/" + n, "--out", prefix + k, "--threads", "1"));
            ps.add(start(a, prefix + k));
            merge.add(prefix + k);
        }
        for (int k = 1; k <= n; k++) {
            assertEquals(0, await(ps.get(k - 1)), Files.readString(tmp.resolve(prefix + k + ".err")));
        }
        assertEquals(0, await(start(merge, prefix + "-merge")), Files.readString(tmp.resolve(prefix + "-merge.err")));
        return tmp.resolve(prefix + "-merged");
    }

    private static void assertSameFiles(Path a, Path b) throws IOException {
        for (String f : new String[] {"results.csv", "summary.md", "experiment.properties", "learning-curve.png",
            "replays/proposed.qsr", "models/plain-seed1/manifest.properties"}) {
            assertEquals(-1L, Files.mismatch(a.resolve(f), b.resolve(f)), f);
        }
        // Only the first seed's models are kept, in a merge as in one process.
        assertFalse(Files.exists(a.resolve("models/plain-seed2")));
        assertFalse(Files.exists(b.resolve("models/plain-seed2")));
    }

    @Test
    void threeShardsInThreeProcessesMergeToTheOneProcessResult() throws IOException, InterruptedException {
        List<String> whole = new ArrayList<>(ARGS);
        whole.addAll(List.of("--out", "whole"));
        assertEquals(0, await(start(whole, "whole")), Files.readString(tmp.resolve("whole.err")));
        assertSameFiles(tmp.resolve("whole"), sharded(3, "s"));
        assertSameFiles(tmp.resolve("whole"), sharded(1, "one"));
        // More shards than the experiment's 8 jobs: the empty ones say so and merge all the same.
        assertSameFiles(tmp.resolve("whole"), sharded(9, "nine"));
        assertTrue(Files.readString(tmp.resolve("nine6.out")).startsWith("shard 6/9: no jobs"),
                Files.readString(tmp.resolve("nine6.out")));

        // A shard missing, one of other arguments, the same shard twice: refused, one line, nothing written.
        List<String> otherArgs = new ArrayList<>(ARGS);
        otherArgs.set(otherArgs.indexOf("0.25"), "0.5");
        otherArgs.addAll(List.of("--shard", "2/3", "--out", "other2"));
        assertEquals(0, await(start(otherArgs, "other")));
        String[][] bad = {{"s1", "s2"}, {"s1", "other2", "s3"}, {"s1", "s2", "s2", "s3"}};
        String[] why = {"shard 3/3 is missing", "other2 is a shard of other arguments than s1 (minutes=0.5 there",
            "shard 2/3 is given twice"};
        for (int i = 0; i < bad.length; i++) {
            List<String> merge = new ArrayList<>(List.of("experiment", "--merge", "--out", "bad"));
            merge.addAll(List.of(bad[i]));
            assertEquals(2, await(start(merge, "bad" + i)));
            String err = Files.readString(tmp.resolve("bad" + i + ".err"));
            assertEquals(1, err.strip().lines().count(), err);
            assertTrue(err.contains(why[i]), err);
            assertFalse(Files.exists(tmp.resolve("bad")), "nothing written");
        }
    }
}
