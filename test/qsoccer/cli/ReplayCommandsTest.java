package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.replay.Frame;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayReader;
import qsoccer.view.Viewer;

/** match --replay, render and export end to end, and one clear line with exit code 2 for every bad file. */
class ReplayCommandsTest {
    @TempDir
    static Path dir;
    static Path replay;
    static CliRunner recorded;

    @BeforeAll
    static void recordTenMinutes() {
        // Settle this JVM's headless state from the environment now: render, run in-process
        // below, would otherwise make it headless for good and skip the viewer's smoke test.
        GraphicsEnvironment.isHeadless();
        replay = dir.resolve("r.qsr");
        recorded = CliRunner.run("match", "--home", "rule", "--away", "rule", "--seed", "3", "--minutes", "10",
                "--replay", replay.toString());
        assertEquals(0, recorded.code, recorded.err);
    }

    @Test
    void recordingDoesNotChangeTheResultOfASeed() {
        CliRunner plain = CliRunner.run("match", "--home", "rule", "--away", "rule", "--seed", "3", "--minutes", "10");
        assertEquals(plain.out, recorded.out);
        assertTrue(Files.isRegularFile(replay));
    }

    @Test
    void renderDrawsTheMatchAtThatMoment() throws IOException {
        Path png = dir.resolve("f.png");
        CliRunner r = CliRunner.run("render", replay.toString(), "--at", "120", "--out", png.toString());
        assertEquals(0, r.code, r.err);
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(1280, img.getWidth());
        assertEquals(840, img.getHeight());
        int grass = 0;
        int red = 0;
        int blue = 0;
        for (int y = 0; y < img.getHeight(); y += 2) {
            for (int x = 0; x < img.getWidth(); x += 2) {
                int c = img.getRGB(x, y);
                int rr = c >> 16 & 0xFF;
                int gg = c >> 8 & 0xFF;
                int bb = c & 0xFF;
                if (gg > 110 && rr < 80 && bb < 80) {
                    grass++;
                }
                if (rr > 190 && gg < 70 && bb < 70) {
                    red++;
                }
                if (bb > 190 && rr < 60 && gg > 80 && gg < 120) {
                    blue++;
                }
            }
        }
        int pixels = img.getWidth() * img.getHeight() / 4;
        assertTrue(grass > pixels / 2, "mostly pitch: " + grass + " of " + pixels);
        assertTrue(red > 100 && blue > 100, "both teams' shirts: red " + red + ", blue " + blue);

        Path small = dir.resolve("small.png");
        r = CliRunner.run("render", replay.toString(), "--at", "0", "--out", small.toString(), "--width", "400",
                "--height", "260", "--zones", "--player", "home-7");
        assertEquals(0, r.code, r.err);
        assertEquals(400, ImageIO.read(small.toFile()).getWidth());
    }

    @Test
    void exportRowsAgreeWithTheReplay() throws IOException {
        Path csv = dir.resolve("r.csv");
        CliRunner r = CliRunner.run("export", replay.toString(), "--csv", csv.toString());
        assertEquals(0, r.code, r.err);
        List<String> rows = Files.readAllLines(csv, StandardCharsets.UTF_8);
        Replay rep = ReplayReader.read(replay);
        assertEquals("time_s,object,x,y,z,heading,action", rows.get(0));
        assertEquals(1 + rep.frameCount() * (1 + Match.PLAYERS), rows.size());
        Frame f = new Frame();
        int row = 1;
        for (int k = 0; k < rep.frameCount(); k++) {
            rep.frame(k, f);
            String t = String.format(Locale.ROOT, "%.2f", f.time);
            String[] b = rows.get(row++).split(",", -1);
            assertEquals(List.of(t, "ball"), List.of(b[0], b[1]));
            assertEquals(f.ballX, Double.parseDouble(b[2]), 0.005 + 1e-9);
            assertEquals(f.ballY, Double.parseDouble(b[3]), 0.005 + 1e-9);
            assertEquals(f.ballZ, Double.parseDouble(b[4]), 0.005 + 1e-9);
            assertEquals("", b[5]);
            assertEquals("", b[6]);
            for (int i = 0; i < Match.PLAYERS; i++) {
                String[] p = rows.get(row++).split(",", -1);
                assertEquals(7, p.length);
                assertEquals(t, p[0]);
                assertEquals(rep.info().label(i), p[1]);
                assertEquals(f.x[i], Double.parseDouble(p[2]), 0.005 + 1e-9);
                assertEquals(f.y[i], Double.parseDouble(p[3]), 0.005 + 1e-9);
                assertEquals("", p[4]);
                assertEquals(0, Angles.diff(Math.toRadians(Double.parseDouble(p[5])), f.heading[i]), 1e-4);
                assertEquals(f.action[i], Integer.parseInt(p[6]));
            }
        }
        assertTrue(rows.get(2).startsWith("0.00,home-"), rows.get(2));
    }

