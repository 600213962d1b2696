package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import qsoccer.io.BadInputException;

/** The experience CSV round-trips bit for bit and refuses bad files with one precise line. */
class ExperienceFileTest {
    static final String ZEROS = "00000000000000000000000000000000000";
    static final String ROW = "10000000000000000000000000000000001,3,2,45.5";

    @TempDir
    Path dir;

    @Test
    void roundTripIsBitIdenticalAndDeterministic() throws IOException {
        SplittableRandom rng = new SplittableRandom(42);
        QTable t = new QTable();
        for (int i = 0; i < 3000; i++) {
            double r = switch (i % 5) {
                case 0 -> rng.nextDouble() * 100;
                case 1 -> rng.nextDouble() * 1e-300;
                case 2 -> -rng.nextDouble() * 1e12;
                case 3 -> rng.nextInt(11) * 10.0;
                default -> i % 2 == 0 ? -0.0 : Double.MIN_VALUE;
            };
            t.put(rng.nextLong(1L << 35), 1 + rng.nextInt(28), 1 + rng.nextInt(ExperienceFile.MAX_FREQUENCY), r);
        }
        Path f = dir.resolve(ExperienceFile.fileName(7));
        ExperienceFile.write(t, f);
        QTable back = ExperienceFile.read(f);
        assertEquals(t.size(), back.size());
        List<Datum> a = t.data();
        List<Datum> b = back.data();
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.get(i).inputs(), b.get(i).inputs());
            assertEquals(a.get(i).action(), b.get(i).action());
            assertEquals(a.get(i).frequency(), b.get(i).frequency());
            assertEquals(Double.doubleToRawLongBits(a.get(i).averageReward()),
                    Double.doubleToRawLongBits(b.get(i).averageReward()));
        }
        Path g = dir.resolve("experience-8.csv");
        ExperienceFile.write(back, g);
        assertArrayEquals(Files.readAllBytes(f), Files.readAllBytes(g), "same data, same bytes");

        List<String> lines = Files.readAllLines(f);
        assertEquals(ExperienceFile.HEADER, lines.get(0));
        List<String> rows = lines.subList(1, lines.size());
        for (int i = 1; i < rows.size(); i++) {
            String[] p = rows.get(i - 1).split(",");
            String[] q = rows.get(i).split(",");
            int c = p[0].compareTo(q[0]);
            assertTrue(c < 0 || c == 0 && Integer.parseInt(p[1]) < Integer.parseInt(q[1]), "sorted at row " + i);
        }
    }

    @Test
    void readsAHandWrittenFileInAnyRowOrder() throws IOException {
        Path f = dir.resolve("experience-1.csv");
        Files.writeString(f, ExperienceFile.HEADER + "\n" + ROW + "\n" + ZEROS + ",28,1,-1e3\n");
        QTable t = ExperienceFile.read(f);
        assertEquals(2, t.size());
        assertEquals(45.5, t.q(1L | 1L << 34, 3));
        assertEquals(2, t.visits(1L | 1L << 34, 3));
        assertEquals(-1000.0, t.q(0, 28));
    }

    @Test
    void refusesAFileCutInTheMiddleOfItsLastLine() throws IOException {
        // Every file qsoccer writes ends with a line end; "-1e3" cut from "-1e30" would parse.
        Path f = dir.resolve("experience-1.csv");
        Files.writeString(f, ExperienceFile.HEADER + "\n" + ROW + "\n" + ZEROS + ",28,1,-1e3");
        BadInputException e = assertThrows(BadInputException.class, () -> ExperienceFile.read(f));
        assertTrue(e.getMessage().contains("has no line end, so the file looks truncated"), e.getMessage());
    }

    @Test
    void refusesAFrequencyBeyondTheCap() throws IOException {
        Path f = dir.resolve("experience-1.csv");
        Files.writeString(f, ExperienceFile.HEADER + "\n" + ZEROS + ",28," + (ExperienceFile.MAX_FREQUENCY + 1L) + ",1.0\n");
        BadInputException e = assertThrows(BadInputException.class, () -> ExperienceFile.read(f));
        assertTrue(e.getMessage().contains("line 2, column 3 (frequency)"), e.getMessage());
    }

    @Test
    void acceptsCrlfAndAByteOrderMark() throws IOException {
        Path f = dir.resolve("experience-2.csv");
        byte[] bom = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};
        byte[] body = (ExperienceFile.HEADER + "\r\n" + ROW + "\r\n").getBytes(StandardCharsets.US_ASCII);
        byte[] all = new byte[bom.length + body.length];
        System.arraycopy(bom, 0, all, 0, bom.length);
        System.arraycopy(body, 0, all, bom.length, body.length);
        Files.write(f, all);
        assertEquals(1, ExperienceFile.read(f).size());
    }

    @Test
    void emptyTableIsJustTheHeader() throws IOException {
        Path f = dir.resolve("experience-0.csv");
        ExperienceFile.write(new QTable(), f);
        assertEquals(ExperienceFile.HEADER + "\n", Files.readString(f));
        assertEquals(0, ExperienceFile.read(f).size());
    }

    @Test
    void blankLinesAtTheEndAreNothing() throws IOException {
        Path f = dir.resolve("experience-4.csv");
        Files.writeString(f, ExperienceFile.HEADER + "\n" + ROW + "\n\n \t\n");
        assertEquals(1, ExperienceFile.read(f).size());
        Files.writeString(f, ExperienceFile.HEADER + "\n\n");
        assertEquals(0, ExperienceFile.read(f).size());
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("experience-9.csv");
        BadInputException e = assertThrows(BadInputException.class, () -> ExperienceFile.read(f));
        assertEquals("cannot read " + f + ": no such file", e.getMessage());
    }

    /** Each case: the file's text (| for a newline), the expected line, and the expected message tail. */
    @ParameterizedTest(name = "{2}")
    @CsvSource(delimiter = ';', quoteCharacter = '"', value = {
        "; 1, column 1; the file is empty",
        "inputs,action,frequency|; 1, column 4; header column should be avg_reward, found nothing",
        "inputs,act,frequency,avg_reward|; 1, column 2; header column should be action, found 'act'",
        "inputs,action,frequency,avg_reward,x|; 1, column 5; unexpected header column 'x'",
        "H|" + ROW + "|10000000000000000000000000000000001,3|; 3, column 3; missing frequency (expected 4 columns, found 2)",
        "H|" + ROW + ",9|; 2, column 5; unexpected extra column (expected 4 columns, found 5)",
        "H||" + ROW + "|; 2, column 1; empty line",
        "H|" + ROW + "|||" + ZEROS + ",3,2,1.0|; 3, column 1; empty line",
        "H|1000000000000000000000000000000000,3,2,1.0|; 2, column 1 (inputs); expected 35 characters of 0 and 1, found 34",
        "H|10000000000000000000000000000000002,3,2,1.0|; 2, column 1 (inputs); character 35 is '2', expected 0 or 1",
        "H|" + ZEROS + ",0,2,1.0|; 2, column 2 (action); '0' is not an action 1-28",
        "H|" + ZEROS + ",29,2,1.0|; 2, column 2 (action); '29' is not an action 1-28",
        "H|" + ZEROS + ",x,2,1.0|; 2, column 2 (action); 'x' is not an action 1-28",
        "H|" + ZEROS + ",3,0,1.0|; 2, column 3 (frequency); '0' is not a positive integer",
        "H|" + ZEROS + ",3,-2,1.0|; 2, column 3 (frequency); '-2' is not a positive integer",
        "H|" + ZEROS + ",3,2.5,1.0|; 2, column 3 (frequency); '2.5' is not a positive integer",
        "H|" + ZEROS + ",3,2147483648,1.0|; 2, column 3 (frequency); '2147483648' is not a positive integer",
        "H|" + ZEROS + ",3,2,NaN|; 2, column 4 (avg_reward); 'NaN' is not a finite number",
        "H|" + ZEROS + ",3,2,Infinity|; 2, column 4 (avg_reward); 'Infinity' is not a finite number",
        "H|" + ZEROS + ",3,2,1e999|; 2, column 4 (avg_reward); '1e999' is not a finite number",
        "H|" + ZEROS + ",3,2,|; 2, column 4 (avg_reward); '' is not a finite number",
        "H|" + ZEROS + ",3,2, 1.0|; 2, column 4 (avg_reward); ' 1.0' is not a finite number",
        "H|" + ZEROS + ",3,2,0x1p3|; 2, column 4 (avg_reward); '0x1p3' is not a finite number",
        "H|" + ZEROS + ",3,2,1e|; 2, column 4 (avg_reward); '1e' is not a finite number",
        "H|" + ROW + "|" + ZEROS + ",3,1,1.0|" + ROW + "|; 4, columns 1-2; duplicate row for inputs"
                + " 10000000000000000000000000000000001 and action 3 (first at line 2)",
        "H|" + ZEROS + ",3,2,4|" + ZEROS + ",3,2,--4|; 3, column 4 (avg_reward); '--4' is not a finite number",
        "H|" + ROW + "|" + ZEROS + ",1|; 3, column 3; missing frequency",
        "H|" + ZEROS + ",3,2,1.0|" + "00000000000000000\u00e90000000000000000,3,2,1.0|; 3, column 1 (inputs); character 18 is",
    })
    void refusals(String text, String line, String tail) throws IOException {
        Path f = dir.resolve("experience-3.csv");
        String body = text == null ? "" : text.replace("H|", ExperienceFile.HEADER + "|").replace('|', '\n');
        Files.write(f, body.getBytes(StandardCharsets.UTF_8));
        BadInputException e = assertThrows(BadInputException.class, () -> ExperienceFile.read(f));
        String m = e.getMessage();
        assertTrue(m.startsWith(f + " line " + line.trim() + ": " + tail.trim()), m);
        assertFalse(m.contains("\n") || m.contains("\r"), "one line: " + m);
    }
}
