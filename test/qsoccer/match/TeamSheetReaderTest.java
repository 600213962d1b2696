package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.io.BadInputException;

class TeamSheetReaderTest {
    // Surefire runs in the project folder, so the shipped sheets are read straight from data/teams.
    private static final Path HOME = Path.of("data", "teams", "home.csv");
    private static final Path AWAY = Path.of("data", "teams", "away.csv");

    @TempDir
    Path dir;

    // ---- the shipped sheets ----

    @Test
    void defaultSheetsLoadAsFourFourTwo() {
        for (Path p : List.of(HOME, AWAY)) {
            TeamSheet t = TeamSheet.load(p);
            assertEquals(11, t.players().size(), p.toString());
            assertEquals(1, t.byRole(Role.GK).size());
            assertEquals(4, t.byRole(Role.DEF).size());
            assertEquals(4, t.byRole(Role.MID).size());
            assertEquals(2, t.byRole(Role.ATT).size());
            assertEquals(Role.GK, t.players().get(0).role());
            assertEquals(t.players().get(0), t.goalkeeper());
        }
        assertEquals("home", TeamSheet.load(HOME).name());
        assertEquals("away", TeamSheet.load(AWAY).name());
    }

    @Test
    void homeAndAwayHaveEqualSkillsRowByRow() {
        List<PlayerSheet> home = TeamSheet.load(HOME).players();
        List<PlayerSheet> away = TeamSheet.load(AWAY).players();
        for (int i = 0; i < home.size(); i++) {
            assertEquals(home.get(i).number(), away.get(i).number(), "row " + i);
            assertEquals(home.get(i).role(), away.get(i).role(), "row " + i);
            assertEquals(home.get(i).skills(), away.get(i).skills(), "row " + i);
        }
    }

    @Test
    void rolesHavePlausibleProfiles() {
        TeamSheet t = TeamSheet.load(HOME);
        Skills gk = t.goalkeeper().skills();
        Skills def = t.byRole(Role.DEF).get(1).skills();
        Skills att = t.byRole(Role.ATT).get(0).skills();
        assertTrue(gk.get(Skill.ACCEPT_BALL) > att.get(Skill.ACCEPT_BALL) || gk.get(Skill.JUMPING) > 12);
        assertTrue(gk.get(Skill.SHOOT_ACCURACY) < att.get(Skill.SHOOT_ACCURACY));
        assertTrue(def.get(Skill.TACKLE) > att.get(Skill.TACKLE));
        assertTrue(att.get(Skill.ATTACKING) > def.get(Skill.ATTACKING));
    }

    @Test
    void playersListIsImmutable() {
        TeamSheet t = TeamSheet.load(HOME);
        assertThrows(UnsupportedOperationException.class, () -> t.players().remove(0));
    }

    @Test
    void shippedResourcesMatchDataFolderWhenPackaged() throws IOException {
        // The resources appear once pom.xml copies data/teams into qsoccer/teams; until then, skip.
        assumeTrue(TeamSheet.class.getResource("/qsoccer/teams/home.csv") != null, "resources not packaged yet");
        assertEquals(TeamSheet.load(HOME), TeamSheet.defaultHome());
        assertEquals(TeamSheet.load(AWAY), TeamSheet.defaultAway());
    }

    @Test
    void readsFromAReaderWithCommentsAndBlankLines() {
        List<String> lines = new ArrayList<>(goodLines());
        lines.add(0, "# a comment");
        lines.add(3, "");
        lines.add(5, "   # indented comment");
        TeamSheet t = TeamSheetReader.read(new StringReader(String.join("\n", lines)), "mem", "reds");
        assertEquals("reds", t.name());
        assertEquals(11, t.players().size());
    }

    @Test
    void acceptsAnyOrderAndRoleMix() throws IOException {
        List<String> lines = goodLines();
        List<String> rows = new ArrayList<>(lines.subList(1, lines.size()));
        java.util.Collections.reverse(rows); // keeper last
        rows.replaceAll(r -> r.replace(",DEF,", ",ATT,"));
        rows.add(0, lines.get(0));
        TeamSheet t = TeamSheet.load(write("odd.csv", rows));
        assertEquals(Role.GK, t.players().get(10).role());
        assertEquals(6, t.byRole(Role.ATT).size());
    }

    // ---- refusals ----

    @Test
    void skillZero() throws IOException {
        assertRefused(withField(5, 13, "0"), ":5: column 13 (long_shot): skill must be an integer 1-20, got 0");
    }

    @Test
    void skillTwentyOne() throws IOException {
        assertRefused(withField(5, 12, "21"), ":5: column 12 (heading): skill must be an integer 1-20, got 21");
    }

