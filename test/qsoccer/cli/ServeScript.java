package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeSet;
import java.util.function.UnaryOperator;

import qsoccer.io.Json;
import qsoccer.perception.Inputs;

/**
 * A client of {@code serve} for tests: plays a match with random legal actions through any
 * server (a session in this process or the command's pipes), optionally sending the bad
 * requests of {@link #badRequests} on the way, and keeps every answer.
 */
final class ServeScript {
    private ServeScript() {}

    /** What a played match left: the answers to the good requests, and those to the bad ones. */
    record Played(List<String> answers, List<String> errors, Map<String, Object> last) {}

    @SuppressWarnings("unchecked")
    static Map<String, Object> parse(String line) {
        assertNotNull(line, "an answer");
        return (Map<String, Object>) Json.parse(line);
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> decide(Map<String, Object> obs) {
        return (Map<String, Object>) obs.get("decide");
    }

    @SuppressWarnings("unchecked")
    static List<Object> legal(Map<String, Object> obs, String number) {
        return (List<Object>) ((Map<String, Object>) decide(obs).get(number)).get("legal");
    }

    static String inputs(Map<String, Object> obs, String number) {
        @SuppressWarnings("unchecked")
        Map<String, Object> p = (Map<String, Object>) decide(obs).get(number);
        return (String) p.get("inputs");
    }

    /**
     * Plays from {@code reset} to the final whistle, choosing at random among the legal actions
     * (stream {@code seed}); with {@code bad}, sends the bad requests before every
     * {@code badEvery}-th step and expects each to be refused.
     */
    static Played play(UnaryOperator<String> server, String reset, long seed, boolean bad, int badEvery) {
        SplittableRandom rng = new SplittableRandom(seed);
        List<String> answers = new ArrayList<>();
        List<String> errors = new ArrayList<>();
        String first = server.apply(reset);
        answers.add(first);
        Map<String, Object> obs = parse(first);
        int steps = 0;
        while (obs.get("done") != Boolean.TRUE) {
            check(obs);
            if (bad && steps % badEvery == 0) {
                for (String b : badRequests(obs)) {
                    String e = server.apply(b);
                    Map<String, Object> m = parse(e);
                    assertEquals(1, m.size(), b + " -> " + e);
                    assertTrue(m.get("error") instanceof String s && !s.isBlank(), b + " -> " + e);
                    errors.add(e);
                }
            }
            StringBuilder step = new StringBuilder("{\"cmd\":\"step\",\"actions\":{");
            boolean firstOne = true;
            for (String n : decide(obs).keySet()) {
                List<Object> legal = legal(obs, n);
                step.append(firstOne ? "" : ",").append('"').append(n).append("\":").append(legal.get(rng.nextInt(legal.size())));
                firstOne = false;
            }
            String answer = server.apply(step.append("}}").toString());
            answers.add(answer);
            obs = parse(answer);
            steps++;
        }
        assertTrue(decide(obs).isEmpty(), "nobody decides after the final whistle");
        return new Played(answers, errors, obs);
    }

    /** An observation is what the protocol says: fields, inputs and legal actions that agree. */
    static void check(Map<String, Object> obs) {
        assertEquals(new TreeSet<>(List.of("time", "score", "done", "decide", "rewards", "events")), new TreeSet<>(obs.keySet()));
        assertFalse(decide(obs).isEmpty(), "someone must decide while the match runs");
        for (String n : decide(obs).keySet()) {
            String in = inputs(obs, n);
            assertTrue(in.matches("[01]{35}"), in);
            boolean has = Inputs.get(Inputs.parse(in), Inputs.I_HAVE_BALL);
            List<Object> legal = legal(obs, n);
            assertEquals(has ? 18 : 20, legal.size(), "legal actions with the ball " + has + ": " + legal);
            assertEquals(has, legal.contains(new BigDecimal(14)), "dribbling needs the ball");
            assertTrue(((Map<?, ?>) obs.get("rewards")).containsKey(n), "a reward for each decider");
        }
    }

    /**
     * One of each bad request the protocol names, made for this observation: malformed JSON, an
     * unknown command, a missing action, an illegal one, one for a player not asked, a reset
     * with a bad policy; and a few more (an unknown field, an action id out of range, a request
     * that is not an object).
     */
    static List<String> badRequests(Map<String, Object> obs) {
        List<String> asked = new ArrayList<>(decide(obs).keySet());
        String n = asked.get(0);
        List<Object> legal = legal(obs, n);
        int illegal = 1;
        while (legal.contains(new BigDecimal(illegal))) {
            illegal++;
        }
        StringBuilder all = new StringBuilder();
        StringBuilder missing = new StringBuilder();
        for (int k = 0; k < asked.size(); k++) {
            String a = "\"" + asked.get(k) + "\":" + legal(obs, asked.get(k)).get(0);
            all.append(k == 0 ? "" : ",").append(a);
            if (k > 0) {
                missing.append(missing.length() == 0 ? "" : ",").append(a);
            }
        }
        // The keeper (1) is never asked.
        String notAsked = all + ",\"1\":3";
        List<String> bad = new ArrayList<>(List.of(
                "{\"cmd\":\"step\",\"actions\":{" + all + "}",
                "{\"cmd\":\"jump\"}",
                "{\"cmd\":\"step\",\"actions\":{" + missing + "}}",
                "{\"cmd\":\"step\",\"actions\":{" + all.toString().replaceFirst("\"" + n + "\":\\d+", "\"" + n + "\":" + illegal) + "}}",
                "{\"cmd\":\"step\",\"actions\":{" + notAsked + "}}",
                "{\"cmd\":\"reset\",\"seed\":5,\"away\":\"no-such-policy\"}",
                "{\"cmd\":\"reset\",\"control\":[1]}",
                "{\"cmd\":\"step\",\"actions\":{" + all + "},\"speed\":2}",
                "{\"cmd\":\"step\",\"actions\":{" + all.toString().replaceFirst("\"" + n + "\":\\d+", "\"" + n + "\":29") + "}}",
                "{\"cmd\":\"step\"}",
                "[\"step\"]",
                "{\"actions\":{}}"));
        return bad;
    }
}
