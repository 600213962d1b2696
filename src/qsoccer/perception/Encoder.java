package qsoccer.perception;

import static qsoccer.perception.Inputs.*;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.physics.Pitch;

/**
 * Encodes what a player perceives into the 35 binary inputs of thesis Table 4-4 (SPEC: The
 * 35-input encoder). Zones are in the player's own frame; other objects are what his memory holds
 * (younger than 3 s) or what his senses report now, never the truth. Team1 is his own team.
 */
public final class Encoder {
    /** Input 4: the ball within this distance is "close". */
    public static final double CLOSE_DISTANCE = 2.0;
    /** Input 5: the ball within this distance is "around". */
    public static final double AROUND_DISTANCE = 10.0;
    /** Input 6: an opponent this near ... */
    public static final double OBSTRUCTION_RANGE = 5.0;
    /** ... and within this angle of the heading obstructs. */
    public static final double OBSTRUCTION_HALF_ANGLE = Angles.rad(30);
    private static final double COS_OBSTRUCTION = Math.cos(OBSTRUCTION_HALF_ANGLE);
    /** Input 26: an opponent nearer than this to the passing lane blocks it. */
    public static final double LANE_CLEARANCE = 2.0;
    /** Input 27: the receiver must be at least this much nearer the opponent goal ... */
    public static final double THROUGH_GAIN = 5.0;
    /** ... with no opponent within this distance in front of him. */
    public static final double THROUGH_SPACE = 8.0;
    /** Input 28: the goal centre within this angle of the heading. */
    public static final double SHOOT_HALF_ANGLE = Angles.rad(45);
    private static final double COS_SHOOT = Math.cos(SHOOT_HALF_ANGLE);
    /** Input 29: within this distance of the opponent goal centre. */
    public static final double SHOOTING_RANGE = 30.0;

    private Encoder() {}

    /** The 35 inputs of player {@code self} at the match's current time, from his memory. */
    public static long encode(Match m, int self, Memory mem) {
        Player me = m.player(self);
        return encode(m, self, mem, me.cosHeading(), me.sinHeading());
    }

