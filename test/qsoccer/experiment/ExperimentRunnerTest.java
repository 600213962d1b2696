package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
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

/** A small experiment end to end: its rows, thread independence, resuming, and refusing another run's folder. */
class ExperimentRunnerTest {
    @TempDir
    Path tmp;

    static final ExperimentConfig TINY = new ExperimentConfig(List.of(Variant.PROPOSED, Variant.PLAIN), 1, 2, 1, 2,
            0.5, 5);

    @Test
    void rowsThreadsAndResume() throws IOException {
        Path one = tmp.resolve("one");
        List<ResultRow> rows = new ExperimentRunner(TINY, one, 1, null).run();
        // 2 references + 2 variants x 1 seed x 2 blocks.
        assertEquals(6, rows.size());
        assertEquals("rule", rows.get(0).variant());
        assertEquals("random", rows.get(1).variant());
        assertEquals("proposed", rows.get(2).variant());
        assertEquals(1, rows.get(2).trainingMatches());
        assertEquals(2, rows.get(3).trainingMatches());
        for (ResultRow r : rows) {
            assertEquals(2, r.matches());
        }
        assertTrue(rows.get(3).knowledge() > 0);
        assertTrue(Files.isRegularFile(one.resolve("models/proposed-seed1/manifest.properties")));
        String csv = Files.readString(one.resolve("results.csv"));

        Path two = tmp.resolve("two");
        new ExperimentRunner(TINY, two, 2, null).run();
        assertEquals(csv, Files.readString(two.resolve("results.csv")), "threads must not change results");

        Path three = tmp.resolve("three");
        ExperimentRunner killed = new ExperimentRunner(TINY, three, 1, null);
        killed.stopAfterRows = 3;
        assertThrows(IllegalStateException.class, killed::run);
        assertEquals(4, Files.readAllLines(three.resolve("results.csv")).size(), "header and 3 rows survive");
        new ExperimentRunner(TINY, three, 1, null).run();
        assertEquals(csv, Files.readString(three.resolve("results.csv")), "a resumed run ends the same");
    }

