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

/** Saving replaces a model as a whole; loading refuses a manifest that contradicts itself. */
class ModelFolderTest {
    @TempDir
    Path tmp;

    private static LearningTeam team(Variant v, long seed) {
        LearningTeam t = new LearningTeam(v, TeamSheet.defaultHome(), seed);
        Teams.fillRandomly(t, new SplittableRandom(seed), 50);
        t.afterMatch();
        return t;
    }

    @Test
    void aSaveReplacesTheWholeFolderAndLeavesNoHelperFolders() throws IOException {
        Path dir = tmp.resolve("m");
        ModelFolder.save(team(Variant.PROPOSED, 1), dir);
        assertTrue(Files.exists(dir.resolve("network-2.txt")));
        ModelFolder.save(team(Variant.DECOMPOSITION, 2), dir);
        // The table-only model has no network files: none of the old ones is left beside it.
        assertFalse(Files.exists(dir.resolve("network-2.txt")));
        assertEquals(Variant.DECOMPOSITION, ModelFolder.load(dir, TeamSheet.defaultHome()).variant());
        try (var entries = Files.list(tmp)) {
            assertEquals(1, entries.count(), "only the model folder itself");
        }
    }

    @Test
    void aSaveStoppedBetweenItsRenamesIsFinishedOnLoad() throws IOException {
        Path dir = tmp.resolve("m");
        LearningTeam t = team(Variant.PROPOSED, 3);
        ModelFolder.save(t, dir);
        // As if the run stopped after moving the old model aside and before moving the new one in.
        Files.move(dir, tmp.resolve(".m.saving"));
        LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
        assertEquals(t.knowledge(), back.knowledge());
        assertTrue(Files.isDirectory(dir));
        assertFalse(Files.exists(tmp.resolve(".m.saving")));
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
}
