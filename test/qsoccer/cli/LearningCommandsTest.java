package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.io.FolderLock;

/** train, evaluate, match with a model, and experiment: their output and their refusals. */
class LearningCommandsTest {
    @TempDir
    Path tmp;

    @Test
    void trainEvaluateAndPlayAModel() throws IOException {
        Path m = tmp.resolve("m");
        CliRunner t = CliRunner.run("train", "--variant", "proposed", "--matches", "2", "--minutes", "0.5",
                "--model", m.toString(), "--quiet");
        assertEquals(0, t.code, t.err);
        assertTrue(t.out.contains("trained proposed for 2 matches"), t.out);
        String manifest = Files.readString(m.resolve("manifest.properties"));
        assertTrue(manifest.contains("matches_trained=2"), manifest);
        assertTrue(manifest.contains("mae=0."), manifest);
        assertTrue(manifest.contains("agreement="), manifest);
        assertTrue(Files.isRegularFile(m.resolve("experience-9.csv")));
        assertTrue(Files.isRegularFile(m.resolve("network-9.txt")));

        CliRunner e = CliRunner.run("evaluate", "--model", m.toString(), "--matches", "3", "--minutes", "0.5");
        assertEquals(0, e.code, e.err);
        List<String> lines = e.out.lines().toList();
        assertTrue(lines.get(lines.size() - 1).matches("wins \\d+ draws \\d+ losses \\d+ goals_for \\d+ goals_against \\d+"),
                e.out);
        // Threads do not change the result.
        CliRunner e1 = CliRunner.run("evaluate", "--model", m.toString(), "--matches", "3", "--minutes", "0.5",
                "--threads", "1");
        assertEquals(e.out, e1.out);

        CliRunner match = CliRunner.run("match", "--home", m.toString(), "--away", "rule", "--minutes", "0.5");
        assertEquals(0, match.code, match.err);

        // Training on continues from the model.
        CliRunner more = CliRunner.run("train", "--variant", "proposed", "--matches", "1", "--minutes", "0.5",
                "--model", m.toString(), "--quiet");
        assertEquals(0, more.code, more.err);
        assertTrue(Files.readString(m.resolve("manifest.properties")).contains("matches_trained=3"));
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "1",
                "--model", m.toString()), "proposed");
        // A continued run keeps the model's seed: another is refused, not ignored.
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "proposed", "--matches", "1",
                "--model", m.toString(), "--seed", "2"), "--seed: " + m + " was trained with --seed 1");
        assertTrue(Files.readString(m.resolve("manifest.properties")).contains("matches_trained=3"), "left alone");
    }

    @Test
    void aFolderThatAnotherCommandIsWritingIsRefused() throws IOException {
        Path m = tmp.resolve("busy");
        try (FolderLock held = FolderLock.acquire(m, "--model", "a test")) {
            MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "1",
                    "--minutes", "0.25", "--model", m.toString(), "--quiet"), "--model: " + m + " is in use by another train");
        }
        assertTrue(Files.notExists(m.resolve("manifest.properties")), "nothing written");
        CliRunner r = CliRunner.run("train", "--variant", "plain", "--matches", "1", "--minutes", "0.25", "--model",
                m.toString(), "--quiet");
        assertEquals(0, r.code, r.err);

        Path out = tmp.resolve("busy-exp");
        String[] exp = {"experiment", "--variants", "plain", "--seeds", "1", "--blocks", "1", "--train-per-block", "1",
                "--eval-matches", "1", "--minutes", "0.25", "--out", out.toString(), "--quiet"};
        try (FolderLock held = FolderLock.acquire(out, "--out", "a test")) {
            MatchCommandTest.expectUserError(CliRunner.run(exp), "--out: " + out + " is in use by another experiment");
        }
        assertEquals(0, CliRunner.run(exp).code, "free again once the lock is let go");
    }

    @Test
    void anExperimentRefusesAFileWhereItsModelsGoBeforePlaying() throws IOException {
        Path out = Files.createDirectories(tmp.resolve("models-file"));
        Files.writeString(out.resolve("models"), "x\n");
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--quick", "--quiet", "--out", out.toString()),
                "--out: " + out.resolve("models") + " is a file, expected a folder");
        assertTrue(Files.notExists(out.resolve("results.csv")), "no match was played");
    }

    @Test
    void aResumedExperimentRefusesAFolderWhereItsSummaryGoesBeforePlaying() throws IOException {
        Path out = tmp.resolve("summary-folder");
        String[] exp = {"experiment", "--variants", "plain", "--seeds", "1", "--blocks", "2", "--train-per-block", "1",
                "--eval-matches", "1", "--minutes", "0.25", "--out", out.toString(), "--quiet"};
        assertEquals(0, CliRunner.run(exp).code);
        // The last block's row gone, so a resumed run would play it; summary.md a folder.
        Path results = out.resolve("results.csv");
        List<String> rows = Files.readAllLines(results);
        Files.write(results, rows.subList(0, rows.size() - 1));
        Files.delete(out.resolve("summary.md"));
        Files.createDirectories(out.resolve("summary.md"));
        MatchCommandTest.expectUserError(CliRunner.run(exp), "--out: " + out.resolve("summary.md")
                + " is a folder, expected a file");
        assertEquals(rows.size() - 1, Files.readAllLines(results).size(), "no match was played");
    }

    @Test
    void trainOverlapsTheRetrainingUnlessInLockstepAndThreadsChangeNothing() throws IOException {
        String[] base = {"train", "--variant", "proposed", "--matches", "3", "--minutes", "0.5", "--quiet"};
        Path one = tmp.resolve("one");
        Path two = tmp.resolve("two");
        Path lock = tmp.resolve("lock");
        CliRunner a = CliRunner.run(concat(base, "--threads", "1", "--model", one.toString()));
        CliRunner b = CliRunner.run(concat(base, "--threads", "2", "--model", two.toString()));
        CliRunner c = CliRunner.run(concat(base, "--lockstep", "--model", lock.toString()));
        for (CliRunner r : new CliRunner[] {a, b, c}) {
            assertEquals(0, r.code, r.err);
        }
        assertTrue(a.out.contains("waiting for the networks") && a.out.contains("beside the matches"), a.out);
        assertTrue(c.out.contains("(transfer") && !c.out.contains("beside the matches"), c.out);
        assertSameFiles(one, two);
        // Overlapped, the second match plays the untrained team while the first retraining runs;
        // in lockstep it plays the new networks, so the experience and the networks differ.
        String net = "network-9.txt";
        assertFalse(Files.readString(one.resolve(net)).equals(Files.readString(lock.resolve(net))));
    }

    @Test
    void inLockstepTrainingInTwoRunsGivesTheModelOfOne() throws IOException {
        String[] base = {"train", "--variant", "proposed", "--minutes", "0.5", "--quiet", "--lockstep"};
        Path whole = tmp.resolve("whole");
        Path parts = tmp.resolve("parts");
        assertEquals(0, CliRunner.run(concat(base, "--matches", "3", "--model", whole.toString())).code);
        assertEquals(0, CliRunner.run(concat(base, "--matches", "2", "--model", parts.toString())).code);
        assertEquals(0, CliRunner.run(concat(base, "--matches", "1", "--model", parts.toString())).code);
        assertSameFiles(whole, parts);
    }

    /** Every file of folder a is in b with the same bytes, and b has no others. */
    private static void assertSameFiles(Path a, Path b) throws IOException {
        List<String> names;
        try (java.util.stream.Stream<Path> files = Files.list(a)) {
            names = files.map(f -> f.getFileName().toString()).sorted().toList();
        }
        try (java.util.stream.Stream<Path> files = Files.list(b)) {
            assertEquals(names, files.map(f -> f.getFileName().toString()).sorted().toList());
        }
        assertTrue(names.contains("network-9.txt") && names.contains("experience-9.csv"), names.toString());
        for (String n : names) {
            assertTrue(java.util.Arrays.equals(Files.readAllBytes(a.resolve(n)), Files.readAllBytes(b.resolve(n))), n);
        }
    }

    private static String[] concat(String[] a, String... b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    @Test
    void evaluatePolicies() {
        CliRunner r = CliRunner.run("evaluate", "--policy", "random", "--matches", "2", "--minutes", "0.5");
        assertEquals(0, r.code, r.err);
        assertTrue(r.out.strip().lines().reduce((x, y) -> y).orElse("").startsWith("wins "), "the last line: " + r.out);
    }

    @Test
    void trainRefusesAModelFolderItCouldNotWriteBeforeTraining() throws IOException {
        Path file = Files.writeString(tmp.resolve("plain.txt"), "x\n");
        // Named after the option: the early check's message (a failed save at the end names the file only).
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "proposed", "--matches", "30",
                "--model", file.resolve("m").toString()), "--model: cannot write");
    }

    @Test
    void trainLogsALinePerMatchWhenStderrIsNoTerminalAndNoneWhenQuiet() {
        Path m = tmp.resolve("logged");
        CliRunner t = CliRunner.run("train", "--variant", "plain", "--matches", "2", "--minutes", "0.25", "--model",
                m.toString());
        assertEquals(0, t.code, t.err);
        List<String> lines = t.err.lines().toList();
        assertEquals(2, lines.size(), t.err);
        // After the first match, no estimate yet: its pace is measured from there.
        assertTrue(lines.get(0).matches("progress: 50% done, \\d+ s elapsed, time left not known yet: train plain: match 1/2,"
                + " goals \\d+-\\d+, knowledge \\d+"), lines.get(0));
        assertTrue(lines.get(1).matches("progress: 100% done, \\d+ s elapsed, finishing: train plain: match 2/2, .*"),
                lines.get(1));
        assertFalse(t.err.contains("interrupted"), "a run that ends says nothing of an interruption");
        CliRunner q = CliRunner.run("train", "--variant", "plain", "--matches", "1", "--minutes", "0.25", "--model",
                m.toString(), "--quiet");
        assertEquals(0, q.code, q.err);
        assertEquals("", q.err);
    }

    @Test
    void aContinuedTrainOfAnotherVariantOrSeedIsRefusedFromTheManifestWithoutLoading() throws IOException {
        Path m = tmp.resolve("plain-model");
        CliRunner t = CliRunner.run("train", "--variant", "plain", "--matches", "1", "--minutes", "0.25", "--model",
                m.toString(), "--quiet");
        assertEquals(0, t.code, t.err);
        // An experience file that would not load: the refusals below come before any load would.
        Files.writeString(m.resolve("experience-9.csv"), "not an experience file\n");
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "proposed", "--matches", "1",
                "--model", m.toString()), "--model: " + m + " holds a plain model, not proposed");
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "1", "--seed", "2",
                "--model", m.toString()), "--seed: " + m + " was trained with --seed 1");
        // The same variant and seed do load it, and find the damage.
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "1",
                "--model", m.toString(), "--quiet"), "experience-9.csv");
    }

    @Test
    void trainRefusesAFolderOfOtherFiles() throws IOException {
        Path sheets = Files.createDirectories(tmp.resolve("sheets"));
        Files.writeString(sheets.resolve("home.csv"), "keep me\n");
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "1", "--minutes",
                "0.25", "--model", sheets.toString(), "--quiet"), "is not empty and holds no model");
        assertEquals("keep me\n", Files.readString(sheets.resolve("home.csv")));
    }

    @Test
    void trainTakesAFolderHoldingOnlyTheLeftoversOfAFailedFirstSave() throws IOException {
        Path m = Files.createDirectories(tmp.resolve("left"));
        Files.writeString(m.resolve(".experience-2.csv.new"), "half a file");
        CliRunner r = CliRunner.run("train", "--variant", "plain", "--matches", "1", "--minutes", "0.25", "--model",
                m.toString(), "--quiet");
        assertEquals(0, r.code, r.err);
        assertTrue(Files.isRegularFile(m.resolve("manifest.properties")));
        assertTrue(Files.notExists(m.resolve(".experience-2.csv.new")), "the leftover is cleared");
    }

    @Test
    void badModelsAreOneLine() throws IOException {
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", tmp.resolve("none").toString()), "none");
        Path empty = Files.createDirectories(tmp.resolve("empty"));
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", empty.toString()), "manifest.properties");
        Path m = tmp.resolve("m");
        assertEquals(0, CliRunner.run("train", "--variant", "proposed", "--matches", "1", "--minutes", "0.25",
                "--model", m.toString(), "--quiet").code);
        // A truncated experience file.
        Path exp = m.resolve("experience-9.csv");
        String text = Files.readString(exp);
        // Cut in the middle of a row, just after a comma, as an interrupted copy would.
        Files.writeString(exp, text.substring(0, text.lastIndexOf(',', text.length() / 2) + 1));
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", m.toString()), "experience-9.csv");
        Files.writeString(exp, text);
        // A hand-edited network file, one of other dimensions, and a newer format version.
        Path net = m.resolve("network-9.txt");
        List<String> lines = Files.readAllLines(net, StandardCharsets.UTF_8);
        Files.write(net, List.of(lines.get(0), lines.get(1)));
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", m.toString()), "network-9.txt");
        List<String> other = new java.util.ArrayList<>(lines);
        other.set(0, "qsoccer-network 1 35 20 28");
        Files.write(net, other);
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", m.toString()), "network-9.txt");
        other.set(0, "qsoccer-network 9 35 35 28");
        Files.write(net, other);
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", m.toString()), "network-9.txt");
        Files.write(net, lines);
        Path manifest = m.resolve("manifest.properties");
        String mf = Files.readString(manifest);
        Files.writeString(manifest, mf.replace("format_version=1", "format_version=7"));
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--model", m.toString()), "newer");
    }

    @Test
    void badArguments() throws IOException {
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "best", "--model", "x"), "--variant");
        MatchCommandTest.expectUserError(CliRunner.run("train", "--model", "x"), "--variant");
        MatchCommandTest.expectUserError(CliRunner.run("train", "--variant", "plain", "--matches", "0", "--model", "x"),
                "--matches");
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--policy", "rule", "--model", "x"), "exactly one");
        MatchCommandTest.expectUserError(CliRunner.run("evaluate", "--policy", "clever"), "--policy");
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--variants", "proposed,magic"), "--variants");
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--seeds", "0"), "--seeds");
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--blocks", "-2"), "--blocks");
        Path file = Files.writeString(tmp.resolve("f"), "x");
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--quick", "--out", file.toString()), "is a file");
        assertEquals("x", Files.readString(file));
    }

    @Test
    void tinyExperimentWritesEverything() throws IOException {
        Path out = tmp.resolve("exp");
        CliRunner r = CliRunner.run("experiment", "--variants", "proposed,plain", "--seeds", "1", "--blocks", "1",
                "--train-per-block", "1", "--eval-matches", "1", "--minutes", "0.25", "--out", out.toString(), "--quiet");
        assertEquals(0, r.code, r.err);
        for (String f : new String[] {"results.csv", "learning-curve.png", "goal-difference.png", "knowledge.png", "summary.md"}) {
            assertTrue(Files.size(out.resolve(f)) > 0, f);
        }
        String summary = Files.readString(out.resolve("summary.md"));
        assertTrue(summary.contains("| proposed |"));
        assertTrue(summary.contains("(one seed: no interval)"), "one seed has no spread to take an interval of");
        assertTrue(Files.size(out.resolve("replays/proposed.qsr")) > 0, "one replay per variant is kept");
        assertEquals(0, CliRunner.run("render", out.resolve("replays/plain.qsr").toString(), "--at", "5", "--out",
                tmp.resolve("f.png").toString()).code);
        assertTrue(r.out.contains("proposed"), r.out);
        // Different arguments on the same folder are refused and leave it alone.
        String before = Files.readString(out.resolve("results.csv"));
        MatchCommandTest.expectUserError(CliRunner.run("experiment", "--variants", "plain", "--seeds", "1", "--blocks",
                "1", "--train-per-block", "1", "--eval-matches", "1", "--minutes", "0.25", "--out", out.toString()),
                "other arguments");
        assertEquals(before, Files.readString(out.resolve("results.csv")));
    }

    @Test
    void anExperimentAgainstALevelWithTheLadder() throws IOException {
        Path out = tmp.resolve("ladder");
        String[] args = {"experiment", "--variants", "plain", "--seeds", "1", "--blocks", "1", "--train-per-block", "1",
            "--eval-matches", "1", "--minutes", "0.25", "--opponent", "rule:easy", "--ladder", "--out", out.toString(),
            "--quiet"};
        CliRunner r = CliRunner.run(args);
        assertEquals(0, r.code, r.err);
        assertTrue(Files.size(out.resolve("ladder.png")) > 0);
        assertTrue(Files.readString(out.resolve("experiment.properties")).contains("\nopponent=rule:easy\nladder=true\n"));
        List<String> csv = Files.readAllLines(out.resolve("results.csv"));
        // Each of rule, random and plain against rule:easy (its own opponent), rule:medium and rule.
        assertEquals(1 + 3 * 3, csv.size(), String.join("\n", csv));
        assertTrue(csv.get(1).startsWith("rule,rule:easy,1,0,"), csv.get(1));
        assertTrue(csv.stream().anyMatch(l -> l.startsWith("plain,rule:medium,1,1,")), String.join("\n", csv));
        String summary = Files.readString(out.resolve("summary.md"));
        assertTrue(summary.contains("evaluated against `rule:easy`, the rule-based team with 80 % of its outfield"
                + " decisions made at random"), summary);
        assertTrue(summary.contains("| team | rule:easy | rule:medium | rule |"), summary);
        // The same folder with another opponent is another experiment.
        String before = Files.readString(out.resolve("results.csv"));
        args[args.length - 5] = "rule:medium";
        MatchCommandTest.expectUserError(CliRunner.run(args), "other arguments (opponent=rule:easy there, rule:medium here");
        assertEquals(before, Files.readString(out.resolve("results.csv")));
    }
}
