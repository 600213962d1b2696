package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.io.BadInputException;
import qsoccer.match.TeamSheet;

/** Saving replaces a model as a whole, through a journal; loading refuses a manifest that contradicts itself. */
class ModelFolderTest {
    @TempDir
    Path tmp;

    private static LearningTeam team(Variant v, long seed) {
        return team(v, seed, 50);
    }

    private static LearningTeam team(Variant v, long seed, int perLearner) {
        LearningTeam t = new LearningTeam(v, TeamSheet.defaultHome(), seed);
        Teams.fillRandomly(t, new SplittableRandom(seed), perLearner);
        t.afterMatch();
        return t;
    }

    private static void assertNoSaveLeftovers(Path dir) throws IOException {
        try (var entries = Files.list(dir)) {
            entries.forEach(e -> {
                String n = e.getFileName().toString();
                assertFalse(n.endsWith(".new") || n.equals(ModelFolder.JOURNAL), "left over: " + n);
            });
        }
    }

    @Test
    void aSaveReplacesTheModelAndLeavesOtherFilesAlone() throws IOException {
        Path dir = tmp.resolve("m");
        ModelFolder.save(team(Variant.PROPOSED, 1), dir);
        assertTrue(Files.exists(dir.resolve("network-2.txt")));
        Files.writeString(dir.resolve("notes.txt"), "mine\n");
        ModelFolder.save(team(Variant.DECOMPOSITION, 2), dir);
        // The table-only model has no network files: none of the old ones is left beside it.
        assertFalse(Files.exists(dir.resolve("network-2.txt")));
        assertEquals(Variant.DECOMPOSITION, ModelFolder.load(dir, TeamSheet.defaultHome()).variant());
        assertEquals("mine\n", Files.readString(dir.resolve("notes.txt")));
        assertNoSaveLeftovers(dir);
    }

