package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Set;

import org.junit.jupiter.api.Test;

import qsoccer.io.BadInputException;

/** Whole-number options: a number out of range is said to be so, whatever its size; text that is no number is not one. */
class OptionsTest {
    private static String refusal(String option, String value, long min, long max) {
        Options o = Options.parse("test", new String[] {"--" + option, value}, Set.of(option), Set.of());
        try {
            o.integer(option, 0, min, max);
        } catch (BadInputException e) {
            return e.getMessage();
        }
        return null;
    }

    @Test
    void aTwentyDigitSeedIsOutOfRangeNotNoNumber() {
        assertEquals("--seed: 12345678901234567890 is out of range (-9223372036854775808 to 9223372036854775807)",
                refusal("seed", "12345678901234567890", Long.MIN_VALUE, Long.MAX_VALUE));
        assertEquals("--seed: -99999999999999999999 is out of range (-9223372036854775808 to 9223372036854775807)",
                refusal("seed", "-99999999999999999999", Long.MIN_VALUE, Long.MAX_VALUE));
        // The ends of the range are in it.
        assertEquals(null, refusal("seed", "9223372036854775807", Long.MIN_VALUE, Long.MAX_VALUE));
        assertEquals(null, refusal("seed", "-9223372036854775808", Long.MIN_VALUE, Long.MAX_VALUE));
    }

    @Test
    void everyWholeNumberOptionSaysOutOfRangeAlike() {
        assertEquals("--matches: 0 is out of range (1 to 1000000)", refusal("matches", "0", 1, 1_000_000));
        assertEquals("--matches: 99999999999999999999999 is out of range (1 to 1000000)",
                refusal("matches", "99999999999999999999999", 1, 1_000_000));
        assertEquals("--threads: 2000 is out of range (1 to 1024)", refusal("threads", "2000", 1, 1024));
        assertEquals("--matches: expected a whole number, got \"1.5\"", refusal("matches", "1.5", 1, 1_000_000));
        assertEquals("--matches: expected a whole number, got \"ten\"", refusal("matches", "ten", 1, 1_000_000));
    }

    @Test
    void aValueInRangeIsRead() {
        Options o = Options.parse("test", new String[] {"--seed", " +42 "}, Set.of("seed"), Set.of());
        assertEquals(42, o.integer("seed", 0, Long.MIN_VALUE, Long.MAX_VALUE));
    }

    @Test
    void theCommandLineSaysSoInOneLine() {
        for (String[] cmd : new String[][] {
            {"match", "--seed", "12345678901234567890"},
            {"train", "--variant", "plain", "--model", "never-written", "--seed", "12345678901234567890"},
            {"evaluate", "--policy", "rule", "--seed", "12345678901234567890"},
            {"experiment", "--seed", "12345678901234567890"},
            {"watch", "--seed", "12345678901234567890"},
        }) {
            MatchCommandTest.expectUserError(CliRunner.run(cmd), "--seed: 12345678901234567890 is out of range");
        }
        MatchCommandTest.expectUserError(CliRunner.run("render", "x.qsr", "--at", "1", "--out", "x.png", "--width",
                "99999999999999999999"), "--width: 99999999999999999999 is out of range (200 to 8000)");
    }
}
