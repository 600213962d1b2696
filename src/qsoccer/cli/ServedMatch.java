package qsoccer.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import qsoccer.action.Action;
import qsoccer.io.BadInputException;
import qsoccer.io.Json;
import qsoccer.learn.RewardScheme;
import qsoccer.learn.RewardTracker;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.Side;
import qsoccer.perception.Inputs;
import qsoccer.policy.Decision;
import qsoccer.replay.Recorder;
import qsoccer.sim.Simulation;
import qsoccer.sim.TraceWriter;

/**
 * One match of a {@code serve} session: the simulation stepped to the controlled players'
 * decisions, their rewards and the match's events since the last observation, and the replay
 * being recorded; it writes each observation as one line of JSON.
 */
final class ServedMatch {
    // The legal actions as the observation lists them, for a player without and with the ball.
    private static final String LEGAL_WITHOUT = legalList(false);
    private static final String LEGAL_WITH = legalList(true);

    private final Simulation sim;
    private final Match match;
    // Home slots the client decides for, and what each has earned since his last decision.
    private final boolean[] controlled;
    private final double[] earned = new double[Match.TEAM_SIZE];
    private final String[] numbers = new String[Match.PLAYERS];
    private final List<MatchEvent> events = new ArrayList<>();
    private final Recorder recorder;
    private final Path replay;
    private final StringBuilder line = new StringBuilder(4096);
    private boolean done;

    /**
     * Prepares a match whose home players in {@code controlled} (slots) have the client policy;
     * call {@link #start} to play it to their first decision.
     *
     * @param replay the file to write the replay to at the final whistle, or null for none
     */
    ServedMatch(Simulation sim, long seed, boolean[] controlled, RewardScheme scheme, Path replay) {
        this.sim = sim;
        this.match = sim.match();
        this.controlled = controlled.clone();
        for (int i = 0; i < Match.PLAYERS; i++) {
            numbers[i] = Integer.toString(match.player(i).sheet.number());
        }
        // The first kick-off happened before anyone could listen.
        events.add(Recorder.firstKickOff(match));
        sim.addMatchListener(events::add);
        new RewardTracker(Side.HOME, sim, scheme, controlled, new RewardTracker.Receiver() {
            @Override
            public void decided(int slot, Decision d, int action) {
                // The client has the decision; only the rewards are summed here.
            }

            @Override
            public void reward(int slot, double reward) {
                earned[slot] += reward;
            }

            @Override
            public void rewardEarlier(int slot, int back, double reward) {
                // Told when it comes, as every reward: the client sees the kick's outcome now.
                earned[slot] += reward;
            }
        });
        this.replay = replay;
        this.recorder = replay == null ? null : Recorder.attach(sim, seed);
    }

    /** Plays to the first decision of the controlled players; the observation. */
    String start() {
        return playOn();
    }

    /** Whether the final whistle has gone. */
    boolean done() {
        return done;
    }