    @Test
    @org.junit.jupiter.api.Timeout(60)
    void aPipeInPlaceOfAReplayIsRefusedNotWaitedOn() throws Exception {
        Path fifo = dir.resolve("pipe.qsr");
        Process mk;
        try {
            mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        } catch (IOException e) {
            org.junit.jupiter.api.Assumptions.abort("no mkfifo here");
            return;
        }
        org.junit.jupiter.api.Assumptions.assumeTrue(mk.waitFor() == 0 && Files.exists(fifo), "mkfifo failed");
        CliRunner r = CliRunner.run("export", fifo.toString(), "--csv", dir.resolve("p.csv").toString());
        MatchCommandTest.expectUserError(r, fifo + ": not a regular file");
        Path sheet = dir.resolve("sheet.csv");
        new ProcessBuilder("mkfifo", sheet.toString()).start().waitFor();
        MatchCommandTest.expectUserError(CliRunner.run("match", "--home-sheet", sheet.toString(), "--minutes", "0.1"),
                sheet + ": not a regular file");
    }

    @Test
    void badReplayFilesAreOneLineAndExitTwo() throws IOException {
        byte[] good = Files.readAllBytes(replay);
        Path png = dir.resolve("bad.png");
        Path csv = dir.resolve("bad.csv");
        List<byte[]> bad = new java.util.ArrayList<>();
        for (int n : new int[] {0, 2, 10, 19, 20, 500, good.length / 3, good.length - 1}) {
            bad.add(Arrays.copyOf(good, n));
        }
        for (int i : new int[] {0, 5, 9, 13, 17, 25, good.length / 2, good.length - 2}) {
            byte[] b = good.clone();
            b[i] ^= 0x5A;
            bad.add(b);
        }
        byte[] future = good.clone();
        ByteBuffer.wrap(future).putInt(4, 99);
        bad.add(future);
        bad.add("not a replay at all".getBytes(StandardCharsets.UTF_8));
        for (int k = 0; k < bad.size(); k++) {
            Path f = dir.resolve("bad" + k + ".qsr");
            Files.write(f, bad.get(k));
            CliRunner r = CliRunner.run("render", f.toString(), "--at", "1", "--out", png.toString());
            MatchCommandTest.expectUserError(r, f.toString());
            CliRunner e = CliRunner.run("export", f.toString(), "--csv", csv.toString());
            MatchCommandTest.expectUserError(e, f.toString());
            CliRunner v = CliRunner.run("view", f.toString());
            MatchCommandTest.expectUserError(v, f.toString());
            // The viewer's loader says exactly what the commands print.
            assertEquals("qsoccer export: " + Viewer.load(f).error(), e.err.strip());
        }
        assertTrue(Files.notExists(png) && Files.notExists(csv), "nothing written from a bad replay");
        Path missing = dir.resolve("missing.qsr");
        CliRunner r = CliRunner.run("render", missing.toString(), "--at", "1", "--out", png.toString());
        MatchCommandTest.expectUserError(r, "no such file");
        MatchCommandTest.expectUserError(CliRunner.run("export", missing.toString(), "--csv", csv.toString()),
                "no such file");
        assertEquals(missing + ": no such file", Viewer.load(missing).error());
    }

