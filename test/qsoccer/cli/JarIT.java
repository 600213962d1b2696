package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.action.Action;
import qsoccer.perception.Inputs;

/** End to end: the packaged jar, run with java -jar alone from another folder, as a user runs it. */
class JarIT {
    @TempDir
    Path tmp;

    record Result(int code, String out, String err) {}

    Result jar(String... args) throws IOException, InterruptedException {
        Path jar = Path.of("target/qsoccer.jar").toAbsolutePath();
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-jar");
        cmd.add(jar.toString());
        cmd.addAll(List.of(args));
        Path out = tmp.resolve("stdout.txt");
        Path err = tmp.resolve("stderr.txt");
        Process p = new ProcessBuilder(cmd).directory(tmp.toFile())
                .redirectOutput(out.toFile()).redirectError(err.toFile()).start();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "timed out");
        return new Result(p.exitValue(), Files.readString(out), Files.readString(err));
    }

    @Test
    void tenMinuteRandomMatchWithTrace() throws Exception {
        Result r = jar("match", "--home", "random", "--away", "random", "--seed", "1", "--minutes", "10",
                "--trace", "t.csv");
        assertEquals(0, r.code, r.err);
        List<String> lines = r.out.lines().toList();
        assertTrue(lines.stream().anyMatch(l -> l.startsWith("stat goals ")), r.out);
        assertTrue(lines.get(lines.size() - 1).matches("home \\d+ - \\d+ away"), r.out);
        List<String> rows = Files.readAllLines(tmp.resolve("t.csv"), StandardCharsets.UTF_8);
        assertEquals("time_s,team,number,role,inputs,action,policy", rows.get(0));
        assertTrue(rows.size() > 20_000, "rows " + rows.size());
        for (String row : rows.subList(1, rows.size())) {
            String[] f = row.split(",");
            long bits = Inputs.parse(f[4]);
            int roleBit = switch (f[3]) {
                case "GK" -> 32;
                case "DEF" -> 33;
                case "MID" -> 34;
                default -> 35;
            };
            for (int n = 32; n <= 35; n++) {
                assertEquals(n == roleBit, Inputs.get(bits, n), row);
            }
            assertTrue(Action.of(Integer.parseInt(f[5])).legal(Inputs.get(bits, Inputs.I_HAVE_BALL)), row);
        }
    }

    @Test
    void versionIsTheJarsManifestsWhichIsThePoms() throws Exception {
        String pom = Files.readString(Path.of("pom.xml"));
        java.util.regex.Matcher m = java.util.regex.Pattern
                .compile("<artifactId>qsoccer</artifactId>\\s*<version>([^<]+)</version>").matcher(pom);
        assertTrue(m.find(), "the pom's version");
        for (String word : new String[] {"--version", "version"}) {
            Result r = jar(word);
            assertEquals(0, r.code, r.err);
            assertEquals("qsoccer " + m.group(1) + "\n", r.out.replace("\r\n", "\n"));
            assertEquals("", r.err);
        }
    }

    @Test
    void anInterruptedTrainSaysWhatItLeaves() throws Exception {
        Path jar = Path.of("target/qsoccer.jar").toAbsolutePath();
        Path err = tmp.resolve("train-err.txt");
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                jar.toString(), "train", "--variant", "plain", "--matches", "500", "--minutes", "1", "--model", "m")
                .directory(tmp.toFile()).redirectOutput(tmp.resolve("train-out.txt").toFile())
                .redirectError(err.toFile()).start();
        // Stopped (SIGTERM) once it has logged a finished match.
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (!Files.readString(err).contains("progress: ") && System.nanoTime() < deadline && p.isAlive()) {
            Thread.sleep(50);
        }
        p.destroy();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "stopped");
        assertEquals(143, p.exitValue(), "killed by SIGTERM");
        List<String> lines = Files.readAllLines(err);
        assertTrue(lines.get(0).startsWith("progress: 0% done, "), lines.get(0));
        assertEquals("interrupted: no model was saved in m (train saves only after its last match); run the same"
                + " command again to start over", lines.get(lines.size() - 1));
        assertTrue(Files.notExists(tmp.resolve("m").resolve("manifest.properties")), "as it says");
    }

    @Test
    void anExperimentStoppedBySigintResumesToTheSameResults() throws Exception {
        List<String> args = List.of("experiment", "--variants", "plain", "--seeds", "2", "--blocks", "4",
                "--train-per-block", "2", "--eval-matches", "2", "--minutes", "1", "--threads", "1");
        List<String> whole = new ArrayList<>(args);
        whole.addAll(List.of("--out", "whole", "--quiet"));
        assertEquals(0, jar(whole.toArray(String[]::new)).code);
        Path jar = Path.of("target/qsoccer.jar").toAbsolutePath();
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-jar", jar.toString()));
        cmd.addAll(args);
        cmd.addAll(List.of("--out", "cut"));
        Path err = tmp.resolve("cut-err.txt");
        Process p = new ProcessBuilder(cmd).directory(tmp.toFile()).redirectOutput(tmp.resolve("cut-out.txt").toFile())
                .redirectError(err.toFile()).start();
        // Stopped (SIGINT, as Ctrl-C) once a learning block is in the log, half way or so.
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (!Files.readString(err).contains("block 2/4, evaluated") && System.nanoTime() < deadline
                && p.isAlive()) {
            Thread.sleep(20);
        }
        assertTrue(p.isAlive(), "still running when interrupted: " + Files.readString(err));
        assertEquals(0, new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).start().waitFor());
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "stopped");
        assertEquals(130, p.exitValue(), "ended by SIGINT");
        List<String> lines = Files.readAllLines(err);
        assertTrue(lines.stream().anyMatch(l -> l.startsWith("progress: ")), "progress lines in the log");
        assertEquals("interrupted: the finished blocks are saved in cut (results.csv, models/); run the same command"
                + " again to resume from them", lines.get(lines.size() - 1));
        Process again = new ProcessBuilder(cmd).directory(tmp.toFile())
                .redirectOutput(tmp.resolve("again-out.txt").toFile()).redirectError(tmp.resolve("again-err.txt")
                        .toFile()).start();
        assertTrue(again.waitFor(120, TimeUnit.SECONDS), "timed out");
        assertEquals(0, again.exitValue());
        String resumed = Files.readAllLines(tmp.resolve("again-err.txt")).get(0);
        assertTrue(resumed.matches("resuming: \\d of 6 jobs done, \\d+ of 12 results rows in cut"), resumed);
        assertEquals(-1L, Files.mismatch(tmp.resolve("whole/results.csv"), tmp.resolve("cut/results.csv")));
    }

    @Test
    void userErrorIsOneLineAndExitTwo() throws Exception {
        Result r = jar("match", "--minutes", "ten");
        assertEquals(2, r.code);
        assertEquals(1, r.err.strip().lines().count(), r.err);
        assertTrue(r.err.contains("--minutes"), r.err);
    }

    @Test
    void aPictureThatCannotBeWrittenIsOneLineToo() throws Exception {
        // A full disk: ImageIO once left a cached stream whose closer thread threw at exit.
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(Path.of("/dev/full")));
        assertEquals(0, jar("match", "--minutes", "0.2", "--replay", "r.qsr").code);
        Result r = jar("render", "r.qsr", "--at", "5", "--out", "/dev/full");
        assertEquals(2, r.code, r.err);
        assertEquals(1, r.err.strip().lines().count(), r.err);
        assertTrue(r.err.startsWith("qsoccer render: --out: cannot write /dev/full"), r.err);
    }

    @Test
    void resultsThatCannotReachStandardOutputAreNotASuccess() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(Path.of("/dev/full")));
        Path jar = Path.of("target/qsoccer.jar").toAbsolutePath();
        Path err = tmp.resolve("stderr.txt");
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                jar.toString(), "match", "--minutes", "0.2").directory(tmp.toFile())
                .redirectOutput(new java.io.File("/dev/full")).redirectError(err.toFile()).start();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "timed out");
        assertEquals(2, p.exitValue());
        assertEquals("qsoccer match: cannot write the output (standard output is closed or full)",
                Files.readString(err).strip());
    }

    @Test
    void helpListsCommands() throws Exception {
        Result r = jar("--help");
        assertEquals(0, r.code);
        assertTrue(r.out.contains("match"), r.out);
    }
}
