package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The replay commands through the packaged jar, on a machine without a display, as a user runs them. */
class ReplayIT {
    @TempDir
    Path tmp;

    record Result(int code, String out, String err) {}

    Result jar(String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-jar");
        cmd.add(Path.of("target/qsoccer.jar").toAbsolutePath().toString());
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(tmp.toFile())
                .redirectOutput(tmp.resolve("out.txt").toFile()).redirectError(tmp.resolve("err.txt").toFile());
        // No display, whatever the machine has: render must not need one, view must say it does.
        pb.environment().remove("DISPLAY");
        Process p = pb.start();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "timed out");
        return new Result(p.exitValue(), Files.readString(tmp.resolve("out.txt")), Files.readString(tmp.resolve("err.txt")));
    }

    @Test
    void recordRenderExportAndRefuse() throws Exception {
        Result m = jar("match", "--seed", "3", "--minutes", "2", "--replay", "r.qsr");
        assertEquals(0, m.code, m.err);
        Result r = jar("render", "r.qsr", "--at", "60", "--out", "f.png", "--width", "640", "--height", "420");
        assertEquals(0, r.code, r.err);
        assertEquals(640, ImageIO.read(tmp.resolve("f.png").toFile()).getWidth());
        Result e = jar("export", "r.qsr", "--csv", "r.csv");
        assertEquals(0, e.code, e.err);
        assertEquals(1 + 1201 * 23, Files.readAllLines(tmp.resolve("r.csv")).size());

        Result v = jar("view", "r.qsr");
        assertEquals(2, v.code);
        assertTrue(v.err.strip().lines().count() == 1 && v.err.contains("display"), v.err);
        Files.write(tmp.resolve("cut.qsr"), java.util.Arrays.copyOf(Files.readAllBytes(tmp.resolve("r.qsr")), 100));
        Result bad = jar("render", "cut.qsr", "--at", "1", "--out", "g.png");
        assertEquals(2, bad.code);
        assertEquals("qsoccer render: cut.qsr: truncated: 100 bytes, the header promises "
                + (Files.size(tmp.resolve("r.qsr"))), bad.err.strip());
    }
}