    @Test
    void badOptions() throws IOException {
        String f = replay.toString();
        String png = dir.resolve("o.png").toString();
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "601", "--out", png), "outside the match");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "-1", "--out", png), "--at");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "soon", "--out", png), "--at");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--out", png), "--at");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3"), "--out");
        MatchCommandTest.expectUserError(CliRunner.run("render", "--at", "3", "--out", png), "which replay");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3", "--out", png, "--width", "5"), "--width");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3", "--out", png, "--player", "home-77"),
                "home-77");
        // A shirt number too large for any sheet is no player's, not "no player label".
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3", "--out", png, "--player",
                "home-99999999999"), "--player: home-99999999999: no number 99999999999 in the home team");
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3", "--out", "f.jpg"),
                "--out: f.jpg names a .jpg file; the picture is a PNG (name it .png)");
        MatchCommandTest.expectUserError(CliRunner.run("match", "--home-sheet", ""), "--home-sheet: empty file name");
        MatchCommandTest.expectUserError(CliRunner.run("match", "--seed", "\uff15"), "--seed: expected a whole number");
        MatchCommandTest.expectUserError(CliRunner.run("export", f), "--csv");
        MatchCommandTest.expectUserError(CliRunner.run("export", f, f, "--csv", "x.csv"), "unexpected argument");
        // An output that is the replay being read (or the trace of the same match) is refused unwritten.
        long size = replay.toFile().length();
        MatchCommandTest.expectUserError(CliRunner.run("render", f, "--at", "3", "--out", f),
                "--out: " + f + " is also the replay being read");
        MatchCommandTest.expectUserError(CliRunner.run("export", f, "--csv", dir.resolve(".").resolve("r.qsr").toString()),
                "is also the replay being read");
        assertEquals(size, replay.toFile().length());
        String same = dir.resolve("same.x").toString();
        MatchCommandTest.expectUserError(CliRunner.run("match", "--minutes", "0.1", "--trace", same, "--replay", same),
                "--replay: " + same + " is also the --trace file");
        MatchCommandTest.expectUserError(CliRunner.run("match", "--minutes", "0.1", "--home-sheet", same, "--trace", same),
                "--trace: " + same + " is also the --home-sheet file");
        // A link to a file not there yet names that file too.
        Path link = dir.resolve("link.x");
        Files.createSymbolicLink(link, Path.of("same.x"));
        MatchCommandTest.expectUserError(CliRunner.run("match", "--minutes", "0.1", "--trace", link.toString(), "--replay",
                same), "--replay: " + same + " is also the --trace file");
        assertTrue(Files.notExists(dir.resolve("same.x")), "nothing written");
        MatchCommandTest.expectUserError(CliRunner.run("watch", "--minutes", "zero"), "--minutes");
        MatchCommandTest.expectUserError(CliRunner.run("watch", "--home", "nonsense"), "--home");
    }

    @Test
    void withoutADisplayViewAndWatchSaySoInOneLine() {
        assumeTrue(GraphicsEnvironment.isHeadless(), "a display is present");
        MatchCommandTest.expectUserError(CliRunner.run("view", replay.toString()), "display");
        MatchCommandTest.expectUserError(CliRunner.run("watch", "--minutes", "1"), "display");
    }

    @Test
    void everyNewCommandHasHelp() {
        for (String c : new String[] {"view", "watch", "render", "export"}) {
            CliRunner r = CliRunner.run(c, "--help");
            assertEquals(0, r.code);
            assertTrue(r.out.startsWith("usage: " + c), r.out);
        }
        assertTrue(CliRunner.run("match", "--help").out.contains("--replay F.qsr"));
    }

    @Test
    void everyCommandsHelpMentionsQuiet() {
        for (Command c : Main.commands()) {
            CliRunner r = CliRunner.run(c.name(), "--help");
            assertEquals(0, r.code);
            assertTrue(r.out.contains("--quiet"), c.name() + ": " + r.out);
        }
    }

    @Test
    void noCommandIsAUserErrorThatNamesTheCommands() {
        CliRunner r = CliRunner.run();
        MatchCommandTest.expectUserError(r, "no command");
        for (Command c : Main.commands()) {
            assertTrue(r.err.contains(c.name()), r.err);
        }
        assertEquals("", r.out);
    }

    @Test
    void renderWithoutAReplayAsksForItFirst() {
        MatchCommandTest.expectUserError(CliRunner.run("render"), "which replay?");
        MatchCommandTest.expectUserError(CliRunner.run("render", "--at", "3"), "which replay?");
    }
}
