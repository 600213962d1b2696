package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.StringReader;
import java.math.BigDecimal;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.match.Match;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayReader;

/** The serve protocol in this process: whole matches, the rewards, the events, the replay, and every refusal. */
class ServeSessionTest {
    @TempDir
    Path tmp;

    private static ServeScript.Played play(String reset, long seed) {
        ServeSession s = new ServeSession();
        return ServeScript.play(s::handle, reset, seed, false, 1);
    }

    private static String error(ServeSession s, String request) {
        Map<String, Object> m = ServeScript.parse(s.handle(request));
        assertEquals(1, m.size(), request + " -> " + m);
        return (String) m.get("error");
    }

    @Test
    void aWholeMatchWithRandomLegalActions() {
        ServeScript.Played p = play("{\"cmd\":\"reset\",\"seed\":3,\"minutes\":1}", 1);
        Map<String, Object> first = ServeScript.parse(p.answers().get(0));
        assertEquals(new TreeSet<>(List.of("2", "3", "4", "5", "6", "7", "8", "9", "10", "11")),
                new TreeSet<>(ServeScript.decide(first).keySet()), "all ten outfielders decide at the kick-off; the keeper never");
        assertTrue(p.answers().get(0).startsWith("{\"time\":0.00,\"score\":[0,0],\"done\":false,"), p.answers().get(0));
        assertTrue(p.answers().get(0).contains("\"events\":[{\"t\":0.00,\"type\":\"kick_off\",\"side\":\"home\",\"player\":\"home-"),
                "the first kick-off is told");
        Map<String, Object> last = p.last();
        assertEquals(Boolean.TRUE, last.get("done"));
        assertTrue(p.answers().get(p.answers().size() - 1).startsWith("{\"time\":60.00,"), "a minute, to the step");
        assertEquals(10, ((Map<?, ?>) last.get("rewards")).size(), "at the whistle every controlled player's rewards");
        // The times rise, and the goals told as events are the score.
        double t = -1;
        int[] goals = new int[2];
        boolean fullTime = false;
        for (String a : p.answers()) {
            Map<String, Object> obs = ServeScript.parse(a);
            double now = ((BigDecimal) obs.get("time")).doubleValue();
            assertTrue(now > t, a);
            assertTrue(a.matches("\\{\"time\":\\d+\\.\\d\\d,.*"), "two decimals: " + a.substring(0, 20));
            t = now;
            for (Object e : (List<?>) obs.get("events")) {
                Map<?, ?> ev = (Map<?, ?>) e;
                if (ev.get("type").equals("goal")) {
                    goals[ev.get("side").equals("home") ? 0 : 1]++;
                }
                fullTime |= ev.get("type").equals("full_time");
            }
        }
        assertTrue(fullTime);
        assertEquals(List.of(new BigDecimal(goals[0]), new BigDecimal(goals[1])), last.get("score"));
        assertTrue(p.answers().size() > 100, "steps " + p.answers().size());
    }

    @Test
    void theSameRequestsGiveTheSameAnswers() {
        String reset = "{\"cmd\":\"reset\",\"seed\":12,\"minutes\":0.5,\"control\":[7,9,4],\"away\":\"random\"}";
        assertEquals(play(reset, 5).answers(), play(reset, 5).answers());
        assertFalse(play(reset, 5).answers().equals(play(reset, 6).answers()), "other actions, another match");
    }

    @Test
    void everyBadRequestIsRefusedAndTheMatchGoesOnAsBefore() {
        String reset = "{\"cmd\":\"reset\",\"seed\":4,\"minutes\":0.5}";
        ServeScript.Played clean = play(reset, 2);
        ServeSession s = new ServeSession();
        ServeScript.Played noisy = ServeScript.play(s::handle, reset, 2, true, 7);
        assertEquals(clean.answers(), noisy.answers(), "a refused request changes nothing");
        assertTrue(noisy.errors().size() > 100, "refusals " + noisy.errors().size());
    }