    /**
     * Takes the actions of the players asked to decide (shirt number to action id), checking
     * all of them before any is taken, and plays on to the next decision; the observation.
     *
     * @throws BadInputException for a missing, unasked, unknown or illegal action (nothing changed)
     */
    String step(Map<String, Object> actions) {
        if (done) {
            throw new BadInputException(String.format(java.util.Locale.ROOT,
                    "the match is over (final whistle at %.2f s); send reset for a new one, or close", match.time()));
        }
        int[] chosen = new int[Match.TEAM_SIZE];
        for (Map.Entry<String, Object> e : actions.entrySet()) {
            int slot = askedSlot(e.getKey());
            chosen[slot] = action(e.getKey(), e.getValue(), sim.lastDecision(slot));
        }
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (sim.mustDecide(slot) && chosen[slot] == 0) {
                throw new BadInputException("no action for player " + numbers[slot] + ", who must decide now (asked: "
                        + asked() + ")");
            }
        }
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (chosen[slot] != 0) {
                sim.decide(slot, chosen[slot]);
            }
        }
        return playOn();
    }

    /** The home slot of a player asked to decide, by the shirt number the observation wrote. */
    private int askedSlot(String number) {
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (numbers[slot].equals(number)) {
                if (!sim.mustDecide(slot)) {
                    throw new BadInputException("player " + number + " was not asked to decide now (asked: " + asked() + ")");
                }
                return slot;
            }
        }
        throw new BadInputException("\"" + number + "\" is not the shirt number of a home player (asked: " + asked() + ")");
    }

    /** The action id given for a player, checked to be legal for him now. */
    private static int action(String number, Object value, Decision d) {
        int id = ServeRequests.wholeNumber(value, -1);
        if (id < 1 || id > Action.COUNT) {
            throw new BadInputException("the action of player " + number + " must be an action id 1-" + Action.COUNT
                    + ", got " + ServeRequests.shown(value));
        }
        if (!d.legal(id)) {
            boolean has = hasBall(d);
            throw new BadInputException("action " + id + " (" + Action.of(id).label() + ") is not legal for player " + number
                    + " now: he " + (has ? "has" : "does not have") + " the ball; legal: " + legalList(has));
        }
        return id;
    }

    /** Whether the decision is one with the ball (its legal actions say: dribbling needs the ball). */
    private static boolean hasBall(Decision d) {
        return d.legal(Action.DRIBBLE.id());
    }

    /** The shirt numbers asked to decide now, for messages. */
    private String asked() {
        StringBuilder b = new StringBuilder();
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (sim.mustDecide(slot)) {
                b.append(b.length() == 0 ? "" : ", ").append(numbers[slot]);
            }
        }
        return b.length() == 0 ? "nobody" : b.toString();
    }

    private String playOn() {
        if (!sim.playToClientDecision()) {
            done = true;
        }
        String replayError = null;
        if (done && recorder != null) {
            try {
                recorder.write(replay);
            } catch (BadInputException e) {
                replayError = "replay not written: " + e.getMessage();
            }
        }
        return observation(replayError);
    }

    /** The observation as one line of JSON, without the line end; rewards and events told are cleared. */
    private String observation(String replayError) {
        StringBuilder b = line;
        b.setLength(0);
        b.append("{\"time\":");
        TraceWriter.appendTime(b, match.time());
        b.append(",\"score\":[").append(match.goals(Side.HOME)).append(',').append(match.goals(Side.AWAY))
                .append("],\"done\":").append(done).append(",\"decide\":{");
        boolean first = true;
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (sim.mustDecide(slot)) {
                Decision d = sim.lastDecision(slot);
                b.append(first ? "\"" : ",\"").append(numbers[slot]).append("\":{\"inputs\":\"");
                Inputs.append(b, d.inputs);
                b.append("\",\"legal\":").append(hasBall(d) ? LEGAL_WITH : LEGAL_WITHOUT).append('}');
                first = false;
            }
        }
        b.append("},\"rewards\":{");
        first = true;
        for (int slot = 0; slot < Match.TEAM_SIZE; slot++) {
            if (controlled[slot] && (done || sim.mustDecide(slot))) {
                b.append(first ? "\"" : ",\"").append(numbers[slot]).append("\":");
                number(b, earned[slot]);
                earned[slot] = 0;
                first = false;
            }
        }
        b.append("},\"events\":[");
        for (int k = 0; k < events.size(); k++) {
            if (k > 0) {
                b.append(',');
            }
            event(b, events.get(k));
        }
        events.clear();
        b.append(']');
        if (replayError != null) {
            b.append(",\"replay_error\":");
            Json.string(b, replayError);
        }
        return b.append('}').toString();
    }

    /** One event: {@code {"t":12.35,"type":"pass","side":"home","player":"home-7","other":"home-9","action":16}}. */
    private void event(StringBuilder b, MatchEvent e) {
        b.append("{\"t\":");
        TraceWriter.appendTime(b, e.time());
        b.append(",\"type\":\"").append(e.type().name().toLowerCase(java.util.Locale.ROOT)).append('"');
        if (e.side() != null) {
            b.append(",\"side\":\"").append(e.side().label()).append('"');
        }
        if (e.player() >= 0) {
            b.append(",\"player\":\"").append(label(e.player())).append('"');
        }
        if (e.other() >= 0) {
            b.append(",\"other\":\"").append(label(e.other())).append('"');
        }
        if (e.actionId() > 0) {
            b.append(",\"action\":").append(e.actionId());
        }
        switch (e.type()) {
            case TACKLE -> b.append(",\"won\":").append(e.success());
            case SAVE -> b.append(",\"on_target\":").append(e.success());
            default -> {
            }
        }
        b.append('}');
    }

    /** A player as {@code export} names him: {@code home-7}, {@code away-1}. */
    private String label(int i) {
        return match.player(i).side.label() + "-" + numbers[i];
    }

    /** A reward: a whole number as one (every scheme's rewards are), else Java's shortest exact text. */
    private static void number(StringBuilder b, double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            b.append((long) v);
        } else {
            b.append(v);
        }
    }

    private static String legalList(boolean hasBall) {
        StringBuilder b = new StringBuilder("[");
        int mask = Action.legalMask(hasBall);
        for (int id = 1; id <= Action.COUNT; id++) {
            if (Action.inMask(mask, id)) {
                b.append(b.length() > 1 ? "," : "").append(id);
            }
        }
        return b.append(']').toString();
    }
}
