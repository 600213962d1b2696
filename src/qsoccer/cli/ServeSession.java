package qsoccer.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;

import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.io.Json;
import qsoccer.learn.DecomposedRewards;
import qsoccer.learn.GoalRewards;
import qsoccer.learn.RewardScheme;
import qsoccer.match.Match;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.policy.ClientPolicy;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.Simulation;

/**
 * A {@code serve} session: one request line in, one response line out. A bad request is
 * answered with {@code {"error":"..."}} and leaves the session as it was: a reset is built whole
 * before it replaces the match, and a step's actions are all checked before any is taken.
 */
final class ServeSession {
    static final Set<String> RESET_FIELDS = Set.of("cmd", "seed", "minutes", "control", "home", "away", "rewards",
            "replay", "home_sheet", "away_sheet");
    static final Set<String> STEP_FIELDS = Set.of("cmd", "actions");
    static final Set<String> CLOSE_FIELDS = Set.of("cmd");
    static final String CLOSED = "{\"closed\":true}";

    private ServedMatch match;
    private boolean closed;

    /** Whether a close request ended the session. */
    boolean closed() {
        return closed;
    }

    /**
     * The response to one request line (without its line end), or null for a blank line, which
     * is no request.
     */
    String handle(String line) {
        if (line.isBlank()) {
            return null;
        }
        Object parsed;
        try {
            parsed = Json.parse(line);
        } catch (BadInputException e) {
            return error(e.getMessage());
        }
        if (!(parsed instanceof Map)) {
            return error("a request is a JSON object such as {\"cmd\":\"reset\"}, got " + ServeRequests.shown(parsed));
        }
        @SuppressWarnings("unchecked")
        Map<String, Object> request = (Map<String, Object>) parsed;
        Object cmd = request.get("cmd");
        if (cmd == null) {
            return error("a request needs \"cmd\": \"reset\", \"step\" or \"close\"");
        }
        try {
            if (cmd.equals("reset")) {
                return reset(request);
            }
            if (cmd.equals("step")) {
                return step(request);
            }
            if (cmd.equals("close")) {
                ServeRequests.onlyFields(request, CLOSE_FIELDS);
                closed = true;
                return CLOSED;
            }
        } catch (BadInputException e) {
            return error(cmd + ": " + e.getMessage());
        }
        return error("unknown command " + ServeRequests.shown(cmd) + "; the commands are reset, step and close");
    }

    static String error(String message) {
        StringBuilder b = new StringBuilder("{\"error\":");
        Json.string(b, message);
        return b.append('}').toString();
    }

    private String step(Map<String, Object> request) {
        ServeRequests.onlyFields(request, STEP_FIELDS);
        if (match == null) {
            throw new BadInputException("no match yet; send reset first");
        }
        Map<String, Object> actions = ServeRequests.object(request, "actions", "{\"7\":16}");
        if (actions == null) {
            throw new BadInputException("\"actions\" is missing: give one action id for each player in \"decide\", "
                    + "such as {\"cmd\":\"step\",\"actions\":{\"7\":16}}");
        }
        return match.step(actions);
    }

    private String reset(Map<String, Object> request) {
        ServeRequests.onlyFields(request, RESET_FIELDS);
        long seed = ServeRequests.integer(request, "seed", MatchCommand.DEFAULT_SEED, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = ServeRequests.number(request, "minutes", MatchCommand.DEFAULT_MINUTES, 0, 1000);
        if (minutes * 60 < Match.DT) {
            throw new BadInputException("\"minutes\" must be at least one time step of the match (" + Match.DT + " s)");
        }
        String scheme = ServeRequests.text(request, "rewards", "decomposed");
        RewardScheme rewards = switch (scheme) {
            case "decomposed" -> new DecomposedRewards();
            case "goal" -> new GoalRewards();
            default -> throw new BadInputException("\"rewards\" must be \"decomposed\" or \"goal\", got "
                    + ServeRequests.shown(scheme));
        };
        Path homeSheetFile = file(request, "home_sheet");
        Path awaySheetFile = file(request, "away_sheet");
        TeamSheet home = homeSheetFile == null ? TeamSheet.defaultHome() : TeamSheet.load(homeSheetFile);
        TeamSheet away = awaySheetFile == null ? TeamSheet.defaultAway() : TeamSheet.load(awaySheetFile);
        boolean[] controlled = controlled(request, home);
        String homeWord = ServeRequests.text(request, "home", "rule");
        String awayWord = ServeRequests.text(request, "away", "rule");
        Path replay = replay(request, homeWord, awayWord, homeSheetFile, awaySheetFile);
        Policy[] policies = new Policy[Match.PLAYERS];
        side(policies, 0, home, "home", homeWord);
        side(policies, Match.TEAM_SIZE, away, "away", awayWord);
        Policy client = new ClientPolicy();
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (controlled[slot]) {
                policies[slot] = client;
            }
        }
        Simulation sim = new Simulation(home, away, minutes, seed, policies);
        ServedMatch next = new ServedMatch(sim, seed, controlled, rewards, replay);
        String observation = next.start();
        match = next;
        return observation;
    }

