package qsoccer.nn;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import qsoccer.io.BadInputException;

/** The network file round-trips exactly and every bad file is refused with one clear line. */
class NetworkFileTest {
    @TempDir
    Path dir;

    private static Network trained(long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        Network net = new Network(35, 35, 28, rng);
        for (int i = 0; i < 2000; i++) {
            net.trainExample(rng.nextLong() & ((1L << 35) - 1), rng.nextInt(28), 0.5);
        }
        return net;
    }

    @Test
    void roundTripIsExact() throws IOException {
        Network net = trained(61);
        Path file = dir.resolve("network-1.txt");
        NetworkFile.write(net, file);
        Network back = NetworkFile.read(file, 35, 35, 28);
        assertTrue(back.sameWeights(net));
        SplittableRandom rng = new SplittableRandom(62);
        double[] a = new double[28];
        double[] b = new double[28];
        for (int t = 0; t < 500; t++) {
            long bits = rng.nextLong() & ((1L << 35) - 1);
            net.forwardBinary(bits, a);
            back.forwardBinary(bits, b);
            assertArrayEquals(a, b);
            int mask = rng.nextInt(1 << 28) | 1;
            assertEquals(net.bestAction(bits, mask), back.bestAction(bits, mask));
        }
        Path again = dir.resolve("again.txt");
        NetworkFile.write(back, again);
        assertArrayEquals(Files.readAllBytes(file), Files.readAllBytes(again));
    }

