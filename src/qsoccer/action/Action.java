package qsoccer.action;

/**
 * The 28 high-level actions of thesis Table 4-3, with IDs 1-28 and the table's "with ball" column
 * as the rule of legality: YES only with the ball, NO only without it, EITHER both ways.
 * Each constant's comment says how it is executed (see the behaviour classes for the code).
 */
public enum Action {
    /** Turn on the spot to face the ball's known position. */
    TURN_TO_BALL(1, "Turn to ball", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Stand on the line from the ball to the own goal, 4 m from the ball, to block a shot. */
    BLOCKING_SHOOT(2, "Blocking shoot", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Return to one's formation position, which slides with the ball. */
    ZONE_DEFENSE(3, "Play zone defense", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Take the known opponent nearest one's zone and stay 2 m goal-side of him. */
    MAN_TO_MAN(4, "Play man to man defense", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Mark the nearest known opponent tightly, on his line to the ball, to deny him a pass. */
    MARKING(5, "Marking opponent player", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Defense type 1: press the ball carrier: cut him off 1 m goal-side of where he is running. */
    DEFENSE_1(6, "Play defense type 1", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Defense type 2: hold the defensive line between ball and own goal at one's line's depth. */
    DEFENSE_2(7, "Play defense type 2", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Defense type 3: cover behind the pressing teammate, on the ball's line to the own goal. */
    DEFENSE_3(8, "Play defense type 3", Type.DEFENSIVE_MOVE, WithBall.NO),
    /** Without the ball run to intercept it; with it, shield it from the nearest opponent. */
    CHASE_BALL(9, "Chase ball", Type.ATTACKING_MOVE, WithBall.EITHER),
    /** Move (or dribble) to the point near one's position farthest from known opponents. */
    FINDING_SPACE(10, "Finding space (Overlap run)", Type.ATTACKING_MOVE, WithBall.EITHER),
    /** Attack type 1: run (or dribble) toward the opponent penalty area. */
    ATTACK_1(11, "Play attack type 1", Type.ATTACKING_MOVE, WithBall.EITHER),
    /** Attack type 2: run (or dribble) wide up one's wing. */
    ATTACK_2(12, "Play attack type 2", Type.ATTACKING_MOVE, WithBall.EITHER),
    /** Attack type 3: support the ball carrier from 8 m behind for a safe pass (with it: drop back). */
    ATTACK_3(13, "Play attack type 3", Type.ATTACKING_MOVE, WithBall.EITHER),
    /** Run with the ball toward the opponent goal, swerving away from opponents in front. */
    DRIBBLE(14, "Dribble", Type.ATTACKING_MOVE, WithBall.YES),
    /**
     * A lofted pass to the most advanced known teammate, preferring one 20 m or more away with
     * room and a free start (Passing, Shoot Power).
     */
    LONG_PASS(15, "Long pass", Type.PASSING, WithBall.YES),
    /** A ground pass to the best-scored teammate: forward, about 15 m, free lane, room (Passing, Technique). */
    SHORT_PASS(16, "Short pass", Type.PASSING, WithBall.YES),
    /** A firm ground pass into the space 7 m ahead of the best-placed forward teammate (Passing, Flair). */
    THROUGH_PASS(17, "Through pass", Type.PASSING, WithBall.YES),
    /** A lofted cross into the opponent penalty area (Crossing, Curve). */
    CENTERING(18, "Centering", Type.PASSING, WithBall.YES),
    /**
     * Head the ball on to a teammate: meet a ball in the air, or with it at the feet, flick it on
     * (Heading, Jumping). While an opponent holds the ball (19, 23-25): hold the defensive line.
     */
    HEADING_PASS(19, "Heading", Type.PASSING, WithBall.EITHER),
    /** A driven shot at the corner away from the keeper (Shoot Accuracy, Shoot Power). */
    NORMAL_SHOOT(20, "Normal shoot", Type.SHOOTING, WithBall.YES),
    /** A harder shot from distance (Long Shot, Shoot Power). */
    LONG_SHOOT(21, "Long shoot", Type.SHOOTING, WithBall.YES),
    /** A chip that drops under the bar (Technique, Curve). */
    LOOP_SHOOT(22, "Loop shoot", Type.SHOOTING, WithBall.YES),
    /** Strike the ball first time (a half-volley from the feet) (Technique, Shoot Power); see 19 without it. */
    VOLLEY_SHOOT(23, "Volley shoot", Type.SHOOTING, WithBall.EITHER),
    /** Head the ball at goal (Heading, Jumping); see 19 without it. */
    HEADING_SHOOT(24, "Heading", Type.SHOOTING, WithBall.EITHER),
    /** A bicycle kick at goal (Technique, Jumping, Balance); see 19 without it. */
    OVERHEAD_KICK(25, "Over head kick", Type.SHOOTING, WithBall.EITHER),
    /** Close in on the carrier and tackle within 1.4 m (Tackle, Aggressive, Strength, Defensive). */
    TACKLE(26, "Tackle", Type.INTERCEPTION, WithBall.NO),
    /** Slide in from up to 2.4 m (Sliding); won or lost, the tackler is down for 1.2 s. */
    SLIDING(27, "Sliding", Type.INTERCEPTION, WithBall.NO),
    /** Without the ball turn 120 degrees to look for it; with it, turn to face the opponent goal. */
    TURNING(28, "Turning", Type.COMBINATION, WithBall.EITHER);

    /** Number of actions. */
    public static final int COUNT = 28;

    /**
     * The name shown to a user: Table 4-3's, with the type added where two actions share a name
     * (19 and 24 are both "Heading").
     */
    public String displayName() {
        return this == HEADING_PASS ? "Heading (pass)" : this == HEADING_SHOOT ? "Heading (shot)" : label();
    }

    /** Table 4-3's action types. */
    public enum Type { DEFENSIVE_MOVE, ATTACKING_MOVE, PASSING, SHOOTING, INTERCEPTION, COMBINATION }

    /** Table 4-3's "with ball" column. */
    public enum WithBall { YES, NO, EITHER }

    private static final Action[] BY_ID = values();
    private static final int MASK_WITH_BALL;
    private static final int MASK_WITHOUT_BALL;

    static {
        int with = 0;
        int without = 0;
        for (Action a : BY_ID) {
            if (a.legal(true)) {
                with |= 1 << (a.id - 1);
            }
            if (a.legal(false)) {
                without |= 1 << (a.id - 1);
            }
        }
        MASK_WITH_BALL = with;
        MASK_WITHOUT_BALL = without;
    }

    private final int id;
    private final String label;
    private final Type type;
    private final WithBall withBall;

    Action(int id, String label, Type type, WithBall withBall) {
        this.id = id;
        this.label = label;
        this.type = type;
        this.withBall = withBall;
    }

    /** The action's ID, 1-28. */
    public int id() {
        return id;
    }

    /** Table 4-3's description. */
    public String label() {
        return label;
    }

    /** Table 4-3's action type. */
    public Type type() {
        return type;
    }

    /** Table 4-3's "with ball" column. */
    public WithBall withBall() {
        return withBall;
    }

    /** Whether the action may be chosen by a player who has (or has not) the ball. */
    public boolean legal(boolean hasBall) {
        return switch (withBall) {
            case YES -> hasBall;
            case NO -> !hasBall;
            case EITHER -> true;
        };
    }

    /** The action with an ID 1-28. */
    public static Action of(int id) {
        if (id < 1 || id > COUNT) {
            throw new IllegalArgumentException("action id must be 1-28, got " + id);
        }
        return BY_ID[id - 1];
    }

    /** Legal actions as a bit mask, bit id-1 set for each legal action. */
    public static int legalMask(boolean hasBall) {
        return hasBall ? MASK_WITH_BALL : MASK_WITHOUT_BALL;
    }

    /** Whether action {@code id} is in {@code mask}. */
    public static boolean inMask(int mask, int id) {
        return (mask >>> (id - 1) & 1) != 0;
    }

    /** Whether a kick by this action counts as a pass (15-19) in the statistics. */
    public boolean isPass() {
        return id >= 15 && id <= 19;
    }

    /** Whether a kick by this action counts as a shot (20-25) in the statistics. */
    public boolean isShot() {
        return id >= 20 && id <= 25;
    }
}