    @Test
    void aSaveStoppedAfterItsJournalIsFinishedByTheNextLoad() throws IOException {
        Path dir = tmp.resolve("m");
        LearningTeam a = team(Variant.PROPOSED, 3);
        LearningTeam b = team(Variant.PROPOSED, 5);
        ModelFolder.save(a, dir);
        // Model b written elsewhere, then set beside a's files as a save does, with its journal:
        // as if the run stopped right after writing the journal.
        Path other = tmp.resolve("other");
        ModelFolder.save(b, other);
        StringBuilder journal = new StringBuilder();
        try (var entries = Files.list(other)) {
            for (Path e : (Iterable<Path>) entries::iterator) {
                String n = e.getFileName().toString();
                Files.copy(e, dir.resolve("." + n + ".new"));
                if (!n.equals(ModelFolder.MANIFEST)) {
                    journal.append("put ").append(n).append('\n');
                }
            }
        }
        journal.append("put ").append(ModelFolder.MANIFEST).append('\n');
        // Half the moves done already.
        Files.move(dir.resolve(".experience-2.csv.new"), dir.resolve("experience-2.csv"),
                java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.writeString(dir.resolve(ModelFolder.JOURNAL), journal);
        LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
        assertEquals(b.knowledge(), back.knowledge());
        assertNoSaveLeftovers(dir);
    }

    /** Each learner's number of data: a model's fingerprint, to tell a whole model from a mix of two. */
    private static java.util.List<Integer> sizes(LearningTeam t) {
        return t.learners().stream().map(l -> l.table.size()).toList();
    }

    @Test
    void aLoadWhileAnotherProcessSavesGetsOneWholeModelAndTheSaveGoesThrough() throws Exception {
        // A match or an evaluate reading a model while a train saves into it (two processes in
        // real use; two threads here, which share no lock either).
        Path dir = tmp.resolve("m");
        LearningTeam a = team(Variant.PROPOSED, 3);
        LearningTeam b = team(Variant.PROPOSED, 5, 80);
        ModelFolder.save(a, dir);
        java.util.Set<java.util.List<Integer>> whole = java.util.Set.of(sizes(a), sizes(b));
        assertEquals(2, whole.size(), "the two models differ");
        java.util.concurrent.atomic.AtomicBoolean done = new java.util.concurrent.atomic.AtomicBoolean();
        java.util.concurrent.atomic.AtomicBoolean stop = new java.util.concurrent.atomic.AtomicBoolean();
        java.util.concurrent.CompletableFuture<Integer> saver = java.util.concurrent.CompletableFuture.supplyAsync(() -> {
            int saves = 0;
            try {
                long end = System.nanoTime() + 1_500_000_000L;
                while (System.nanoTime() < end && !stop.get()) {
                    // As in real use, every save's manifest differs from the last (a train adds
                    // matches): the two models alternate, their manifests never repeat.
                    LearningTeam t = saves % 2 == 0 ? b : a;
                    t.setMatchesTrained(saves + 1);
                    ModelFolder.save(t, dir);
                    saves++;
                    // A little time between saves, in which a load can finish (a train saves once).
                    java.util.concurrent.locks.LockSupport.parkNanos(30_000_000);
                }
            } finally {
                done.set(true);
            }
            return saves;
        });
        int loads = 0;
        try {
            while (!done.get()) {
                LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
                assertTrue(whole.contains(sizes(back)), "a mix of two models: " + sizes(back));
                loads++;
            }
        } finally {
            stop.set(true);
            try {
                saver.join();
            } catch (java.util.concurrent.CompletionException ignored) {
                // Reported by the assertion below.
            }
        }
        assertTrue(saver.get() > 2, "the saves went through");
        assertTrue(loads > 0, "loads ran beside them");
        assertNoSaveLeftovers(dir);
    }

    @Test
    void theNextSaveClearsWhatAWriteKilledBeforeItsRenameLeft() throws IOException {
        Path dir = tmp.resolve("killed");
        ModelFolder.save(team(Variant.PROPOSED, 3), dir);
        // As kill -9 leaves them: a .new file, and the temporary file of writing one.
        Path half = Files.writeString(dir.resolve("..experience-2.csv.new4242424242.tmp"), "inputs,act");
        Path whole = Files.writeString(dir.resolve(".network-5.txt.new"), "qsoccer-network 1 35 35 28\n");
        Path mine = Files.writeString(dir.resolve(".notes.1234.tmp"), "the user's own");
        ModelFolder.save(team(Variant.PROPOSED, 5), dir);
        assertFalse(Files.exists(half));
        assertFalse(Files.exists(whole));
        assertTrue(Files.exists(mine), "another file is left alone");
    }

    @Test
    void aSaveStoppedBeforeItsJournalLeavesTheOldModel() throws IOException {
        Path dir = tmp.resolve("m");
        LearningTeam a = team(Variant.PROPOSED, 6);
        ModelFolder.save(a, dir);
        Files.writeString(dir.resolve(".experience-2.csv.new"), "half a file");
        assertEquals(a.knowledge(), ModelFolder.load(dir, TeamSheet.defaultHome()).knowledge());
        ModelFolder.save(a, dir);
        assertNoSaveLeftovers(dir);
    }

    @Test
    void aModelFolderGivenAsALinkStaysALink() throws IOException {
        Path real = Files.createDirectories(tmp.resolve("real"));
        Path link = Files.createSymbolicLink(tmp.resolve("link"), real);
        LearningTeam a = team(Variant.PROPOSED, 7);
        ModelFolder.save(a, link);
        ModelFolder.save(a, link);
        assertTrue(Files.isSymbolicLink(link));
        assertEquals(a.knowledge(), ModelFolder.load(real, TeamSheet.defaultHome()).knowledge());
    }

    private Path savedWith(String from, String to) throws IOException {
        Path dir = tmp.resolve("edited");
        ModelFolder.save(team(Variant.PROPOSED, 4), dir);
        Path manifest = dir.resolve(ModelFolder.MANIFEST);
        String text = Files.readString(manifest);
        assertTrue(text.contains(from), text);
        Files.writeString(manifest, text.replace(from, to));
        return dir;
    }

    private static String refusal(Path dir) {
        return assertThrows(BadInputException.class, () -> ModelFolder.load(dir, TeamSheet.defaultHome())).getMessage();
    }

    @Test
    void refusesAnUnknownVariantName() throws IOException {
        String m = refusal(savedWith("variant=proposed", "variant=foo"));
        assertTrue(m.contains("manifest.properties: unknown variant \"foo\""), m);
    }

    @Test
    void refusesAVariantNameThatContradictsTheSwitches() throws IOException {
        String m = refusal(savedWith("decompose=true", "decompose=false"));
        assertTrue(m.contains("variant proposed does not match decompose=false, transfer=true, network=true"), m);
    }

    @Test
    void refusesANegativeKnowledgeAndAnMaeBeyondOne() throws IOException {
        String m = refusal(savedWith("knowledge=", "knowledge=-5\nold_knowledge="));
        assertTrue(m.contains("knowledge must not be negative, got -5"), m);
        String n = refusal(savedWith("mae=0", "mae=7"));
        assertTrue(n.contains("mae must be a number from 0 to 1"), n);
    }

    @Test
    void aFileIsNotAModelFolder() throws IOException {
        Path f = Files.writeString(tmp.resolve("f.png"), "x");
        assertEquals(f + " is a file, not a model folder", refusal(f));
    }

    @Test
    void aNetworkTeamThatEarnedNothingYetReadsBack() throws IOException {
        // A first match without a single reward: no experience, so no training set and no network.
        LearningTeam t = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 4);
        t.afterMatch();
        Path dir = tmp.resolve("m");
        ModelFolder.save(t, dir);
        assertFalse(Files.exists(dir.resolve("network-2.txt")));
        LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
        assertEquals(1, back.matchesTrained());
        assertEquals(null, back.learners().get(0).network);
    }