    /**
     * The same, given the cosine and sine of his heading ({@link Player#cosHeading()} and
     * {@link Player#sinHeading()}), which a decision computes once for this and the senses.
     */
    public static long encode(Match m, int self, Memory mem, double hx, double hy) {
        double now = m.time();
        Player me = m.player(self);
        Side side = me.side;
        int sign = side.attackSign();
        double ox = sign * me.x;
        double oy = sign * me.y;
        long b = 0;

        // 1, 2: the referee's call, known to all: which side last controlled the ball.
        Side last = m.lastControl();
        if (last == side) {
            b = set(b, TEAM_HAS_BALL);
        } else if (last != null) {
            b = set(b, OPPONENTS_HAVE_BALL);
        }
        // 3: he controls the ball now.
        boolean hasBall = m.controller() == self;
        if (hasBall) {
            b = set(b, I_HAVE_BALL);
        }
        // 4, 5: distance to the known ball.
        boolean ballKnown = hasBall || mem.known(Memory.BALL, now);
        double bwx = mem.x(Memory.BALL);
        double bwy = mem.y(Memory.BALL);
        if (hasBall) {
            bwx = m.ball().x;
            bwy = m.ball().y;
        }
        double ballDist = Planar.dist(me.x, me.y, bwx, bwy);
        if (ballKnown && ballDist <= CLOSE_DISTANCE) {
            b = set(b, CLOSE_TO_BALL);
        }
        if (ballKnown && ballDist <= AROUND_DISTANCE) {
            b = set(b, BALL_AROUND);
        }
        // 6: a known opponent within 5 m and within 30 degrees of the heading.
        int oppFirst = Match.first(side.opponent());
        // Which opponents he knows of (memory younger than 3 s), as bits from oppFirst: the lane
        // and space tests below loop over these alone.
        int knownOpp = knownMask(mem, oppFirst, now);
        for (int k = knownOpp; k != 0; k &= k - 1) {
            int j = oppFirst + Integer.numberOfTrailingZeros(k);
            double dx = mem.x(j) - me.x;
            double dy = mem.y(j) - me.y;
            double d2 = dx * dx + dy * dy;
            // Within 30 degrees of the heading: the offset's share along the heading is at least cos 30.
            if (d2 <= OBSTRUCTION_RANGE * OBSTRUCTION_RANGE
                    && dx * hx + dy * hy >= Math.sqrt(d2) * COS_OBSTRUCTION) {
                b = set(b, OBSTRUCTION);
                break;
            }
        }
        // 7-9: the ball is seen now in the left / centre / right sector.
        byte ballSensor = mem.sensor(Memory.BALL);
        if (ballSensor == Memory.LEFT) {
            b = set(b, BALL_IN_SENSOR_1);
        } else if (ballSensor == Memory.CENTRE) {
            b = set(b, BALL_IN_SENSOR_2);
        } else if (ballSensor == Memory.RIGHT) {
            b = set(b, BALL_IN_SENSOR_3);
        }
        // 10-12: an opponent is seen now in that sector.
        for (int j = oppFirst; j < oppFirst + Match.TEAM_SIZE; j++) {
            byte s = mem.sensor(j);
            if (s == Memory.LEFT) {
                b = set(b, OPPONENT_IN_SENSOR_1);
            } else if (s == Memory.CENTRE) {
                b = set(b, OPPONENT_IN_SENSOR_2);
            } else if (s == Memory.RIGHT) {
                b = set(b, OPPONENT_IN_SENSOR_3);
            }
        }
        // 13-19: field areas by his own position, in his own frame (own goal line at x' = -55;
        // the boundaries are Zones' named constants).
        // 13: in the own penalty area, the 16.5 m x 40.32 m box at x' = -55.
        if (Zones.inOwnPenaltyArea(ox, oy)) {
            b = set(b, IN_OWN_PENALTY_AREA);
        }
        // 14: in the opponent penalty area, the same box at x' = +55.
        if (Zones.inOpponentPenaltyArea(ox, oy)) {
            b = set(b, IN_OPPONENT_PENALTY_AREA);
        }
        // 15: in the own long-shot area, 16.5-30 m from the own goal line with |y| <= 20.16.
        if (Zones.inOwnLongShotArea(ox, oy)) {
            b = set(b, IN_OWN_LONG_SHOT_AREA);
        }
        // 16: in the opponent long-shot area, the same at the opponent goal.
        if (Zones.inOpponentLongShotArea(ox, oy)) {
            b = set(b, IN_OPPONENT_LONG_SHOT_AREA);
        }
        // 17: in a wing area, |y| > 20.16.
        if (Zones.inWing(oy)) {
            b = set(b, IN_WING);
        }
        // 18: in the centering area, a wing area with x' > 30.
        if (Zones.inCenteringArea(ox, oy)) {
            b = set(b, IN_CENTERING_AREA);
        }
        // 19: in the centre area, |y| <= 12.5.
        if (Zones.inCentre(oy)) {
            b = set(b, IN_CENTRE_AREA);
        }
        // 20-22: exactly one third holds him: x' < -18.33 / between / x' > 18.33.
        b = set(b, IN_DEFENSIVE_THIRD + Zones.third(ox));
        // 23-25: the third of the known ball; none when the ball is not known.
        if (ballKnown) {
            b = set(b, BALL_IN_DEFENSIVE_THIRD + Zones.third(sign * bwx));
        }
        // 26, 27: a known teammate with a free lane; a through pass if he is well ahead in space.
        int mateFirst = Match.first(side);
        // The teammates he knows of, himself left out, as bits from mateFirst.
        int knownMates = knownMask(mem, mateFirst, now) & ~(1 << (self - mateFirst));
        boolean canPass = false;
        boolean through = false;
        double myGoalDist = Planar.dist(ox, oy, Pitch.HALF_LENGTH, 0);
        for (int k = knownMates; k != 0 && !through; k &= k - 1) {
            int t = mateFirst + Integer.numberOfTrailingZeros(k);
            double tx = mem.x(t);
            double ty = mem.y(t);
            double tox = sign * tx;
            double toy = sign * ty;
            boolean ahead = Planar.dist(tox, toy, Pitch.HALF_LENGTH, 0) <= myGoalDist - THROUGH_GAIN;
            // Once one lane is free, only a teammate well ahead can still change an input (27):
            // the lanes to the others need no test.
            if (canPass && !ahead) {
                continue;
            }
            if (!laneFree(me.x, me.y, tx, ty, oppFirst, knownOpp, mem)) {
                continue;
            }
            canPass = true;
            if (ahead && spaceInFront(tox, toy, sign, oppFirst, knownOpp, mem)) {
                through = true;
            }
        }
        if (canPass) {
            b = set(b, CAN_PASS);
        }
        if (through) {
            b = set(b, CAN_THROUGH_PASS);
        }
        // 28: with the ball, facing the opponent goal centre within 45 degrees.
        double goalX = sign * Pitch.HALF_LENGTH;
        if (hasBall) {
            double gx = goalX - me.x;
            double gy = -me.y;
            if (gx * hx + gy * hy >= Math.sqrt(gx * gx + gy * gy) * COS_SHOOT) {
                b = set(b, CAN_SHOOT);
            }
        }
        // 29: within 30 m of the opponent goal centre.
        if (myGoalDist <= SHOOTING_RANGE) {
            b = set(b, IN_SHOOTING_RANGE);
        }
        // 30: no known outfield opponent inside the triangle ball - near post - far post; with the
        // ball not known, the triangle starts at the player himself (where he would shoot from).
        double sx = ballKnown ? bwx : me.x;
        double sy = ballKnown ? bwy : me.y;
        boolean clear = true;
        int oppKeeper = m.keeper(side.opponent());
        // The keeper's bit cleared; were he not on that side, the shift (by -11 to 21, taken mod
        // 32) would clear a bit above the 11, so no outfielder is lost either way.
        for (int k = knownOpp & ~(1 << (oppKeeper - oppFirst)); k != 0; k &= k - 1) {
            int j = oppFirst + Integer.numberOfTrailingZeros(k);
            if (Planar.inTriangle(mem.x(j), mem.y(j), sx, sy, goalX, Pitch.GOAL_HALF_WIDTH,
                    goalX, -Pitch.GOAL_HALF_WIDTH)) {
                clear = false;
                break;
            }
        }
        if (clear) {
            b = set(b, CLEAR_FOR_SHOOT);
        }
        // 31: a teammate known to be in the attacking third.
        for (int k = knownMates; k != 0; k &= k - 1) {
            int t = mateFirst + Integer.numberOfTrailingZeros(k);
            if (sign * mem.x(t) > Zones.THIRD) {
                b = set(b, TEAMMATE_IN_OPPONENT_AREA);
                break;
            }
        }
        // 32-35: his role, exactly one: goalkeeper, defender, midfielder, attacker (inputs 32-35 in
        // the order of Role's constants GK, DEF, MID, ATT; InputsTest checks the order).
        b = set(b, I_AM_GOALKEEPER + me.role.ordinal());
        return b;
    }