    /** The policies of one side from its word, through the command line's own reading of it. */
    private static void side(Policy[] all, int first, TeamSheet sheet, String field, String word) {
        try {
            Teams.fill(all, first, sheet, field, word);
        } catch (BadInputException e) {
            throw named(e, field);
        }
    }

    /** The command line's message for option {@code --field}, reworded for the request's field. */
    private static BadInputException named(BadInputException e, String field) {
        String m = e.getMessage();
        String option = "--" + field;
        if (m.startsWith(option)) {
            return new BadInputException("\"" + field + "\"" + m.substring(option.length()));
        }
        return new BadInputException("\"" + field + "\": " + m);
    }

    private static Path file(Map<String, Object> request, String field) {
        String text = ServeRequests.text(request, field, null);
        if (text == null) {
            return null;
        }
        if (text.isBlank()) {
            throw new BadInputException("\"" + field + "\": empty file name");
        }
        try {
            return Options.path("--" + field, text);
        } catch (BadInputException e) {
            throw named(e, field);
        }
    }

    /** The home slots the client decides for: the shirt numbers in "control", all ten outfielders without it. */
    private static boolean[] controlled(Map<String, Object> request, TeamSheet home) {
        boolean[] c = new boolean[Match.TEAM_SIZE];
        List<Object> numbers = ServeRequests.array(request, "control", "[7,9]");
        List<String> outfield = home.players().stream().filter(p -> p.role() != Role.GK).map(PlayerSheet::number).sorted()
                .map(String::valueOf).toList();
        if (numbers == null) {
            for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
                c[slot] = home.players().get(slot).role() != Role.GK;
            }
            return c;
        }
        if (numbers.isEmpty()) {
            throw new BadInputException("\"control\" lists nobody; give home outfield shirt numbers ("
                    + String.join(", ", outfield) + "), or leave it out for all ten");
        }
        for (Object v : numbers) {
            int n = ServeRequests.wholeNumber(v, Integer.MIN_VALUE);
            int slot = -1;
            for (int k = 0; k < Match.TEAM_SIZE; k++) {
                if (home.players().get(k).number() == n) {
                    slot = k;
                }
            }
            if (slot < 0) {
                throw new BadInputException("\"control\": " + ServeRequests.shown(v) + " is not the shirt number of a "
                        + "home player; the outfield numbers are " + String.join(", ", outfield));
            }
            if (home.players().get(slot).role() == Role.GK) {
                throw new BadInputException("\"control\": " + n + " is the home goalkeeper, who always plays by the rules "
                        + "(the keeper is not trained); the outfield numbers are " + String.join(", ", outfield));
            }
            if (c[slot]) {
                throw new BadInputException("\"control\": " + n + " is listed twice");
            }
            c[slot] = true;
        }
        return c;
    }

    /** The replay file, checked now: writable, and not a file the session reads or its own output. */
    private static Path replay(Map<String, Object> request, String homeWord, String awayWord, Path homeSheet,
            Path awaySheet) {
        Path replay = file(request, "replay");
        if (replay == null) {
            return null;
        }
        try {
            AtomicFiles.checkWritable(replay);
            Options.notSameFile("replay", replay, "the home_sheet file", homeSheet);
            Options.notSameFile("replay", replay, "the away_sheet file", awaySheet);
            for (String[] side : new String[][] {{"home", homeWord}, {"away", awayWord}}) {
                String word = side[1];
                if (!Lineups.isWord(word) && !word.isBlank()) {
                    Options.notInside("replay", replay, "the " + side[0] + " model folder", Options.path("--" + side[0], word));
                }
            }
        } catch (BadInputException e) {
            throw named(e, "replay");
        }
        if (isStandardOutput(replay)) {
            throw new BadInputException("\"replay\": " + replay + " is the standard output, which carries the responses");
        }
        return replay;
    }

    private static boolean isStandardOutput(Path p) {
        Path out = Path.of("/dev/stdout");
        try {
            return Files.exists(p) && Files.exists(out) && Files.isSameFile(p, out);
        } catch (IOException | SecurityException e) {
            return false;
        }
    }
}
