package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.io.BadInputException;
import qsoccer.learn.Variant;

/** Shards: how the jobs are dealt, the K/N form, a killed shard's resume and the merge's checks. */
class ShardTest {
    @TempDir
    Path tmp;

    static final ExperimentConfig SMALL = new ExperimentConfig(List.of(Variant.PLAIN, Variant.TRANSFER), 2, 2, 1, 1,
            0.25, 5);

    @Test
    void learningJobsAreDealtRoundRobinAndTheReferencesGoLast() {
        ExperimentConfig c = ExperimentConfig.defaults();
        List<Shard.Job> jobs = Shard.jobs(c, 3);
        assertEquals(16 + 8, jobs.size());
        int[] learning = new int[4];
        for (Shard.Job j : jobs) {
            if (j.learns()) {
                learning[j.shard()]++;
            } else {
                assertEquals(3, j.shard(), j.toString());
            }
        }
        assertEquals(6, learning[1]);
        assertEquals(5, learning[2]);
        assertEquals(5, learning[3]);
        // Shard 1 of 1 holds everything; more shards than jobs leave some empty.
        assertTrue(Shard.jobs(c, 1).stream().allMatch(j -> j.shard() == 1));
        assertEquals(0, Shard.jobs(c, 40).stream().filter(j -> j.shard() == 30).count());
    }

    @Test
    void theFormIsKOverN() {
        assertEquals(new Shard(2, 8), Shard.parse("2/8"));
        assertEquals("2/8", Shard.parse(" 2/8 ").toString());
        for (String bad : new String[] {"0/3", "4/3", "3", "/3", "1/0", "-1/3", "a/b", "1/3/4", "1.5/3", ""}) {
            BadInputException e = assertThrows(BadInputException.class, () -> Shard.parse(bad), bad);
            assertTrue(e.getMessage().contains("K/N with 1 <= K <= N"), e.getMessage());
        }
    }

    @Test
    void aKilledShardResumesToTheSameResult() throws IOException {
        Shard s = new Shard(1, 2);
        Path whole = tmp.resolve("whole");
        new ExperimentRunner(SMALL, s, whole, 1, null, null).run();
        Path killed = tmp.resolve("killed");
        ExperimentRunner first = new ExperimentRunner(SMALL, s, killed, 1, null, null);
        first.stopAfterRows = 1;
        assertThrows(IllegalStateException.class, first::run);
        assertEquals(2, Files.readAllLines(killed.resolve("results.csv")).size(), "the header and one row");
        new ExperimentRunner(SMALL, s, killed, 1, null, null).run();
        assertEquals(Files.readString(whole.resolve("results.csv")), Files.readString(killed.resolve("results.csv")));
        // The folder is shard 1/2's: the whole experiment, or another shard, is refused on it.
        BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(SMALL, killed, 1, null)
                .run());
        assertTrue(e.getMessage().contains("other arguments (shard=1/2 there, none here"), e.getMessage());
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(SMALL, new Shard(2, 2), killed, 1, null,
                null).run());
        assertTrue(e.getMessage().contains("shard=1/2 there, 2/2 here"), e.getMessage());
    }

    @Test
    void onlyTheFirstSeedsModelsAreKeptUnlessAsked() throws IOException {
        Path pruned = tmp.resolve("pruned");
        List<ResultRow> rows = new ExperimentRunner(SMALL, pruned, 1, null).run();
        assertTrue(Files.isRegularFile(pruned.resolve("models/plain-seed1/manifest.properties")));
        assertFalse(Files.exists(pruned.resolve("models/plain-seed2")), "a later seed's model, once done, goes");
        String csv = Files.readString(pruned.resolve("results.csv"));
        // A rerun finds every job done by its rows and plays nothing again.
        long[] reports = {0};
        assertEquals(rows, new ExperimentRunner(SMALL, pruned, 1, (what, share) -> {
            if (what.contains("training")) {
                reports[0]++;
            }
        }).run());
        assertEquals(0, reports[0], "no training match played again");
        assertFalse(Files.exists(pruned.resolve("models/plain-seed2")));
        assertEquals(csv, Files.readString(pruned.resolve("results.csv")));
        Path kept = tmp.resolve("kept");
        assertEquals(rows, new ExperimentRunner(SMALL, kept, 1, null).keepAllModels(true).run());
        assertTrue(Files.isRegularFile(kept.resolve("models/plain-seed2/manifest.properties")));
    }

    @Test
    void aMergeChecksEveryShardBeforeItWritesAnything() throws IOException {
        Path a = tmp.resolve("a");
        Path b = tmp.resolve("b");
        new ExperimentRunner(SMALL, new Shard(1, 2), a, 1, null, null).run();
        ExperimentRunner half = new ExperimentRunner(SMALL, new Shard(2, 2), b, 1, null, null);
        half.stopAfterRows = 2;
        assertThrows(IllegalStateException.class, half::run);
        Path out = tmp.resolve("merged");
        BadInputException e = assertThrows(BadInputException.class, () -> ShardMerge.check(List.of(a, b), false)
                .write(out));
        assertTrue(e.getMessage().contains("shard 2/2 is not finished"), e.getMessage());
        assertFalse(Files.exists(out));
        new ExperimentRunner(SMALL, new Shard(2, 2), b, 1, null, null).run();
        List<ResultRow> rows = ShardMerge.check(List.of(b, a), false).write(out);
        Path whole = tmp.resolve("whole");
        List<ResultRow> one = new ExperimentRunner(SMALL, whole, 1, null).run();
        assertEquals(one, rows);
        assertEquals(Files.readString(whole.resolve("results.csv")), Files.readString(out.resolve("results.csv")));
        assertEquals(Files.readString(whole.resolve("experiment.properties")),
                Files.readString(out.resolve("experiment.properties")));
        e = assertThrows(BadInputException.class, () -> ShardMerge.check(List.of(a, b), false).write(out));
        assertTrue(e.getMessage().contains("must be a new or empty folder"), e.getMessage());
        e = assertThrows(BadInputException.class, () -> ShardMerge.check(List.of(a, b), false).write(a.resolve("x")));
        assertTrue(e.getMessage().contains("is a shard folder or holds one"), e.getMessage());
    }
}
