package qsoccer.match;

import java.util.Locale;

/** One of the 23 player skills of the thesis's Table 4-2, declared in the table's order. */
public enum Skill {
    ACCEPT_BALL("Accept Ball"),
    AGGRESSIVE("Aggressive"),
    ATTACKING("Attacking"),
    BALANCE("Balance"),
    CROSSING("Crossing"),
    CURVE("Curve"),
    DEFENSIVE("Defensive"),
    DRIBBLE("Dribble"),
    HEADING("Heading"),
    LONG_SHOT("Long Shot"),
    MARKING("Marking"),
    JUMPING("Jumping"),
    PACE("Pace"),
    PASSING("Passing"),
    RESPOND("Respond"),
    SHOOT_ACCURACY("Shoot Accuracy"),
    SHOOT_POWER("Shoot Power"),
    SLIDING("Sliding"),
    STRENGTH("Strength"),
    TACKLE("Tackle"),
    TECHNIQUE("Technique"),
    FLAIR("Flair"),
    CONSISTENCE("Consistence");

    /** How many skills a player has. */
    public static final int COUNT = 23;

    private final String label;
    private final String column;

    Skill(String label) {
        this.label = label;
        // The CSV column is the constant's name in lower case, so the two can never drift apart.
        this.column = name().toLowerCase(Locale.ROOT);
    }

    /** The snake_case CSV column name, e.g. {@code accept_ball}. */
    public String column() {
        return column;
    }

    /** The table's human-readable name, e.g. {@code Accept Ball}. */
    public String label() {
        return label;
    }

    /** The 1-based row of Table 4-2. */
    public int number() {
        return ordinal() + 1;
    }
}