    @Test
    void aLearnerWithExperienceNeedsHisNetworkFile() throws IOException {
        Path dir = tmp.resolve("m");
        ModelFolder.save(team(Variant.PROPOSED, 6), dir);
        Files.delete(dir.resolve("network-2.txt"));
        assertEquals(dir.resolve("network-2.txt") + ": no such network file", refusal(dir));
    }

    @Test
    void aJournalEditedByHandTouchesNothingOutsideTheModel() throws IOException {
        Path dir = tmp.resolve("m");
        ModelFolder.save(team(Variant.PROPOSED, 7), dir);
        Path victim = Files.writeString(tmp.resolve("victim.txt"), "keep me\n");
        Files.writeString(dir.resolve(ModelFolder.JOURNAL), "delete experience-2.csv\ndelete ../victim.txt\n");
        assertEquals(dir.resolve(ModelFolder.JOURNAL) + ":2: not a save journal line (put or delete of a model file);"
                + " delete the journal if no save is under way", refusal(dir));
        // Checked whole before acting: not even the first, valid line ran.
        assertTrue(Files.exists(victim));
        assertTrue(Files.exists(dir.resolve("experience-2.csv")));
        Files.writeString(dir.resolve(ModelFolder.JOURNAL), "garbage\n");
        assertTrue(refusal(dir).contains(":1: not a save journal line"));
    }

    @Test
    void aManifestCutAtItsLastLineIsRefused() throws IOException {
        Path dir = tmp.resolve("m");
        ModelFolder.save(team(Variant.PROPOSED, 8), dir);
        Path manifest = dir.resolve(ModelFolder.MANIFEST);
        String text = Files.readString(manifest);
        // Only the last line end gone: every line still reads, but the file is not whole.
        Files.writeString(manifest, text.substring(0, text.length() - 1));
        assertEquals(manifest + ": truncated (its last line has no line end)", refusal(dir));
        Files.writeString(manifest, "");
        assertEquals(manifest + ": empty", refusal(dir));
        Files.writeString(manifest, text + "seed=5\n");
        assertEquals(manifest + ": seed is given twice", refusal(dir));
    }

    @Test
    void qsoccersSwitchesAreSavedAndAThesisManifestHoldsNoneOfThem() throws IOException {
        LearningTeam t = new LearningTeam(Variant.parse("decompose+network+observe+credit"), TeamSheet.defaultHome(), 3);
        Teams.fillRandomly(t, new SplittableRandom(4), 50);
        t.afterMatch();
        Path dir = tmp.resolve("ext");
        ModelFolder.save(t, dir);
        String m = Files.readString(dir.resolve(ModelFolder.MANIFEST));
        assertTrue(m.contains("variant=decompose+network+observe+credit\n"), m);
        assertTrue(m.contains("observe=true\nevidence=false\ncredit=true\nexplore=false\n"), m);
        assertEquals(t.variant(), ModelFolder.load(dir, TeamSheet.defaultHome()).variant());
        LearningTeam p = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 3);
        Teams.fillRandomly(p, new SplittableRandom(4), 50);
        p.afterMatch();
        Path pdir = tmp.resolve("thesis");
        ModelFolder.save(p, pdir);
        String pm = Files.readString(pdir.resolve(ModelFolder.MANIFEST));
        assertFalse(pm.contains("observe") || pm.contains("evidence") || pm.contains("credit") || pm.contains("explore"), pm);
        assertEquals(Variant.PROPOSED, ModelFolder.load(pdir, TeamSheet.defaultHome()).variant());
        // A manifest whose switches say less than its name is refused.
        Files.writeString(dir.resolve(ModelFolder.MANIFEST), m.replace("credit=true", "credit=false"));
        BadInputException e = assertThrows(BadInputException.class, () -> ModelFolder.load(dir, TeamSheet.defaultHome()));
        assertTrue(e.getMessage().contains("credit=false"), e.getMessage());
    }
}