    @Test
    void refusesAFolderOfOtherArgumentsOrAFile() throws IOException {
        Path dir = tmp.resolve("other");
        ExperimentConfig small = new ExperimentConfig(List.of(Variant.PLAIN), 1, 1, 1, 1, 0.25, 5);
        new ExperimentRunner(small, dir, 1, null).run();
        String before = Files.readString(dir.resolve("results.csv"));
        ExperimentConfig other = new ExperimentConfig(List.of(Variant.PLAIN), 1, 1, 1, 1, 0.25, 6);
        BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(other, dir, 1, null).run());
        assertTrue(e.getMessage().contains("other arguments"), e.getMessage());
        assertEquals(before, Files.readString(dir.resolve("results.csv")), "nothing already there is destroyed");
        Path file = Files.writeString(tmp.resolve("afile"), "x");
        assertThrows(BadInputException.class, () -> new ExperimentRunner(small, file, 1, null).run());
    }

    @Test
    void aRunWhoseModelsWereDeletedRebuildsThemAndAddsNoRow() throws IOException {
        Path dir = tmp.resolve("rebuilt");
        ExperimentConfig small = new ExperimentConfig(List.of(Variant.PLAIN), 1, 2, 1, 1, 0.25, 5);
        new ExperimentRunner(small, dir, 1, null).run();
        String csv = Files.readString(dir.resolve("results.csv"));
        String manifest = Files.readString(dir.resolve("models/plain-seed1/manifest.properties"));
        replaceModel(dir.resolve("models/plain-seed1"), null);
        new ExperimentRunner(small, dir, 1, null).run();
        assertEquals(csv, Files.readString(dir.resolve("results.csv")), "the same rows, none twice");
        assertEquals(manifest, Files.readString(dir.resolve("models/plain-seed1/manifest.properties")),
                "the same model again");
    }

    @Test
    void aModelBehindItsRowsIsTrainedOnAndLostRowsComeBackTheSame() throws IOException {
        ExperimentConfig two = new ExperimentConfig(List.of(Variant.PLAIN), 1, 2, 1, 1, 0.25, 5);
        ExperimentConfig one = new ExperimentConfig(List.of(Variant.PLAIN), 1, 1, 1, 1, 0.25, 5);
        Path dir = tmp.resolve("behind");
        new ExperimentRunner(two, dir, 1, null).run();
        String csv = Files.readString(dir.resolve("results.csv"));
        Path model = dir.resolve("models/plain-seed1");
        String manifest = Files.readString(model.resolve("manifest.properties"));
        // The model after block 1 in place of the last one, as a rebuild stopped half way leaves it.
        Path early = tmp.resolve("early");
        new ExperimentRunner(one, early, 1, null).run();
        replaceModel(model, early.resolve("models/plain-seed1"));
        new ExperimentRunner(two, dir, 1, null).run();
        assertEquals(manifest, Files.readString(model.resolve("manifest.properties")), "trained on to the last block");
        assertEquals(csv, Files.readString(dir.resolve("results.csv")));
        // results.csv lost but the last model kept (a power cut): the rows come back as they were,
        // not from the last model.
        Files.writeString(dir.resolve("results.csv"), "");
        new ExperimentRunner(two, dir, 1, null).run();
        assertEquals(csv, Files.readString(dir.resolve("results.csv")));
        assertEquals(manifest, Files.readString(model.resolve("manifest.properties")));
    }

    @Test
    void aFinishedRunIsNotPlayedOrLoadedAgain() throws IOException {
        Path dir = tmp.resolve("done");
        ExperimentConfig small = new ExperimentConfig(List.of(Variant.PLAIN), 1, 1, 1, 1, 0.25, 5);
        new ExperimentRunner(small, dir, 1, null).run();
        String csv = Files.readString(dir.resolve("results.csv"));
        // A model a rerun would refuse if it loaded it: the finished job is left alone instead.
        try (var files = Files.list(dir.resolve("models/plain-seed1"))) {
            for (Path f : files.filter(f -> f.getFileName().toString().startsWith("experience-")).toList()) {
                Files.writeString(f, "damaged");
            }
        }
        List<ResultRow> rows = new ExperimentRunner(small, dir, 1, null).run();
        assertEquals(3, rows.size(), "rule, random and plain's one block");
        assertEquals(csv, Files.readString(dir.resolve("results.csv")));
    }

    @Test
    void aDamagedArgumentsFileIsNamedAsSuchAndANumberWrittenAnotherWayIsTheSame() throws IOException {
        Path dir = tmp.resolve("args");
        ExperimentConfig small = new ExperimentConfig(List.of(Variant.PLAIN), 1, 1, 1, 1, 1, 5);
        new ExperimentRunner(small, dir, 1, null).run();
        Path args = dir.resolve("experiment.properties");
        String good = Files.readString(args);
        Files.writeString(args, good.replace("minutes=1.0", "minutes=1"));
        new ExperimentRunner(small, dir, 1, null).run();
        for (String bad : new String[] {"", good.replace("seeds=1\n", ""), good.replace("seeds=1", "seeds=abc"),
            good.substring(0, good.length() / 2)}) {
            Files.writeString(args, bad);
            BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(small, dir, 1, null).run());
            assertTrue(e.getMessage().contains("experiment.properties is damaged"), e.getMessage());
        }
        Files.writeString(args, good.replace("seed=5", "seed=6"));
        BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(small, dir, 1, null).run());
        assertTrue(e.getMessage().contains("other arguments (seed=6 there, 5 here"), e.getMessage());
    }

    @Test
    void aResumeRefusesAModelOrRowsItDidNotWrite() throws IOException {
        Path dir = tmp.resolve("run");
        new ExperimentRunner(TINY, dir, 1, null).run();
        Path results = dir.resolve("results.csv");
        List<String> lines = Files.readAllLines(results);
        // A proposed model copied in place of the plain one, whose last row is gone.
        replaceModel(dir.resolve("models/plain-seed1"), dir.resolve("models/proposed-seed1"));
        Files.write(results, lines.subList(0, lines.size() - 1));
        BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("holds a proposed model"), e.getMessage());
        // A hand-edited header, and a row of a block the experiment does not have.
        Files.write(results, List.of(lines.get(0).replace("wins", "won")));
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().endsWith("results.csv:1: not the results header; delete the folder to start again"),
                e.getMessage());
        String[] f = lines.get(3).split(",", -1);
        assertEquals("proposed", f[0]);
        f[3] = "7"; // block 7 of an experiment of 2 blocks
        Files.write(results, List.of(lines.get(0), String.join(",", f)));
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("results.csv:2: not a results row of this experiment"), e.getMessage());
        // Figures the experiment could not have written: a negative count, matches that do not
        // add up to its evaluation matches, training matches not of the block, an MAE above 1.
        String[] good = lines.get(3).split(",", -1);
        int[][] edits = {{6, -1}, {5, Integer.parseInt(good[5]) + 1}, {4, Integer.parseInt(good[4]) + 1}};
        for (int[] edit : edits) {
            String[] g = good.clone();
            g[edit[0]] = Integer.toString(edit[1]);
            Files.write(results, List.of(lines.get(0), String.join(",", g)));
            e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
            assertTrue(e.getMessage().contains("results.csv:2: not a results row of this experiment"),
                    String.join(",", g) + ": " + e.getMessage());
        }
        String[] badMae = good.clone();
        badMae[14] = "2.5";
        Files.write(results, List.of(lines.get(0), String.join(",", badMae)));
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("results.csv:2: not a results row of this experiment"), e.getMessage());
        // A row given twice.
        Files.write(results, List.of(lines.get(0), lines.get(3), lines.get(3)));
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("results.csv:3: a second row for proposed against rule seed 1 block "), e.getMessage());
    }

    @Test
    void aResumeReadsFilesAsAnEditorLeavesThemAndSaysWhatIsWrongWithARow() throws IOException {
        Path dir = tmp.resolve("edited");
        new ExperimentRunner(TINY, dir, 1, null).run();
        Path results = dir.resolve("results.csv");
        Path args = dir.resolve(ExperimentRunner.ARGS_FILE);
        String csv = Files.readString(results);
        // A byte-order mark, Windows line ends and blank lines at the end, in both files; the last
        // row gone, so that the run plays its block again and writes the file anew.
        String cut = csv.substring(0, csv.lastIndexOf('\n', csv.length() - 2) + 1);
        Files.writeString(results, "\uFEFF" + cut.replace("\n", "\r\n") + "\r\n\r\n");
        Files.writeString(args, "\uFEFF" + Files.readString(args).replace("\n", "\r\n") + "\n\n");
        new ExperimentRunner(TINY, dir, 1, null).run();
        assertEquals(csv, Files.readString(results), "read as meant, the missing row played again, written back clean");
        // A row that is wrong says how.
        List<String> lines = Files.readAllLines(results);
        String plain = lines.stream().filter(l -> l.startsWith("plain,rule,1,2,")).findFirst().orElseThrow();
        String[] f = plain.split(",", -1);
        f[14] = "0.5";
        Files.write(results, List.of(lines.get(0), String.join(",", f)));
        BadInputException e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("results.csv:2: not a results row of this experiment: an MAE or agreement"
                + " for a team without a network"), e.getMessage());
        f = plain.split(",", -1);
        f[5] = Integer.toString(Integer.parseInt(f[5]) + 1);
        Files.write(results, List.of(lines.get(0), String.join(",", f)));
        e = assertThrows(BadInputException.class, () -> new ExperimentRunner(TINY, dir, 1, null).run());
        assertTrue(e.getMessage().contains("add up to 3, not its 2 evaluation matches"), e.getMessage());
    }

    @Test
    void aResumeRefusesAnOutputItCannotWriteBeforeAnyMatch() throws IOException {
        Path dir = tmp.resolve("blocked");
        ExperimentConfig small = new ExperimentConfig(List.of(Variant.PLAIN), 1, 2, 1, 1, 0.25, 5);
        ExperimentRunner first = new ExperimentRunner(small, dir, 1, null, (m, info, file) -> { });
        first.stopAfterRows = 2;
        assertThrows(IllegalStateException.class, first::run);
        String before = Files.readString(dir.resolve("results.csv"));
        // The model folder a file, then the replay's place a folder: each refused at once.
        Path model = dir.resolve("models/plain-seed1");
        replaceModel(model, null);
        Files.delete(model);
        Files.writeString(model, "x");
        BadInputException e = assertThrows(BadInputException.class,
                () -> new ExperimentRunner(small, dir, 1, null, (m, info, file) -> { }).run());
        assertTrue(e.getMessage().endsWith("plain-seed1 is a file, expected a folder"), e.getMessage());
        Files.delete(model);
        Files.createDirectories(dir.resolve("replays/plain.qsr"));
        e = assertThrows(BadInputException.class,
                () -> new ExperimentRunner(small, dir, 1, null, (m, info, file) -> { }).run());
        assertTrue(e.getMessage().endsWith("plain.qsr is a folder, expected a file"), e.getMessage());
        assertEquals(before, Files.readString(dir.resolve("results.csv")), "no match was played");
        // What a kill -9 during a write leaves is cleared when the run goes on.
        Files.delete(dir.resolve("replays/plain.qsr"));
        Path half = Files.writeString(dir.resolve(".results.csv8080808080.tmp"), "variant,se");
        new ExperimentRunner(small, dir, 1, null, (m, info, file) -> { }).run();
        assertTrue(Files.notExists(half));
    }

    /** Empties a model folder and, unless {@code from} is null, copies another model's files into it. */
    private static void replaceModel(Path model, Path from) throws IOException {
        try (var files = Files.list(model)) {
            for (Path f : files.toList()) {
                Files.delete(f);
            }
        }
        if (from != null) {
            try (var files = Files.list(from)) {
                for (Path f : files.toList()) {
                    Files.copy(f, model.resolve(f.getFileName()));
                }
            }
        }
    }
}
