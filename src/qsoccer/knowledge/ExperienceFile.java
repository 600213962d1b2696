package qsoccer.knowledge;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;

import qsoccer.io.AtomicFiles;
import qsoccer.io.LineEnds;
import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;

/**
 * The {@code experience-<number>.csv} file of a model: header
 * {@code inputs,action,frequency,avg_reward}, then one row per datum with the inputs as a
 * 35-character 0/1 string (input 1 first), the action 1-28, the frequency (a positive integer)
 * and the average reward in Java's {@code Double.toString}, so that it reads back bit for bit.
 */
public final class ExperienceFile {
    private ExperienceFile() {}

    /** The header row. */
    public static final String HEADER = "inputs,action,frequency,avg_reward";

    private static final String BOM = "\u00EF\u00BB\u00BF";

    private static final String[] COLUMNS = HEADER.split(",");

    /** The file name for learner (or role) number {@code number}. */
    public static String fileName(int number) {
        return "experience-" + number + ".csv";
    }

    /** Writes a table atomically, rows sorted by input text then action (same table, same bytes). */
    public static void write(QTable table, Path file) {
        AtomicFiles.writeText(file, w -> {
            w.write(HEADER);
            w.write('\n');
            StringBuilder row = new StringBuilder(64);
            table.forEach((inputs, action, frequency, reward) -> {
                row.setLength(0);
                InputBits.append(row, inputs);
                row.append(',').append(action).append(',').append(frequency).append(',')
                        .append(Double.toString(reward)).append('\n');
                try {
                    w.append(row);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        });
    }

    /**
     * Reads a file written by {@link #write} (or by hand in the same format).
     *
     * @throws BadInputException with one line naming the file, the line and the column, when the
     *     file is missing, unreadable or not in the format
     */
    public static QTable read(Path file) {
        LineEnds.requireFinalLineEnd(file);
        QTable table = new QTable();
        LongIndex rows = new LongIndex();
        int[] firstLine = new int[rows.capacity()];
        int lineNo = 0;
        // Every valid byte is ASCII; decoding as Latin-1 never fails, so a stray byte is reported
        // at its exact line and column like any other bad character.
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.ISO_8859_1)) {
            String line = r.readLine();
            lineNo = 1;
            checkHeader(file, line);
            // Blank lines at the end (an editor's, or an echo >>) say nothing, as in a network file;
            // one with rows after it is refused.
            int blankAt = 0;
            while ((line = r.readLine()) != null) {
                lineNo++;
                if (line.isBlank()) {
                    blankAt = blankAt == 0 ? lineNo : blankAt;
                    continue;
                }
                if (blankAt != 0) {
                    throw bad(file, blankAt, "column 1", "empty line; expected " + COLUMNS.length + " columns");
                }
                String[] cells = cells(file, lineNo, line);
                long inputs = inputs(file, lineNo, cells[0]);
                int action = action(file, lineNo, cells[1]);
                int frequency = frequency(file, lineNo, cells[2]);
                double reward = reward(file, lineNo, cells[3]);
                int before = rows.size();
                int at = rows.insert(inputs << 5 | action);
                if (at < before) {
                    throw bad(file, lineNo, "columns 1-2", "duplicate row for inputs " + cells[0]
                            + " and action " + action + " (first at line " + firstLine[at] + ")");
                }
                if (at >= firstLine.length) {
                    firstLine = Arrays.copyOf(firstLine, rows.capacity());
                }
                firstLine[at] = lineNo;
                table.put(inputs, action, frequency, reward);
            }
        } catch (NoSuchFileException e) {
            throw new BadInputException("cannot read " + file + ": no such file");
        } catch (IOException e) {
            throw new BadInputException("cannot read " + file + ": " + AtomicFiles.describe(e));
        }
        return table;
    }

    private static void checkHeader(Path file, String line) {
        if (line == null) {
            throw bad(file, 1, "column 1", "the file is empty; expected the header " + HEADER);
        }
        // A UTF-8 byte-order mark (read as Latin-1) is what a spreadsheet adds; it is not content.
        String h = line.startsWith(BOM) ? line.substring(BOM.length()) : line;
        if (h.equals(HEADER)) {
            return;
        }
        String[] got = h.split(",", -1);
        for (int c = 0; c < Math.max(got.length, COLUMNS.length); c++) {
            if (c >= COLUMNS.length) {
                throw bad(file, 1, "column " + (c + 1), "unexpected header column " + quote(got[c])
                        + "; expected the header " + HEADER);
            }
            if (c >= got.length || !got[c].equals(COLUMNS[c])) {
                throw bad(file, 1, "column " + (c + 1), "header column should be " + COLUMNS[c]
                        + ", found " + (c >= got.length ? "nothing" : quote(got[c]))
                        + "; expected the header " + HEADER);
            }
        }
    }

    private static String[] cells(Path file, int lineNo, String line) {
        if (line.isEmpty()) {
            throw bad(file, lineNo, "column 1", "empty line; expected " + COLUMNS.length + " columns");
        }
        String[] cells = line.split(",", -1);
        if (cells.length < COLUMNS.length) {
            int c = cells.length;
            throw bad(file, lineNo, "column " + (c + 1), "missing " + COLUMNS[c] + " (expected "
                    + COLUMNS.length + " columns, found " + cells.length + ")");
        }
        if (cells.length > COLUMNS.length) {
            throw bad(file, lineNo, "column " + (COLUMNS.length + 1), "unexpected extra column (expected "
                    + COLUMNS.length + " columns, found " + cells.length + ")");
        }
        return cells;
    }

    private static long inputs(Path file, int lineNo, String s) {
        long bits = InputBits.parse(s);
        if (bits >= 0) {
            return bits;
        }
        String where = column(0);
        if (s.length() != InputBits.COUNT) {
            throw bad(file, lineNo, where, "expected " + InputBits.COUNT + " characters of 0 and 1, found "
                    + s.length() + " in " + quote(s));
        }
        int i = 0;
        while (s.charAt(i) == '0' || s.charAt(i) == '1') {
            i++;
        }
        throw bad(file, lineNo, where, "character " + (i + 1) + " is " + quote(String.valueOf(s.charAt(i)))
                + ", expected 0 or 1");
    }

    private static int action(Path file, int lineNo, String s) {
        int a = positiveInt(s);
        if (a < 1 || a > QTable.ACTIONS) {
            throw bad(file, lineNo, column(1), quote(s) + " is not an action 1-" + QTable.ACTIONS);
        }
        return a;
    }

    /**
     * Most visits a datum may have: far more than any training gives, and low enough that adding
     * two (as transfer does) or one more visit cannot overflow an int.
     */
    public static final int MAX_FREQUENCY = 1_000_000_000;

    private static int frequency(Path file, int lineNo, String s) {
        int f = positiveInt(s);
        if (f < 1) {
            throw bad(file, lineNo, column(2), quote(s) + " is not a positive integer");
        }
        if (f > MAX_FREQUENCY) {
            throw bad(file, lineNo, column(2), quote(s) + " is more than " + MAX_FREQUENCY + " visits");
        }
        return f;
    }

    private static double reward(Path file, int lineNo, String s) {
        try {
            double d = Numbers.decimal(s);
            if (Double.isFinite(d)) {
                return d;
            }
        } catch (NumberFormatException e) {
            // Reported below, with the line.
        }
        throw bad(file, lineNo, column(3), quote(s) + " is not a finite number");
    }

    /** Plain decimal digits as an int, or -1 (signs, spaces, overflow and empty text are refused). */
    private static int positiveInt(String s) {
        if (s.isEmpty() || s.length() > 10) {
            return -1;
        }
        long v = 0;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c < '0' || c > '9') {
                return -1;
            }
            v = v * 10 + (c - '0');
        }
        return v > Integer.MAX_VALUE ? -1 : (int) v;
    }

    private static String column(int c) {
        return "column " + (c + 1) + " (" + COLUMNS[c] + ")";
    }

    /** Quotes a user's text, shortened so that the message stays one readable line. */
    private static String quote(String s) {
        return "'" + (s.length() > 40 ? s.substring(0, 40) + "..." : s) + "'";
    }

    private static BadInputException bad(Path file, int lineNo, String column, String problem) {
        return new BadInputException(file + " line " + lineNo + ", " + column + ": " + problem);
    }
}