    @Test
    void nonIntegerSkill() throws IOException {
        assertRefused(withField(3, 4, "1.5"), ":3: column 4 (accept_ball): skill must be an integer 1-20, got \"1.5\"");
        assertRefused(withField(3, 26, ""), ":3: column 26 (consistence): skill must be an integer 1-20, got \"\"");
    }

    @Test
    void missingColumn() throws IOException {
        List<String> lines = goodLines();
        lines.set(2, lines.get(2).substring(0, lines.get(2).lastIndexOf(',')));
        assertRefused(lines, ":3: column 26 (consistence): missing, the line has 25 columns, a team sheet has 26");
        List<String> early = goodLines();
        early.set(3, String.join(",", java.util.Arrays.copyOf(early.get(3).split(","), 9)));
        assertRefused(early, ":4: column 10 (defensive): missing, the line has 9 columns, a team sheet has 26");
    }

    @Test
    void extraColumn() throws IOException {
        List<String> lines = goodLines();
        lines.set(6, lines.get(6) + ",12");
        assertRefused(lines, ":7: column 27: one too many, the line has 27 columns, a team sheet has 26");
        lines.set(6, lines.get(6) + ",13");
        assertRefused(lines, ":7: column 27 on: 2 too many, the line has 28 columns, a team sheet has 26");
    }

    @Test
    void headerOfTheWrongLength() throws IOException {
        List<String> lines = goodLines();
        lines.set(0, "number");
        assertRefused(lines, ":1: column 2 (name): missing, the line has 1 column, a team sheet has 26");
        lines = goodLines();
        lines.set(0, lines.get(0).substring(0, lines.get(0).lastIndexOf(',')));
        assertRefused(lines, ":1: column 26 (consistence): missing, the line has 25 columns, a team sheet has 26");
        lines = goodLines();
        lines.set(0, lines.get(0) + ",notes");
        assertRefused(lines, ":1: column 27: one too many, the line has 27 columns, a team sheet has 26");
    }

    @Test
    void quotedNameWithCommaIsNamedAsQuotes() throws IOException {
        assertRefused(withField(4, 2, "\"Smith, J\""), ":4: column 2 (name): quotes are not supported, got \"\"Smith\"");
    }

    @Test
    void twoKeepers() throws IOException {
        assertRefused(withField(7, 3, "GK"), ":7: column 3 (role): 2 goalkeepers (lines 2 and 7), a team has exactly one");
    }

    @Test
    void noKeeper() throws IOException {
        assertRefused(withField(2, 3, "DEF"), ": no goalkeeper (role GK), a team has exactly one");
    }

    @Test
    void tenRows() throws IOException {
        List<String> lines = goodLines();
        lines.remove(11);
        assertRefused(lines, ": 10 players, a team sheet has exactly 11");
    }

    @Test
    void twelveRows() throws IOException {
        List<String> lines = goodLines();
        lines.add(lines.get(11).replaceFirst("^10,", "12,"));
        assertRefused(lines, ": 12 players, a team sheet has exactly 11");
    }

    @Test
    void badHeaderName() throws IOException {
        List<String> lines = goodLines();
        lines.set(0, lines.get(0).replace("accept_ball", "acept_ball"));
        assertRefused(lines, ":1: column 4: expected header \"accept_ball\", got \"acept_ball\"");
    }

    @Test
    void headerInWrongOrder() throws IOException {
        List<String> lines = goodLines();
        lines.set(0, lines.get(0).replace("heading,long_shot", "long_shot,heading"));
        assertRefused(lines, ":1: column 12: expected header \"heading\", got \"long_shot\"");
    }

    @Test
    void unknownRole() throws IOException {
        assertRefused(withField(4, 3, "FW"),
                ":4: column 3 (role): unknown role \"FW\", expected GK, DEF, MID or ATT");
    }

    @Test
    void duplicateNumber() throws IOException {
        assertRefused(withField(6, 1, "2"), ":6: column 1 (number): shirt number 2 is already used on line 3");
    }

    @Test
    void numberOutOfRange() throws IOException {
        assertRefused(withField(6, 1, "100"), ":6: column 1 (number): shirt number must be an integer 1-99, got 100");
        assertRefused(withField(6, 1, "x"), ":6: column 1 (number): shirt number must be an integer 1-99, got \"x\"");
    }

    @Test
    void emptyName() throws IOException {
        assertRefused(withField(8, 2, " "), ":8: column 2 (name): name is empty");
    }

    @Test
    void nameTooLong() throws IOException {
        // A replay stores a name in at most 65,535 bytes: a sheet may not ask for more.
        assertRefused(withField(8, 2, "é".repeat(40_000)), ":8: column 2 (name): name has 40000 characters, at most 100");
        assertRefused(withField(8, 2, "x".repeat(101)), ":8: column 2 (name): name has 101 characters, at most 100");
    }

