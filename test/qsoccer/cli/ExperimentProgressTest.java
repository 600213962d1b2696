package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.experiment.ExperimentConfig;
import qsoccer.experiment.ExperimentRunner;
import qsoccer.learn.Variant;

/** An experiment's reports on a Progress: a finished block or reference team is a log line, a training match is not. */
class ExperimentProgressTest {
    @Test
    void finishedBlocksAndReferenceTeamsAreMilestones() {
        assertTrue(ExperimentProgress.isMilestone("proposed seed 2: block 3/7, evaluated"));
        assertTrue(ExperimentProgress.isMilestone("reference rule"));
        assertFalse(ExperimentProgress.isMilestone("proposed seed 2: block 3/7, training"));
        assertFalse(ExperimentProgress.isMilestone("proposed"), "a resumed run's block passed over");
    }

    @Test
    void aLoggedExperimentHasALinePerBlockAndReferenceTeam(@TempDir Path dir) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream err = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        Progress progress = new Progress(err, Progress.Mode.LINES, System::nanoTime, false, 80);
        ExperimentConfig c = new ExperimentConfig(List.of(Variant.PLAIN), 1, 2, 1, 1, 0.25, 1);
        List<String> reports = new ArrayList<>();
        ExperimentProgress listener = new ExperimentProgress(progress);
        new ExperimentRunner(c, dir.resolve("out"), 1, (what, share) -> {
            reports.add(what);
            listener.progress(what, share);
        }).run();
        progress.done();
        List<String> lines = bytes.toString(StandardCharsets.UTF_8).lines().toList();
        // rule, random, then plain's two blocks (the training matches are no lines of their own).
        assertEquals(4, lines.size(), String.join("\n", lines));
        assertTrue(lines.get(3).matches("progress: 100% done, \\d+ s elapsed, finishing: plain seed 1: block 2/2,"
                + " evaluated"), lines.get(3));
        assertTrue(reports.stream().anyMatch(r -> r.endsWith(", training")), "the runner reports training too");
        assertTrue(lines.stream().allMatch(l -> l.startsWith("progress: ")), String.join("\n", lines));
        assertTrue(Files.isRegularFile(dir.resolve("out").resolve("results.csv")));
        assertEquals("interrupted: the finished blocks are saved in results (results.csv, models/); run the same"
                + " command again to resume from them", ExperimentProgress.interruptMessage(Path.of("results")));
    }
}
