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

/** The match command: its output lines, and one clear line with exit code 2 for every user error. */
class MatchCommandTest {
    @TempDir
    Path tmp;

    @Test
    void printsStatLinesThenScore() {
        CliRunner r = CliRunner.run("match", "--home", "random", "--away", "random", "--seed", "1", "--minutes", "1");
        assertEquals(0, r.code, r.err);
        List<String> lines = r.out.lines().toList();
        for (String stat : new String[] {"goals", "shots", "shots_on_target", "passes_attempted",
            "passes_completed", "possession_pct", "tackles_won"}) {
            assertTrue(lines.stream().anyMatch(l -> l.matches("stat " + stat + " [0-9.]+ [0-9.]+")), stat + "\n" + r.out);
        }
        String last = lines.get(lines.size() - 1);
        assertTrue(last.matches("home \\d+ - \\d+ away"), last);
        // The score line agrees with the goals stat.
        String goals = lines.stream().filter(l -> l.startsWith("stat goals ")).findFirst().orElseThrow();
        String[] g = goals.split(" ");
        assertEquals("home " + g[2] + " - " + g[3] + " away", last);
    }

    @Test
    void versionIsOneLineAndTheHelpSaysHowToAsk() {
        // Run from compiled classes there is no jar manifest (JarIT checks the jar's version).
        for (String word : new String[] {"--version", "version"}) {
            CliRunner r = CliRunner.run(word);
            assertEquals(0, r.code, r.err);
            assertEquals("qsoccer " + Main.version() + "\n", r.out.replace("\r\n", "\n"));
            assertEquals("", r.err);
        }
        assertTrue(Main.version().contains("not run from the jar"), Main.version());
        assertTrue(CliRunner.run("--help").out.contains("qsoccer --version"));
        CliRunner extra = CliRunner.run("--version", "match");
        assertEquals(2, extra.code);
        assertTrue(extra.oneErrorLine(), extra.err);
    }

    @Test
    void aValueWithANewlineStillGivesOneLine() {
        CliRunner r = CliRunner.run("match", "--seed", "1\n2");
        assertEquals(2, r.code);
        assertEquals(1, r.err.lines().count(), r.err);
        assertTrue(r.err.contains("\"1\\n2\""), r.err);
        assertEquals("a\\u202eb\\u200bc", qsoccer.io.Messages.oneLine("a\u202eb\u200bc"), "format characters are escaped too");
        assertEquals("qsoccer: unknown command \"ma\\u0007tch\" (see qsoccer --help)", qsoccer.io.Messages.oneLine(
                "qsoccer: unknown command \"ma\u0007tch\" (see qsoccer --help)"));
    }

    @Test
    void aPathTheSystemCannotNameIsTheUsersError() {
        // A NUL byte names no file on any system; an accented name under LC_ALL=C fails the same way.
        for (String[] args : new String[][] {
            {"match", "--trace", "a\0b.csv"}, {"match", "--home", "m\0"}, {"match", "--away-sheet", "s\0.csv"},
            {"view", "r\0.qsr"}, {"export", "r\0.qsr", "--csv", "x.csv"}, {"experiment", "--out", "o\0"}}) {
            CliRunner r = CliRunner.run(args);
            assertEquals(2, r.code, String.join(" ", args) + ": " + r.err);
            assertEquals(1, r.err.lines().count(), r.err);
            assertTrue(r.err.contains("not a usable file name here"), r.err);
        }
    }

    @Test
    void refusesToWriteIntoTheModelFolderItPlays() throws IOException {
        Path model = Files.createDirectories(tmp.resolve("m"));
        Files.writeString(model.resolve("manifest.properties"), "keep me");
        for (String option : new String[] {"--replay", "--trace"}) {
            CliRunner r = CliRunner.run("match", "--home", model.toString(), option,
                    model.resolve("manifest.properties").toString(), "--minutes", "0.1");
            assertEquals(2, r.code, r.err);
            assertTrue(r.err.contains(option + ": " + model.resolve("manifest.properties") + " is inside the --home model folder"),
                    r.err);
        }
        assertEquals("keep me", Files.readString(model.resolve("manifest.properties")));
    }