    @Test
    void refusalsSayWhatIsWrong() {
        ServeSession s = new ServeSession();
        assertEquals("step: no match yet; send reset first", error(s, "{\"cmd\":\"step\",\"actions\":{\"7\":3}}"));
        assertTrue(error(s, "{\"cmd\":\"reset\"").startsWith("malformed JSON at character 15: "));
        assertEquals("unknown command \"jump\"; the commands are reset, step and close", error(s, "{\"cmd\":\"jump\"}"));
        assertEquals("a request needs \"cmd\": \"reset\", \"step\" or \"close\"", error(s, "{\"seed\":1}"));
        assertTrue(error(s, "{\"cmd\":\"reset\",\"sead\":1}").startsWith("reset: unknown field \"sead\" (known: away, away_sheet, cmd, control"));
        assertEquals("reset: \"seed\" must be a whole number from -9223372036854775808 to 9223372036854775807, got \"1\"",
                error(s, "{\"cmd\":\"reset\",\"seed\":\"1\"}"));
        assertEquals("reset: \"seed\" must be a whole number from -9223372036854775808 to 9223372036854775807, got 1.5",
                error(s, "{\"cmd\":\"reset\",\"seed\":1.5}"));
        assertEquals("reset: \"minutes\" must be a number above 0 and at most 1000, got -1",
                error(s, "{\"cmd\":\"reset\",\"minutes\":-1}"));
        assertTrue(error(s, "{\"cmd\":\"reset\",\"control\":[1]}")
                .startsWith("reset: \"control\": 1 is the home goalkeeper, who always plays by the rules"));
        assertEquals("reset: \"control\": 12 is not the shirt number of a home player; the outfield numbers are "
                + "2, 3, 4, 5, 6, 7, 8, 9, 10, 11", error(s, "{\"cmd\":\"reset\",\"control\":[12]}"));
        assertEquals("reset: \"control\": 7 is listed twice", error(s, "{\"cmd\":\"reset\",\"control\":[7,7]}"));
        assertTrue(error(s, "{\"cmd\":\"reset\",\"control\":[]}").startsWith("reset: \"control\" lists nobody"));
        assertTrue(error(s, "{\"cmd\":\"reset\",\"control\":7}").startsWith("reset: \"control\" must be an array such as [7,9]"));
        assertEquals("reset: \"rewards\" must be \"decomposed\" or \"goal\", got \"points\"",
                error(s, "{\"cmd\":\"reset\",\"rewards\":\"points\"}"));
        String policy = error(s, "{\"cmd\":\"reset\",\"away\":\"ruel\"}");
        assertTrue(policy.startsWith("reset: \"away\": expected random, rule, rule:easy") && policy.endsWith("got \"ruel\""), policy);
        assertTrue(error(s, "{\"cmd\":\"reset\",\"replay\":\"" + tmp + "\"}").startsWith("reset: \"replay\": "));
        assertTrue(error(s, "{\"cmd\":\"reset\",\"home_sheet\":\"" + tmp.resolve("none.csv") + "\"}").contains("none.csv"));

        Map<String, Object> obs = ServeScript.parse(s.handle("{\"cmd\":\"reset\",\"control\":[7]}"));
        assertEquals(List.of("7"), List.copyOf(ServeScript.decide(obs).keySet()));
        assertEquals("step: \"actions\" is missing: give one action id for each player in \"decide\", such as "
                + "{\"cmd\":\"step\",\"actions\":{\"7\":16}}", error(s, "{\"cmd\":\"step\"}"));
        assertEquals("step: no action for player 7, who must decide now (asked: 7)", error(s, "{\"cmd\":\"step\",\"actions\":{}}"));
        assertEquals("step: player 9 was not asked to decide now (asked: 7)", error(s, "{\"cmd\":\"step\",\"actions\":{\"7\":3,\"9\":3}}"));
        assertEquals("step: \"x\" is not the shirt number of a home player (asked: 7)", error(s, "{\"cmd\":\"step\",\"actions\":{\"x\":3}}"));
        assertEquals("step: the action of player 7 must be an action id 1-28, got \"3\"", error(s, "{\"cmd\":\"step\",\"actions\":{\"7\":\"3\"}}"));
        assertEquals("step: action 20 (Normal shoot) is not legal for player 7 now: he does not have the ball; legal: "
                + "[1,2,3,4,5,6,7,8,9,10,11,12,13,19,23,24,25,26,27,28]", error(s, "{\"cmd\":\"step\",\"actions\":{\"7\":20}}"));
        assertTrue(error(s, "[1]").startsWith("a request is a JSON object such as {\"cmd\":\"reset\"}, got [1]"));
        // After all that, the match is where it was: the kick-off, player 7 to decide.
        ServeScript.parse(s.handle("{\"cmd\":\"step\",\"actions\":{\"7\":3}}"));
        assertEquals("{\"closed\":true}", s.handle("{\"cmd\":\"close\"}"));
        assertTrue(s.closed());
    }

    @Test
    void afterTheFinalWhistleAStepIsRefusedAndAResetStartsAgain() {
        ServeSession s = new ServeSession();
        String reset = "{\"cmd\":\"reset\",\"seed\":2,\"minutes\":0.2,\"control\":[5]}";
        ServeScript.Played p = ServeScript.play(s::handle, reset, 1, false, 1);
        assertEquals("step: the match is over (final whistle at 12.00 s); send reset for a new one, or close",
                error(s, "{\"cmd\":\"step\",\"actions\":{\"5\":3}}"));
        assertEquals(p.answers().get(0), s.handle(reset), "a new match from the same start");
    }