    @Test
    void quotedName() throws IOException {
        assertRefused(withField(8, 2, "\"Smith\""), ":8: column 2 (name): quotes are not supported");
    }

    @Test
    void emptyFile() throws IOException {
        assertRefused(List.of("# only a comment", ""), ": no header, expected \"number,name,role,accept_ball,");
    }

    @Test
    void missingFile() {
        Path missing = dir.resolve("bad.csv");
        BadInputException e = assertThrows(BadInputException.class, () -> TeamSheet.load(missing));
        assertEquals(missing + ": no such file", e.getMessage());
    }

    @Test
    void folderInsteadOfFile() {
        BadInputException e = assertThrows(BadInputException.class, () -> TeamSheet.load(dir));
        assertOneLine(e.getMessage());
        assertTrue(e.getMessage().startsWith(dir.toString() + ": "), e.getMessage());
    }

    @Test
    void notUtf8() throws IOException {
        Path p = dir.resolve("latin1.csv");
        List<String> lines = goodLines();
        lines.set(2, lines.get(2).replace("Baker", "B\u00e4ker"));
        Files.write(p, String.join("\n", lines).getBytes(StandardCharsets.ISO_8859_1));
        BadInputException e = assertThrows(BadInputException.class, () -> TeamSheet.load(p));
        // Line 3 of the file, the name column, the fourth character of the line ("2,B" before it).
        int at = lines.get(2).indexOf("B\u00e4ker") + 2;
        assertEquals(p + ":3: column 2 (name): not UTF-8 text (byte 0xE4 at character " + at
                + " of the line); save the sheet as UTF-8", e.getMessage());
    }

    @Test
    void notUtf8CountsLinesAsTheReaderDoesAndNamesASequenceCutShort() throws IOException {
        // A byte-order mark, CR LF line ends, a comment and a blank line before it; then a
        // three-byte sequence of which only two bytes are there, in the role column.
        Path p = dir.resolve("cut.csv");
        List<String> lines = goodLines();
        byte[] head = ("\uFEFF# a comment\r\n\r\n" + String.join("\r\n", lines.subList(0, 4)) + "\r\n")
                .getBytes(StandardCharsets.UTF_8);
        String row = lines.get(4);
        int role = row.indexOf(',', row.indexOf(',') + 1) + 1;
        byte[] bad = (row.substring(0, role)).getBytes(StandardCharsets.UTF_8);
        java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream();
        b.write(head);
        b.write(bad);
        b.write(new byte[] {(byte) 0xE2, (byte) 0x82, ','});
        Files.write(p, b.toByteArray());
        BadInputException e = assertThrows(BadInputException.class, () -> TeamSheet.load(p));
        assertEquals(p + ":7: column 3 (role): not UTF-8 text (bytes 0xE2 0x82 at character " + (role + 1)
                + " of the line); save the sheet as UTF-8", e.getMessage());
    }

    @Test
    void byteOrderMarkAndCrlfAreAccepted() throws IOException {
        Path p = dir.resolve("excel.csv");
        Files.writeString(p, "\uFEFF" + String.join("\r\n", goodLines()) + "\r\n");
        assertEquals(11, TeamSheet.load(p).players().size());
    }

    // ---- helpers ----

    /** The shipped home sheet's lines; index = file line - 1. */
    private static List<String> goodLines() {
        try {
            return new ArrayList<>(Files.readAllLines(HOME));
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }

    /** The good sheet with one field replaced; line and column are 1-based as in messages. */
    private static List<String> withField(int line, int column, String value) {
        List<String> lines = goodLines();
        String[] f = lines.get(line - 1).split(",", -1);
        f[column - 1] = value;
        lines.set(line - 1, String.join(",", f));
        return lines;
    }

    private Path write(String name, List<String> lines) throws IOException {
        Path p = dir.resolve(name);
        Files.write(p, lines);
        return p;
    }

    /** Writes bad.csv, loads it and checks the one-line message starts with the file and contains {@code tail}. */
    private void assertRefused(List<String> lines, String tail) throws IOException {
        Path p = write("bad.csv", lines);
        BadInputException e = assertThrows(BadInputException.class, () -> TeamSheet.load(p));
        String m = e.getMessage();
        assertOneLine(m);
        assertTrue(m.startsWith(p + tail), "message: " + m);
        assertFalse(m.contains("Exception"), m);
        assertNotEquals(p.toString(), m);
    }

    private static void assertOneLine(String m) {
        assertFalse(m.contains("\n") || m.contains("\r"), "not one line: " + m);
    }
}