    @Test
    void sameSeedSameOutput() {
        CliRunner a = CliRunner.run("match", "--seed", "4", "--minutes", "1");
        CliRunner b = CliRunner.run("match", "--seed", "4", "--minutes", "1");
        assertEquals(a.out, b.out);
    }

    @Test
    void traceFileIsWritten() throws IOException {
        Path t = tmp.resolve("t.csv");
        CliRunner r = CliRunner.run("match", "--home", "random", "--away", "random", "--minutes", "0.5",
                "--trace", t.toString());
        assertEquals(0, r.code, r.err);
        List<String> rows = Files.readAllLines(t, StandardCharsets.UTF_8);
        assertEquals("time_s,team,number,role,inputs,action,policy", rows.get(0));
        assertTrue(rows.size() > 100);
        assertTrue(rows.get(1).matches("0\\.00,(home|away),\\d+,(GK|DEF|MID|ATT),[01]{35},\\d+,(rule|random)"), rows.get(1));
    }

    @Test
    void traceFileIsByteIdenticalForOneSeedAndDiffersForAnother() throws IOException {
        byte[][] files = new byte[3][];
        long[] seeds = {5, 5, 6};
        for (int i = 0; i < 3; i++) {
            Path t = tmp.resolve("t" + i + ".csv");
            CliRunner r = CliRunner.run("match", "--home", "random", "--away", "rule", "--minutes", "1",
                    "--seed", Long.toString(seeds[i]), "--trace", t.toString());
            assertEquals(0, r.code, r.err);
            files[i] = Files.readAllBytes(t);
        }
        assertTrue(files[0].length > 10_000);
        assertTrue(java.util.Arrays.equals(files[0], files[1]), "the same seed writes the same bytes");
        assertFalse(java.util.Arrays.equals(files[0], files[2]), "another seed another trace");
    }

    @Test
    void aWriteThatFailsLateStillNamesTheOption() {
        // Files in /proc pass the early check (it leaves special files alone) and fail on writing.
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")));
        expectUserError(CliRunner.run("match", "--minutes", "0.1", "--trace", "/proc/no-such-dir/t.csv"),
                "--trace: cannot write /proc/no-such-dir/t.csv");
        expectUserError(CliRunner.run("match", "--minutes", "0.1", "--replay", "/proc/no-such-dir/r.qsr"),
                "--replay: ");
        expectUserError(CliRunner.run("experiment", "--quick", "--quiet", "--out", "/proc/no-such-dir/x"),
                "--out: cannot write /proc/no-such-dir/x/experiment.properties");
    }

    @Test
    void unknownOptionAndBadValues() {
        expectUserError(CliRunner.run("match", "--bogus", "1"), "--bogus");
        expectUserError(CliRunner.run("match", "--seed", "abc"), "--seed");
        expectUserError(CliRunner.run("match", "--minutes", "-3"), "--minutes");
        expectUserError(CliRunner.run("match", "--minutes", "0"), "--minutes");
        expectUserError(CliRunner.run("match", "--minutes"), "--minutes");
        expectUserError(CliRunner.run("match", "--home", "nonsense"), "--home");
        expectUserError(CliRunner.run("match", "stray"), "stray");
        expectUserError(CliRunner.run("nosuchcommand"), "nosuchcommand");
        expectUserError(CliRunner.run("match", "--trace", tmp.toString()), "--trace");
        // A value left out before the next option is not taken for a file named "--quiet".
        expectUserError(CliRunner.run("match", "--trace", "--quiet"), "--trace needs a value");
        expectUserError(CliRunner.run("match", "--replay", "--seed", "3"), "--replay needs a value");
        expectUserError(CliRunner.run("match", "--quiet", "--quiet"), "--quiet is given twice");
        expectUserError(CliRunner.run("match", "--minutes", "1e-9"), "--minutes: must be at least one time step");
        expectUserError(CliRunner.run("match", "--home", ""), "--home: expected random, rule, rule:easy, rule:medium, rule:hard or rule:P with P a share in [0, 1], or a model folder; got \"\"");
        expectUserError(CliRunner.run("experiment", "--out", "", "--quick"), "--out: empty folder name");
        expectUserError(CliRunner.run("experiment", "--variants", "plain,", "--quick"), "empty name in \"plain,\"");
        expectUserError(CliRunner.run("train", "--variant", "decompose+decompose", "--model", "x"), "names decompose twice");
    }

