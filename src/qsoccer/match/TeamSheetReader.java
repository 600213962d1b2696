package qsoccer.match;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;

import qsoccer.io.BadInputException;
import qsoccer.io.Messages;
import qsoccer.io.Utf8;

/**
 * Parses a team sheet CSV ({@code number,name,role,} then the 23 skills in Table 4-2 order), refusing
 * every problem with a one-line {@link BadInputException} that names the file, line and column.
 */
public final class TeamSheetReader {
    /** The exact header, in order. */
    public static final List<String> HEADER = header();
    /** Columns on every line. */
    public static final int COLUMNS = HEADER.size();

    private static final int FIRST_SKILL_COLUMN = 4; // 1-based, after number, name and role
    /**
     * The longest player name, in UTF-16 units: room for any real name, and far below what a
     * replay's string field holds (65,535 bytes of UTF-8), which a longer name would overrun.
     */
    public static final int MAX_NAME = 100;
    // Only ASCII digits: Integer.parseInt alone would also take "+7" and non-Latin digits.
    private static final Pattern INTEGER = Pattern.compile("-?[0-9]{1,9}");
    private static final int MAX_SHOWN = 40; // keeps a pasted-in paragraph from flooding the message

    private final String source;
    private final List<PlayerSheet> players = new ArrayList<>();
    private final Map<Integer, Integer> lineOfNumber = new HashMap<>();
    private final List<Integer> keeperLines = new ArrayList<>();
    private boolean headerSeen;

    private TeamSheetReader(String source) {
        this.source = source;
    }

