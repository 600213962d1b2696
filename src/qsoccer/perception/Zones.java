package qsoccer.perception;

import qsoccer.physics.Pitch;

/**
 * The field's areas of thesis Figure 4-1 in a team's own frame (own goal line at x' = -55,
 * attacking +x'), as the encoder uses them.
 */
public final class Zones {
    private Zones() {}

    /** Depth of a penalty area from its goal line. */
    public static final double PENALTY_DEPTH = Pitch.PENALTY_DEPTH;
    /** Half width of a penalty area (40.32 m wide). */
    public static final double PENALTY_HALF_WIDTH = Pitch.PENALTY_HALF_WIDTH;
    /** The long-shot area runs from the penalty area's edge to 30 m from the goal line. */
    public static final double LONG_SHOT_FAR = 30.0;
    /** A wing is everything wider than the penalty area. */
    public static final double WING_INNER = Pitch.PENALTY_HALF_WIDTH;
    /** The centering area is the part of a wing beyond x' = 30. */
    public static final double CENTERING_FROM_X = 30.0;
    /** The centre area is the middle strip |y'| <= 12.5. */
    public static final double CENTRE_HALF_WIDTH = 12.5;
    /** Thirds of the length: x' < -18.33, between, x' > 18.33. */
    public static final double THIRD = Pitch.LENGTH / 6.0;

    /** Inside the own penalty area (16.5 m x 40.32 m at x' = -55). */
    public static boolean inOwnPenaltyArea(double ox, double oy) {
        return ox <= -Pitch.HALF_LENGTH + PENALTY_DEPTH && Math.abs(oy) <= PENALTY_HALF_WIDTH;
    }

    /** Inside the opponent penalty area (at x' = +55). */
    public static boolean inOpponentPenaltyArea(double ox, double oy) {
        return inOwnPenaltyArea(-ox, oy);
    }

    /** 16.5-30 m from the own goal line, |y'| <= 20.16. */
    public static boolean inOwnLongShotArea(double ox, double oy) {
        double d = ox + Pitch.HALF_LENGTH;
        return d > PENALTY_DEPTH && d <= LONG_SHOT_FAR && Math.abs(oy) <= PENALTY_HALF_WIDTH;
    }

    /** 16.5-30 m from the opponent goal line, |y'| <= 20.16. */
    public static boolean inOpponentLongShotArea(double ox, double oy) {
        return inOwnLongShotArea(-ox, oy);
    }

    /** |y'| > 20.16. */
    public static boolean inWing(double oy) {
        return Math.abs(oy) > WING_INNER;
    }

    /** A wing with x' > 30. */
    public static boolean inCenteringArea(double ox, double oy) {
        return inWing(oy) && ox > CENTERING_FROM_X;
    }

    /** |y'| <= 12.5. */
    public static boolean inCentre(double oy) {
        return Math.abs(oy) <= CENTRE_HALF_WIDTH;
    }

    /** 0 defensive third (x' < -18.33), 1 midfield, 2 attacking third (x' > 18.33). */
    public static int third(double ox) {
        if (ox < -THIRD) {
            return 0;
        }
        return ox > THIRD ? 2 : 1;
    }
}