    @Test
    void badTeamSheetsNameFileLineAndColumn() throws IOException {
        List<String> good = Files.readAllLines(Path.of("data/teams/home.csv"), StandardCharsets.UTF_8);
        // Skill 0 and 21 on the GK row (file line 2), first skill column (4).
        for (String bad : new String[] {"0", "21"}) {
            List<String> rows = new java.util.ArrayList<>(good);
            String[] f = rows.get(1).split(",");
            f[3] = bad;
            rows.set(1, String.join(",", f));
            Path p = write("skill" + bad + ".csv", rows);
            CliRunner r = CliRunner.run("match", "--home-sheet", p.toString(), "--minutes", "1");
            expectUserError(r, p.toString());
            assertTrue(r.err.contains(":2:") && r.err.contains("column 4"), r.err);
        }
        // A missing column on line 3.
        List<String> rows = new java.util.ArrayList<>(good);
        rows.set(2, rows.get(2).substring(0, rows.get(2).lastIndexOf(',')));
        Path p = write("missing.csv", rows);
        CliRunner r = CliRunner.run("match", "--away-sheet", p.toString(), "--minutes", "1");
        expectUserError(r, p.toString());
        assertTrue(r.err.contains(":3:"), r.err);
        // Two keepers.
        rows = new java.util.ArrayList<>(good);
        rows.set(2, rows.get(2).replace(",DEF,", ",GK,"));
        p = write("keepers.csv", rows);
        r = CliRunner.run("match", "--home-sheet", p.toString(), "--minutes", "1");
        expectUserError(r, p.toString());
        assertTrue(r.err.contains("goalkeeper"), r.err);
        // No such file.
        r = CliRunner.run("match", "--home-sheet", tmp.resolve("nope.csv").toString());
        expectUserError(r, "nope.csv");
    }

    private Path write(String name, List<String> rows) throws IOException {
        Path p = tmp.resolve(name);
        Files.write(p, rows, StandardCharsets.UTF_8);
        return p;
    }

    @Test
    void anOutputThatCannotBeWrittenIsRefusedBeforeTheMatch() throws IOException {
        Path file = Files.writeString(tmp.resolve("plain.txt"), "x\n");
        // Named after the option: the check before the match (a failed write after it names the file only).
        expectUserError(CliRunner.run("match", "--minutes", "90", "--trace", file.resolve("t.csv").toString()),
                "--trace: cannot write");
        CliRunner replay = CliRunner.run("match", "--minutes", "90", "--replay", file.resolve("sub/r.qsr").toString());
        expectUserError(replay, "--replay: cannot write");
        assertTrue(replay.err.contains("is a file, not a folder"), replay.err);
        assertFalse(Files.exists(tmp.resolve("plain.txt/sub")));
    }

    static void expectUserError(CliRunner r, String mention) {
        assertEquals(2, r.code, "exit code; stderr: " + r.err);
        assertTrue(r.oneErrorLine(), "one line on stderr: [" + r.err + "]");
        assertTrue(r.err.contains(mention), "stderr names " + mention + ": " + r.err);
        assertFalse(r.err.contains("Exception") || r.err.contains("\tat "), "no stack trace: " + r.err);
    }
}