    @Test
    void goalRewardsAddUpToTheGoalDifference() {
        // Rule players around two random ones, against a random side: goals are scored.
        ServeScript.Played p = play("{\"cmd\":\"reset\",\"seed\":1,\"minutes\":4,\"control\":[3,10],\"away\":\"random\","
                + "\"rewards\":\"goal\"}", 3);
        List<?> score = (List<?>) p.last().get("score");
        int diff = ((BigDecimal) score.get(0)).intValue() - ((BigDecimal) score.get(1)).intValue();
        assertTrue(((BigDecimal) score.get(0)).intValue() + ((BigDecimal) score.get(1)).intValue() > 0, "goals: " + score);
        for (String n : List.of("3", "10")) {
            double sum = 0;
            for (String a : p.answers()) {
                Object r = ((Map<?, ?>) ServeScript.parse(a).get("rewards")).get(n);
                sum += r == null ? 0 : ((BigDecimal) r).doubleValue();
            }
            assertEquals(diff, sum, 1e-9, "player " + n);
        }
    }

    @Test
    void decomposedRewardsArePaidForTheSubtasks() {
        ServeScript.Played p = play("{\"cmd\":\"reset\",\"seed\":6,\"minutes\":1}", 4);
        double total = 0;
        for (String a : p.answers()) {
            for (Object r : ((Map<?, ?>) ServeScript.parse(a).get("rewards")).values()) {
                double v = ((BigDecimal) r).doubleValue();
                assertTrue(v >= 0 && v % 10 == 0, "Figure 5-1's rewards are tens: " + v);
                total += v;
            }
        }
        assertTrue(total > 1000, "a minute of play earns rewards: " + total);
    }

    @Test
    void aServedMatchIsRecordedWithTheClientsPlayersNamedClient() throws Exception {
        Path file = tmp.resolve("sub/served.qsr");
        ServeScript.Played p = play("{\"cmd\":\"reset\",\"seed\":8,\"minutes\":0.5,\"control\":[4,8],\"replay\":\"" + file + "\"}", 1);
        assertFalse(p.answers().get(p.answers().size() - 1).contains("replay_error"));
        Replay r = ReplayReader.read(file);
        assertTrue(r.complete());
        List<String> policies = r.info().policies();
        for (int i = 0; i < Match.PLAYERS; i++) {
            int number = r.info().player(i).number();
            boolean client = i < Match.TEAM_SIZE && (number == 4 || number == 8);
            assertEquals(client ? "client" : "rule", policies.get(i), r.info().label(i));
        }
        assertEquals(30.0, r.lastTime(), 1e-9);
        assertTrue(r.decisionCount() > 500);
        CliRunner render = CliRunner.run("render", file.toString(), "--at", "10", "--out", tmp.resolve("f.png").toString());
        assertEquals(0, render.code, render.err);
        assertTrue(qsoccer.view.InspectorText.html(r.info(), frameAt(r, 10), 6, r.decisionAt(6, 10))
                .contains("policy <b>client</b>"), "the inspector names the policy");
    }

    private static qsoccer.replay.Frame frameAt(Replay r, double t) {
        qsoccer.replay.Frame f = new qsoccer.replay.Frame();
        r.sample(t, f);
        return f;
    }

    @Test
    void theCommandReadsLinesAndAnswersEachWithOne() {
        String in = "\n  \r\n{\"cmd\":\"reset\",\"minutes\":0.1,\"control\":[7]}\r\n"
                + "x".repeat(ServeCommand.MAX_LINE + 10) + "\n"
                + "{\"cmd\":\"jump\"}\n"
                + "{\"cmd\":\"close\"}\n"
                + "{\"cmd\":\"reset\"}\n";
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        ServeCommand.serve(new StringReader(in), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        List<String> lines = bytes.toString(StandardCharsets.UTF_8).lines().toList();
        assertEquals(4, lines.size(), "blank lines get no answer; nothing after close: " + lines);
        assertTrue(lines.get(0).startsWith("{\"time\":0.00,"), lines.get(0));
        assertEquals("{\"error\":\"a request line is longer than 1048576 characters\"}", lines.get(1));
        assertTrue(lines.get(2).startsWith("{\"error\":\"unknown command"), lines.get(2));
        assertEquals("{\"closed\":true}", lines.get(3));
        // A last line without its line end is read; the end of input ends the session.
        bytes.reset();
        ServeCommand.serve(new StringReader("{\"cmd\":\"close\"}"), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        assertEquals("{\"closed\":true}\n", bytes.toString(StandardCharsets.UTF_8));
        bytes.reset();
        ServeCommand.serve(new StringReader(""), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        assertEquals("", bytes.toString(StandardCharsets.UTF_8));
    }

    @Test
    void errorsAreAsciiJsonWhateverTheyQuote() {
        ServeSession s = new ServeSession();
        String answer = s.handle("{\"cmd\":\"r\u00e9set\u2028\"}");
        assertTrue(answer.chars().allMatch(c -> c >= 0x20 && c < 0x7f), answer);
        assertEquals("unknown command \"r\u00e9set\u2028\"; the commands are reset, step and close",
                ServeScript.parse(answer).get("error"));
        assertNull(s.handle("   "));
        assertTrue(Files.notExists(tmp.resolve("x")));
    }
}
