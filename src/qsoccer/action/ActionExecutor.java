package qsoccer.action;

import qsoccer.match.Player;

/** Starts the chosen action of a player and steps its behaviour each tick until it ends. */
public final class ActionExecutor {
    private final Behaviour[] behaviours = new Behaviour[Action.COUNT + 1];
    private final ActionContext context;

    /** An executor acting through the given context. */
    public ActionExecutor(ActionContext context) {
        this.context = context;
        put(Action.TURN_TO_BALL, Moves.TURN_TO_BALL);
        put(Action.BLOCKING_SHOOT, Moves.BLOCKING_SHOOT);
        put(Action.ZONE_DEFENSE, Moves.ZONE_DEFENSE);
        put(Action.MAN_TO_MAN, Moves.MAN_TO_MAN);
        put(Action.MARKING, Moves.MARKING);
        put(Action.DEFENSE_1, Moves.DEFENSE_1);
        put(Action.DEFENSE_2, Moves.DEFENSE_2);
        put(Action.DEFENSE_3, Moves.DEFENSE_3);
        put(Action.CHASE_BALL, Moves.CHASE_BALL);
        put(Action.FINDING_SPACE, Moves.FINDING_SPACE);
        put(Action.ATTACK_1, Moves.ATTACK_1);
        put(Action.ATTACK_2, Moves.ATTACK_2);
        put(Action.ATTACK_3, Moves.ATTACK_3);
        put(Action.DRIBBLE, Moves.DRIBBLE);
        put(Action.LONG_PASS, Kicks.LONG_PASS);
        put(Action.SHORT_PASS, Kicks.SHORT_PASS);
        put(Action.THROUGH_PASS, Kicks.THROUGH_PASS);
        put(Action.CENTERING, Kicks.CENTERING);
        put(Action.HEADING_PASS, Kicks.HEADING_PASS);
        put(Action.NORMAL_SHOOT, Kicks.NORMAL_SHOOT);
        put(Action.LONG_SHOOT, Kicks.LONG_SHOOT);
        put(Action.LOOP_SHOOT, Kicks.LOOP_SHOOT);
        put(Action.VOLLEY_SHOOT, Kicks.VOLLEY_SHOOT);
        put(Action.HEADING_SHOOT, Kicks.HEADING_SHOOT);
        put(Action.OVERHEAD_KICK, Kicks.OVERHEAD_KICK);
        put(Action.TACKLE, Challenges.TACKLE);
        put(Action.SLIDING, Challenges.SLIDING);
        put(Action.TURNING, Moves.TURNING);
        for (int id = 1; id <= Action.COUNT; id++) {
            if (behaviours[id] == null) {
                throw new IllegalStateException("no behaviour for action " + id);
            }
        }
    }

    private void put(Action a, Behaviour b) {
        behaviours[a.id()] = b;
    }

    /** Starts action {@code id} (1-28) for player p. */
    public void start(Player p, int id) {
        p.action = id;
        p.actionStart = context.now();
        p.actionPhase = 0;
        p.actionTarget = -1;
        p.actionX = p.x;
        p.actionY = p.y;
        behaviours[id].start(context, p);
    }

    /** Steps p's current action; once it has ended he waits for his next decision facing the ball. */
    public void tick(Player p) {
        if (p.action == 0 || p.actionPhase == DONE) {
            Moves.faceBall(context, p);
            return;
        }
        if (behaviours[p.action].tick(context, p)) {
            p.actionPhase = DONE;
        }
    }

    /** Phase value of an action that has ended. */
    static final int DONE = -1;
}
