package qsoccer.physics;

/**
 * The field's fixed dimensions in metres (SPEC World, thesis 4.1). Origin at the centre spot,
 * x along the length (goal lines at x = +-55), y across (side lines at y = +-37.5), z up.
 */
public final class Pitch {
    private Pitch() {}

    public static final double LENGTH = 110.0;
    public static final double WIDTH = 75.0;
    public static final double HALF_LENGTH = LENGTH / 2;
    public static final double HALF_WIDTH = WIDTH / 2;

    /** Half the distance between the inner faces of the posts (goal 7.32 m wide). */
    public static final double GOAL_HALF_WIDTH = 3.66;
    /** Height of the underside of the crossbar. */
    public static final double GOAL_HEIGHT = 2.44;
    /** How far the net reaches behind the goal line. */
    public static final double GOAL_DEPTH = 2.0;
    /** Radius of the posts and the crossbar (12 cm wide). */
    public static final double POST_RADIUS = 0.06;

    public static final double PENALTY_DEPTH = 16.5;
    public static final double PENALTY_HALF_WIDTH = 20.16;
    public static final double GOAL_AREA_DEPTH = 5.5;
    public static final double GOAL_AREA_HALF_WIDTH = 9.16;
    public static final double PENALTY_SPOT = 11.0;
    public static final double CENTRE_CIRCLE_RADIUS = 9.15;
}
