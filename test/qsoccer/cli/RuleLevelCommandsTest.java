package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The rule team's levels on the command line: the full team under three names, and bad specs. */
class RuleLevelCommandsTest {
    @TempDir
    Path tmp;

    @Test
    void ruleHardAndRuleZeroAreTheFullTeamByteForByte() throws IOException {
        for (String seed : new String[] {"1", "2", "3"}) {
            byte[][] want = null;
            for (String spec : new String[] {"rule", "rule:hard", "rule:0"}) {
                Path trace = tmp.resolve(spec.replace(':', '_') + seed + ".csv");
                Path replay = tmp.resolve(spec.replace(':', '_') + seed + ".qsr");
                CliRunner r = CliRunner.run("match", "--home", spec, "--away", spec, "--seed", seed, "--minutes", "1",
                        "--trace", trace.toString(), "--replay", replay.toString());
                assertEquals(0, r.code, r.err);
                byte[][] got = {r.out.getBytes(), Files.readAllBytes(trace), Files.readAllBytes(replay)};
                if (want == null) {
                    want = got;
                } else {
                    for (int k = 0; k < 3; k++) {
                        assertArrayEquals(want[k], got[k], spec + " seed " + seed + " output " + k);
                    }
                }
            }
        }
    }

    @Test
    void aLevelIsNamedInTheTrace() throws IOException {
        Path trace = tmp.resolve("t.csv");
        CliRunner r = CliRunner.run("match", "--away", "rule:easy", "--minutes", "0.5", "--trace", trace.toString());
        assertEquals(0, r.code, r.err);
        String csv = Files.readString(trace);
        assertTrue(csv.contains(",rule:easy\n"), "the away outfield players' policy");
        assertTrue(csv.lines().filter(l -> l.contains(",away,")).anyMatch(l -> l.endsWith(",rule")),
                "the away keeper keeps the rules");
        assertFalse(csv.lines().filter(l -> l.contains(",home,")).anyMatch(l -> l.endsWith(",rule:easy")));
    }

    @Test
    void badSpecsAreOneLineBeforeAnyMatch() {
        for (String bad : new String[] {"rule:2", "rule:-0.1", "rule:easyy", "rule:"}) {
            for (String[] args : new String[][] {{"match", "--away", bad}, {"evaluate", "--policy", bad},
                {"evaluate", "--policy", "rule", "--opponent", bad}, {"train", "--variant", "plain", "--model",
                    tmp.resolve("m").toString(), "--opponent", bad}}) {
                CliRunner r = CliRunner.run(args);
                assertEquals(2, r.code, String.join(" ", args));
                assertTrue(r.oneErrorLine(), r.err);
                assertTrue(r.err.contains("rule:easy, rule:medium, rule:hard or rule:P"), r.err);
                assertTrue(r.out.isEmpty(), "nothing played: " + r.out);
            }
        }
        assertFalse(Files.exists(tmp.resolve("m")), "no model folder made");
    }

    @Test
    void evaluateAgainstALevelPrintsShotsAndTheInterval() {
        CliRunner r = CliRunner.run("evaluate", "--policy", "rule", "--opponent", "rule:easy", "--matches", "4",
                "--minutes", "1", "--threads", "1");
        assertEquals(0, r.code, r.err);
        String[] lines = r.out.split("\n");
        assertEquals(4, lines.length, r.out);
        assertTrue(lines[0].matches("stat goals_per_match \\d+\\.\\d{3} \\d+\\.\\d{3}"), lines[0]);
        assertTrue(lines[1].matches("stat shots_per_match \\d+\\.\\d{3} \\d+\\.\\d{3}"), lines[1]);
        assertTrue(lines[2].matches("goal_difference_per_match [+-]\\d+\\.\\d{3} ci95 [+-]\\d+\\.\\d{3} [+-]\\d+\\.\\d{3}"),
                lines[2]);
        assertTrue(lines[3].matches("wins \\d+ draws \\d+ losses \\d+ goals_for \\d+ goals_against \\d+"), lines[3]);
    }
}