    /** Reads a file as UTF-8; the team's name is the file name without its extension. */
    public static TeamSheet read(Path file) {
        String source = file.toString();
        if (Files.isDirectory(file)) {
            throw new BadInputException(source + ": is a folder, expected a team sheet CSV file");
        }
        if (Files.exists(file) && !Files.isRegularFile(file)) {
            // A pipe or a device would block the read or never end.
            throw new BadInputException(source + ": not a regular file, expected a team sheet CSV file");
        }
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return new TeamSheetReader(source).parse(in, teamName(file));
        } catch (NoSuchFileException e) {
            throw new BadInputException(source + ": no such file");
        } catch (AccessDeniedException e) {
            throw new BadInputException(source + ": cannot read, permission denied");
        } catch (CharacterCodingException e) {
            throw notUtf8(file, source);
        } catch (IOException e) {
            throw new BadInputException(source + ": cannot read: " + Messages.oneLine(String.valueOf(e.getMessage())));
        }
    }

    /**
     * The refusal of a sheet that is not UTF-8, naming the line, the column and the character of
     * the first bad byte (a name typed in a Latin-1 editor, say), where the fix goes.
     */
    private static BadInputException notUtf8(Path file, String source) {
        Utf8.BadSequence bad;
        try {
            bad = Utf8.firstBad(file, ',');
        } catch (IOException e) {
            bad = null; // read once already: the plain message will do
        }
        if (bad == null) {
            return new BadInputException(source + ": not UTF-8 text");
        }
        String column = bad.field() < COLUMNS ? column(bad.field()) : "column " + (bad.field() + 1);
        return new BadInputException(source + ":" + bad.line() + ": " + column + ": not UTF-8 text ("
                + (bad.bytes().contains(" ") ? "bytes " : "byte ") + bad.bytes() + " at character " + bad.character()
                + " of the line); save the sheet as UTF-8");
    }

    /**
     * Reads a sheet from text; {@code source} names it in messages and {@code teamName} becomes the
     * sheet's name. The reader is not closed.
     */
    public static TeamSheet read(Reader in, String source, String teamName) {
        try {
            return new TeamSheetReader(source).parse(new BufferedReader(in), teamName);
        } catch (IOException e) {
            throw new BadInputException(source + ": cannot read: " + Messages.oneLine(String.valueOf(e.getMessage())));
        }
    }

    /** The file name without its last extension, or the whole name if that would leave nothing. */
    static String teamName(Path file) {
        Path fileName = file.getFileName();
        String name = fileName == null ? file.toString() : fileName.toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }

    private TeamSheet parse(BufferedReader in, String teamName) throws IOException {
        int lineNo = 0;
        for (String line; (line = in.readLine()) != null; ) {
            lineNo++;
            if (lineNo == 1 && line.startsWith("\uFEFF")) {
                line = line.substring(1); // spreadsheet programs like to prepend a byte-order mark
            }
            String trimmed = line.strip();
            if (trimmed.isEmpty() || trimmed.startsWith("#")) {
                continue;
            }
            String[] fields = line.split(",", -1); // -1 keeps trailing empty fields, so they count
            for (int i = 0; i < fields.length; i++) {
                fields[i] = fields[i].strip();
            }
            if (headerSeen) {
                row(lineNo, fields);
            } else {
                header(lineNo, fields);
                headerSeen = true;
            }
        }
        return finish(teamName);
    }

    private void header(int lineNo, String[] fields) {
        // Names first: "column 4: expected accept_ball" says more than a bare count when one is missing.
        for (int i = 0; i < Math.min(fields.length, COLUMNS); i++) {
            if (!fields[i].equals(HEADER.get(i))) {
                throw fail(lineNo, "column " + (i + 1) + ": expected header \"" + HEADER.get(i)
                        + "\", got " + shown(fields[i]));
            }
        }
        checkCount(lineNo, fields);
    }

    private void row(int lineNo, String[] fields) {
        // Quotes first: a quoted name with a comma would otherwise read as a column too many.
        for (int i = 0; i < Math.min(fields.length, COLUMNS); i++) {
            if (fields[i].indexOf('"') >= 0) {
                throw fail(lineNo, column(i) + ": quotes are not supported, got " + shown(fields[i]));
            }
        }
        checkCount(lineNo, fields);
        int number = integer(fields[0]);
        if (number < PlayerSheet.MIN_NUMBER || number > PlayerSheet.MAX_NUMBER) {
            throw fail(lineNo, column(0) + ": shirt number must be an integer 1-99, got " + shown(fields[0]));
        }
        Integer earlier = lineOfNumber.putIfAbsent(number, lineNo);
        if (earlier != null) {
            throw fail(lineNo, column(0) + ": shirt number " + number + " is already used on line " + earlier);
        }
        String name = fields[1];
        if (name.isEmpty()) {
            throw fail(lineNo, column(1) + ": name is empty");
        }
        if (name.length() > MAX_NAME) {
            throw fail(lineNo, column(1) + ": name has " + name.length() + " characters, at most " + MAX_NAME);
        }
        Role role = Role.find(fields[2]).orElseThrow(() -> fail(lineNo, column(2) + ": unknown role "
                + quoted(fields[2]) + ", expected " + Role.expectedCodes()));
        if (role == Role.GK) {
            keeperLines.add(lineNo);
        }
        int[] values = new int[Skill.COUNT];
        for (Skill s : Skill.values()) {
            int col = FIRST_SKILL_COLUMN - 1 + s.ordinal();
            int v = integer(fields[col]);
            if (!Skills.inRange(v)) {
                throw fail(lineNo, column(col) + ": skill must be an integer 1-20, got " + shown(fields[col]));
            }
            values[s.ordinal()] = v;
        }
        players.add(new PlayerSheet(number, name, role, Skills.of(values)));
    }

    private TeamSheet finish(String teamName) {
        if (!headerSeen) {
            throw new BadInputException(source + ": no header, expected \"" + String.join(",", HEADER) + "\"");
        }
        if (players.size() != TeamSheet.SIZE) {
            throw new BadInputException(source + ": " + players.size() + (players.size() == 1 ? " player" : " players")
                    + ", a team sheet has exactly " + TeamSheet.SIZE);
        }
        if (keeperLines.isEmpty()) {
            throw new BadInputException(source + ": no goalkeeper (role GK), a team has exactly one");
        }
        if (keeperLines.size() > 1) {
            // Name the second keeper's line and the role column, where the fix goes.
            throw new BadInputException(source + ":" + keeperLines.get(1) + ": column 3 (role): "
                    + keeperLines.size() + " goalkeepers (lines " + englishList(keeperLines)
                    + "), a team has exactly one");
        }
        return new TeamSheet(teamName, players);
    }

    private void checkCount(int lineNo, String[] fields) {
        // Name the first column the line lacks, or the first one too many: where the line ends
        // against the header (a field left out earlier shifts the rest, which the line shows).
        if (fields.length < COLUMNS) {
            throw fail(lineNo, column(fields.length) + ": missing, the line has " + columns(fields.length)
                    + ", a team sheet has " + COLUMNS);
        }
        if (fields.length > COLUMNS) {
            int extra = fields.length - COLUMNS;
            String what = extra == 1 ? ": one too many" : " on: " + extra + " too many";
            throw fail(lineNo, "column " + (COLUMNS + 1) + what + ", the line has " + columns(fields.length)
                    + ", a team sheet has " + COLUMNS);
        }
    }

    /** The field as an int, or Integer.MIN_VALUE (out of every range) if it is not a plain integer. */
    private static int integer(String field) {
        return INTEGER.matcher(field).matches() ? Integer.parseInt(field) : Integer.MIN_VALUE;
    }

    private BadInputException fail(int lineNo, String what) {
        return new BadInputException(source + ":" + lineNo + ": " + what);
    }

    private static String columns(int n) {
        return n + (n == 1 ? " column" : " columns");
    }

    /** "column 12 (heading)": the 1-based position and its header name. */
    private static String column(int index) {
        return "column " + (index + 1) + " (" + HEADER.get(index) + ")";
    }

    /** Integers as they are, anything else quoted so an empty or odd field is visible. */
    private static String shown(String field) {
        return INTEGER.matcher(field).matches() ? field : quoted(field);
    }

    private static String quoted(String field) {
        String s = Messages.oneLine(field);
        return "\"" + (s.length() > MAX_SHOWN ? s.substring(0, MAX_SHOWN) + "..." : s) + "\"";
    }

    private static String englishList(List<Integer> items) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < items.size(); i++) {
            if (i > 0) {
                b.append(i == items.size() - 1 ? " and " : ", ");
            }
            b.append(items.get(i));
        }
        return b.toString();
    }

    private static List<String> header() {
        List<String> h = new ArrayList<>(List.of("number", "name", "role"));
        for (Skill s : Skill.values()) {
            h.add(s.column());
        }
        return List.copyOf(h);
    }
}
