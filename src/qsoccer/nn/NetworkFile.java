package qsoccer.nn;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import qsoccer.io.AtomicFiles;
import qsoccer.io.LineEnds;
import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;

/**
 * Reads and writes the network text file: a header line {@code qsoccer-network 1 I H O}, then
 * one line {@code bias w_1 .. w_I} per hidden unit, then one line {@code bias w_1 .. w_H} per
 * output unit (output {@code k} is action {@code k+1}); sigmoid everywhere.
 *
 * <p>Numbers are written with {@link Double#toString} and read as decimals ({@link qsoccer.io.Numbers}),
 * which round-trip every double exactly. Fields are written separated by single spaces; on
 * reading any run of spaces or tabs separates them, and trailing blank lines are ignored, so a
 * file edited by hand or written by numpy still reads.
 */
public final class NetworkFile {
    /** The first word of the file. */
    public static final String MAGIC = "qsoccer-network";
    /** The format version this code writes and the newest it reads. */
    public static final int VERSION = 1;

    private NetworkFile() {}

    /** Writes {@code net} to {@code file} atomically (temporary sibling, then rename). */
    public static void write(Network net, Path file) {
        double[][] hiddenRows = net.hiddenRows();
        double[][] outputRows = net.outputRows();
        AtomicFiles.writeText(file, w -> {
            w.write(MAGIC + " " + VERSION + " " + net.inputs() + " " + net.hidden() + " " + net.outputs()
                    + "\n");
            StringBuilder line = new StringBuilder();
            for (double[][] rows : new double[][][] {hiddenRows, outputRows}) {
                for (double[] row : rows) {
                    line.setLength(0);
                    for (int i = 0; i < row.length; i++) {
                        if (i > 0) {
                            line.append(' ');
                        }
                        line.append(Double.toString(row[i]));
                    }
                    w.write(line.append('\n').toString());
                }
            }
        });
    }

    /**
     * Reads a network of the expected dimensions from {@code file}, or refuses with a one-line
     * {@link BadInputException} that names the file (and the line and field where that applies).
     */
    public static Network read(Path file, int expectIn, int expectHidden, int expectOut) {
        LineEnds.requireFinalLineEnd(file);
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return parse(new Lines(file, r), expectIn, expectHidden, expectOut);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file + ": no such network file");
        } catch (CharacterCodingException e) {
            throw new BadInputException(file + ": not a text file (not UTF-8)");
        } catch (IOException e) {
            throw new BadInputException("cannot read " + file + ": " + AtomicFiles.describe(e));
        }
    }

    private static Network parse(Lines in, int expectIn, int expectHidden, int expectOut) throws IOException {
        String header = in.next();
        if (header == null || (header.isBlank() && in.restIsBlank())) {
            throw in.bad("empty file, expected a " + MAGIC + " file");
        }
        String[] f = fields(header);
        if (f.length == 0 || !f[0].equals(MAGIC)) {
            throw in.bad("not a network file: line 1 does not start with '" + MAGIC + "'");
        }
        if (f.length < 2) {
            throw in.bad("line 1: no format version after '" + MAGIC + "'");
        }
        int version = headerInt(in, f[1], "format version");
        if (version > VERSION) {
            throw in.bad("format version " + version + " is newer than this qsoccer reads (" + VERSION + ")");
        }
        if (version < 1) {
            throw in.bad("line 1: unknown format version " + version);
        }
        if (f.length != 5) {
            throw in.bad("line 1: expected '" + MAGIC + " " + VERSION + " inputs hidden outputs', found "
                    + f.length + " fields");
        }
        int inputs = headerInt(in, f[2], "input count");
        int hidden = headerInt(in, f[3], "hidden count");
        int outputs = headerInt(in, f[4], "output count");
        if (inputs != expectIn || hidden != expectHidden || outputs != expectOut) {
            throw in.bad("network is " + inputs + "-" + hidden + "-" + outputs
                    + " (inputs-hidden-outputs), expected " + expectIn + "-" + expectHidden + "-" + expectOut);
        }
        int total = 1 + hidden + outputs;
        double[][] hiddenRows = new double[hidden][];
        for (int j = 0; j < hidden; j++) {
            hiddenRows[j] = row(in, total, inputs, "bias and " + inputs + " weights of hidden unit "
                    + (j + 1));
        }
        double[][] outputRows = new double[outputs][];
        for (int k = 0; k < outputs; k++) {
            outputRows[k] = row(in, total, hidden, "bias and " + hidden + " weights of output unit "
                    + (k + 1));
        }
        if (!in.restIsBlank()) {
            throw in.bad("line " + in.number + ": unexpected text after the " + total + " lines of a "
                    + inputs + "-" + hidden + "-" + outputs + " network");
        }
        return Network.fromRows(hiddenRows, outputRows);
    }

    private static int headerInt(Lines in, String field, String what) {
        try {
            return Integer.parseInt(field);
        } catch (NumberFormatException e) {
            throw in.bad("line 1: " + what + " is not a whole number: '" + clip(field) + "'");
        }
    }

    private static double[] row(Lines in, int total, int weights, String what) throws IOException {
        String line = in.next();
        if (line == null) {
            throw in.bad("truncated: expected " + total + " lines, found " + in.number);
        }
        String[] f = fields(line);
        if (f.length != weights + 1) {
            throw in.bad("line " + in.number + ": expected " + (weights + 1) + " numbers (" + what
                    + "), found " + f.length);
        }
        double[] v = new double[f.length];
        for (int i = 0; i < f.length; i++) {
            String t = f[i];
            boolean nonFinite = t.equals("NaN") || t.matches("[+-]?Infinity");
            try {
                v[i] = nonFinite ? Double.parseDouble(t) : Numbers.decimal(t);
            } catch (NumberFormatException e) {
                throw in.bad("line " + in.number + ", field " + (i + 1) + ": not a number: '"
                        + clip(t) + "'");
            }
            // What numpy or Double.toString writes for a weight that diverged: named as such.
            if (!Double.isFinite(v[i])) {
                throw in.bad("line " + in.number + ", field " + (i + 1) + ": not a finite number: " + f[i]);
            }
        }
        return v;
    }

    private static String[] fields(String line) {
        String t = line.strip();
        return t.isEmpty() ? new String[0] : t.split("[ \t]+");
    }

    // A field quoted in a message is cut short so the message stays one readable line.
    private static String clip(String s) {
        return s.length() <= 40 ? s : s.substring(0, 40) + "...";
    }

    /** The lines of the file being read, with the number of the last one read. */
    private static final class Lines {
        private final Path file;
        private final BufferedReader reader;
        int number;

        Lines(Path file, BufferedReader reader) {
            this.file = file;
            this.reader = reader;
        }

        String next() throws IOException {
            String line = reader.readLine();
            if (line != null) {
                number++;
                if (number == 1 && line.startsWith("\uFEFF")) {
                    line = line.substring(1);
                }
            }
            return line;
        }

        boolean restIsBlank() throws IOException {
            for (String line = next(); line != null; line = next()) {
                if (!line.isBlank()) {
                    return false;
                }
            }
            return true;
        }

        BadInputException bad(String problem) {
            return new BadInputException(file + ": " + problem);
        }
    }
}