    /** The objects {@code first .. first+10} he knows of (memory younger than 3 s), as bits from {@code first}. */
    private static int knownMask(Memory mem, int first, double now) {
        int mask = 0;
        for (int j = 0; j < Match.TEAM_SIZE; j++) {
            if (mem.known(first + j, now)) {
                mask |= 1 << j;
            }
        }
        return mask;
    }

    /**
     * No known opponent (bits of {@code knownOpp} from {@code oppFirst}) within
     * {@link #LANE_CLEARANCE} of the segment from (ax, ay) to (bx, by). An opponent outside the
     * segment's box widened by the clearance is farther than the clearance, so the box test
     * rejects exactly what the distance test would.
     */
    static boolean laneFree(double ax, double ay, double bx, double by, int oppFirst, int knownOpp, Memory mem) {
        double c = LANE_CLEARANCE;
        double c2 = c * c;
        double minX = Num.min(ax, bx) - c;
        double maxX = Num.max(ax, bx) + c;
        double minY = Num.min(ay, by) - c;
        double maxY = Num.max(ay, by) + c;
        for (int m = knownOpp; m != 0; m &= m - 1) {
            int j = oppFirst + Integer.numberOfTrailingZeros(m);
            double px = mem.x(j);
            double py = mem.y(j);
            if (px < minX || px > maxX || py < minY || py > maxY) {
                continue;
            }
            if (Planar.segmentDist2(px, py, ax, ay, bx, by) < c2) {
                return false;
            }
        }
        return true;
    }

    /** No known opponent within {@link #THROUGH_SPACE} of the receiver and nearer the goal than him. */
    static boolean spaceInFront(double tox, double toy, int sign, int oppFirst, int knownOpp, Memory mem) {
        double s2 = THROUGH_SPACE * THROUGH_SPACE;
        for (int m = knownOpp; m != 0; m &= m - 1) {
            int j = oppFirst + Integer.numberOfTrailingZeros(m);
            double jx = sign * mem.x(j);
            double jy = sign * mem.y(j);
            if (jx > tox && Planar.dist2(jx, jy, tox, toy) < s2) {
                return false;
            }
        }
        return true;
    }
}