    @Test
    void layoutIsTheOneTheSpecDescribes() throws IOException {
        Network net = trained(63);
        Path file = dir.resolve("n.txt");
        NetworkFile.write(net, file);
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        assertEquals("qsoccer-network 1 35 35 28", lines.get(0));
        assertEquals(1 + 35 + 28, lines.size());
        double[][] hidden = net.hiddenRows();
        double[][] output = net.outputRows();
        for (int j = 0; j < 35; j++) {
            String[] f = lines.get(1 + j).split(" ", -1);
            assertEquals(36, f.length);
            assertEquals(Double.toString(net.hiddenBias(j)), f[0]);
            for (int i = 0; i < 35; i++) {
                assertEquals(Double.toString(hidden[j][i + 1]), f[i + 1]);
                assertEquals(net.hiddenWeight(j, i), Double.parseDouble(f[i + 1]));
            }
        }
        for (int k = 0; k < 28; k++) {
            String[] f = lines.get(36 + k).split(" ", -1);
            assertEquals(36, f.length);
            assertEquals(Double.toString(output[k][0]), f[0]);
            assertEquals(net.outputWeight(k, 34), Double.parseDouble(f[35]));
        }
        assertTrue(Files.readString(file).endsWith("\n"));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(1, s.count(), "no temporary file left behind");
        }
    }

    @Test
    void readsHandEditedSpacingAndTrailingBlankLines() throws IOException {
        Network net = trained(64);
        Path file = dir.resolve("n.txt");
        NetworkFile.write(net, file);
        String text = Files.readString(file).replace(" ", "  \t").replace("\n", "\r\n") + "\n  \n";
        Path edited = dir.resolve("edited.txt");
        Files.writeString(edited, text);
        assertTrue(NetworkFile.read(edited, 35, 35, 28).sameWeights(net));
    }

    /** A bad variant of a valid 3-2-2 network file and what its message must say. */
    static Stream<Arguments> badFiles() {
        String h1 = "0.5 1.0 -2.0 3.0\n";
        String h2 = "-0.25 0.5 0.125 1.0E-5\n";
        String o1 = "0.1 0.2 0.3\n";
        String o2 = "-0.1 -0.2 -0.3\n";
        String body = h1 + h2 + o1 + o2;
        return Stream.of(
                Arguments.of("empty", "", "empty"),
                Arguments.of("blank", "\n\n", "empty"),
                Arguments.of("wrong magic", "qsoccer-net 1 3 2 2\n" + body, "not a network file"),
                Arguments.of("csv", "inputs,action\n" + body, "not a network file"),
                Arguments.of("newer", "qsoccer-network 2 3 2 2\n" + body,
                        "format version 2 is newer than this qsoccer reads (1)"),
                Arguments.of("bad version", "qsoccer-network one 3 2 2\n" + body, "line 1"),
                Arguments.of("no version", "qsoccer-network\n" + body, "line 1"),
                Arguments.of("short header", "qsoccer-network 1 3 2\n" + body, "line 1"),
                Arguments.of("other dims", "qsoccer-network 1 3 3 2\n" + body,
                        "network is 3-3-2 (inputs-hidden-outputs), expected 3-2-2"),
                Arguments.of("non-integer dims", "qsoccer-network 1 3.0 2 2\n" + body, "line 1"),
                Arguments.of("truncated", "qsoccer-network 1 3 2 2\n" + h1 + h2 + o1,
                        "truncated: expected 5 lines, found 4"),
                Arguments.of("header only", "qsoccer-network 1 3 2 2\n", "truncated: expected 5 lines, found 1"),
                Arguments.of("too few", "qsoccer-network 1 3 2 2\n" + h1 + "-0.25 0.5 0.125\n" + o1 + o2,
                        "line 3: expected 4 numbers"),
                Arguments.of("too many", "qsoccer-network 1 3 2 2\n" + h1 + h2 + o1 + "1 2 3 4\n",
                        "line 5: expected 3 numbers"),
                Arguments.of("blank inside", "qsoccer-network 1 3 2 2\n" + h1 + "\n" + h2 + o1 + o2,
                        "line 3: expected 4 numbers"),
                Arguments.of("not a number", "qsoccer-network 1 3 2 2\n" + h1 + h2 + "0.1 abc 0.3\n" + o2,
                        "line 4, field 2: not a number: 'abc'"),
                Arguments.of("comma decimal", "qsoccer-network 1 3 2 2\n" + "0,5 1.0 -2.0 3.0\n" + h2 + o1 + o2,
                        "line 2, field 1: not a number"),
                Arguments.of("NaN", "qsoccer-network 1 3 2 2\n" + h1 + h2 + o1 + "-0.1 NaN -0.3\n",
                        "line 5, field 2: not a finite number: NaN"),
                Arguments.of("Infinity",
                        "qsoccer-network 1 3 2 2\n" + h1 + "-0.25 0.5 0.125 -Infinity\n" + o1 + o2,
                        "line 3, field 4: not a finite number"),
                Arguments.of("overflow", "qsoccer-network 1 3 2 2\n" + h1 + h2 + o1 + "-0.1 1e999 -0.3\n",
                        "line 5, field 2: not a finite number"),
                Arguments.of("extra line", "qsoccer-network 1 3 2 2\n" + body + "0 0 0\n",
                        "line 6: unexpected text"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("badFiles")
    void badFileIsRefusedWithOneLineNamingFileAndPlace(String name, String text, String expected)
            throws IOException {
        Path file = dir.resolve(name.replace(' ', '-') + ".txt");
        Files.writeString(file, text);
        BadInputException e = assertThrows(BadInputException.class, () -> NetworkFile.read(file, 3, 2, 2));
        String m = e.getMessage();
        assertTrue(m.startsWith(file.toString() + ": "), m);
        assertTrue(m.contains(expected), m);
        assertFalse(m.contains("\n") || m.contains("\r"), m);
        assertEquals(0, e.getStackTrace().length, "no stack trace");
    }

    @Test
    void theValidVariantOfThoseFilesReads() throws IOException {
        Path file = dir.resolve("ok.txt");
        Files.writeString(file, "qsoccer-network 1 3 2 2\n0.5 1.0 -2.0 3.0\n-0.25 0.5 0.125 1.0E-5\n"
                + "0.1 0.2 0.3\n-0.1 -0.2 -0.3\n");
        Network net = NetworkFile.read(file, 3, 2, 2);
        assertEquals(-2.0, net.hiddenWeight(0, 1));
        assertEquals(1.0E-5, net.hiddenWeight(1, 2));
        assertEquals(-0.1, net.outputBias(1));
        assertEquals(0.3, net.outputWeight(0, 1));
    }

    @Test
    void missingUnreadableAndBinaryFilesAreRefusedToo() throws IOException {
        List<Path> files = new ArrayList<>();
        files.add(dir.resolve("missing.txt"));
        Path folder = dir.resolve("folder");
        Files.createDirectory(folder);
        files.add(folder);
        Path binary = dir.resolve("binary.txt");
        Files.write(binary, new byte[] {(byte) 0xC3, (byte) 0x28, (byte) 0xFF, 0, 1, 2});
        files.add(binary);
        for (Path f : files) {
            BadInputException e = assertThrows(BadInputException.class, () -> NetworkFile.read(f, 35, 35, 28));
            assertTrue(e.getMessage().contains(f.toString()), e.getMessage());
            assertFalse(e.getMessage().contains("\n"), e.getMessage());
        }
        assertTrue(assertThrows(BadInputException.class, () -> NetworkFile.read(files.get(0), 35, 35, 28))
                .getMessage().contains("no such network file"));
    }
}
