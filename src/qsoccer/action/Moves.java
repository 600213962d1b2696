package qsoccer.action;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.perception.Memory;
import qsoccer.physics.Pitch;

/** Behaviours of the movement actions (1-14 and 28): where to run, or where to take the ball. */
final class Moves {
    // Looking for the ball: always this far ahead of the heading, more than a step's turn, so he
    // turns at his full rate.
    private static final double SCAN_AHEAD = Angles.rad(90);

    private Moves() {}

    /**
     * Taking up a position needs no sprint: the share of top speed grows with the distance to
     * go, from a 30 % jog nearby to 85 % when 14 m or more out of position.
     */
    static double positioningShare(Player p, double x, double y) {
        double d = Planar.dist(p.x, p.y, x, y);
        return Num.min(0.85, 0.3 + d / 25.0);
    }

    /** Within this distance of the believed ball a player taking up a position keeps his eyes on it. */
    static final double WATCH_BALL_WITHIN = 20.0;

    /**
     * Takes up a position at the speed it deserves; returns arrival. Near the ball he side-steps
     * or backpedals facing it, as defenders do, so that his sensors keep seeing the play.
     */
    static boolean position(ActionContext c, Player p, double x, double y) {
        x = ActionContext.clampX(x);
        y = ActionContext.clampY(y);
        if (runTo(c, p, x, y, positioningShare(p, x, y))) {
            return true;
        }
        double bx = c.ballX(p);
        double by = c.ballY(p);
        if (Planar.dist2(p.x, p.y, bx, by) <= WATCH_BALL_WITHIN * WATCH_BALL_WITHIN) {
            p.runToFacing(p.targetX, p.targetY, p.targetSpeed, bx, by);
        }
        return false;
    }

    /** Runs to (x, y) at a share of top speed; on arrival turns to the ball. Returns arrival. */
    static boolean runTo(ActionContext c, Player p, double x, double y, double share) {
        x = ActionContext.clampX(x);
        y = ActionContext.clampY(y);
        if (Planar.dist2(p.x, p.y, x, y) < 0.5 * 0.5) {
            faceBall(c, p);
            return true;
        }
        p.runTo(x, y, p.topSpeed * share);
        return false;
    }

    /** Stands, turning to where he believes the ball is. */
    static void faceBall(ActionContext c, Player p) {
        p.standFacingPoint(c.ballX(p), c.ballY(p));
    }

    /** Carries the ball toward (x, y); returns true on arrival or if the ball was lost. */
    static boolean dribbleTo(ActionContext c, Player p, double x, double y, double share) {
        if (!c.hasBall(p)) {
            return true;
        }
        x = ActionContext.clampX(x);
        y = ActionContext.clampY(y);
        double dx = x - p.x;
        double dy = y - p.y;
        double d = Math.sqrt(dx * dx + dy * dy);
        if (d < 1.0) {
            p.standFacing(p.heading);
            return true;
        }
        // Swerve: push the run away from the nearest known opponent ahead within 6 m.
        int j = c.nearestKnownOpponent(p, p.x + dx / d * 3, p.y + dy / d * 3);
        if (j >= 0) {
            Memory m = c.memory(p.index);
            double ox = m.x(j) - p.x;
            double oy = m.y(j) - p.y;
            double od = Math.sqrt(ox * ox + oy * oy);
            double ahead = (ox * dx + oy * dy) / d;
            if (od < 6.0 && ahead > 0) {
                // Unit normal pointing away from the opponent.
                double nx = -dy / d;
                double ny = dx / d;
                if (nx * ox + ny * oy > 0) {
                    nx = -nx;
                    ny = -ny;
                }
                double push = (6.0 - od) * 0.8;
                x = p.x + dx / d * 4 + nx * push;
                y = p.y + dy / d * 4 + ny * push;
            }
        }
        p.runTo(ActionContext.clampX(x), ActionContext.clampY(y), p.topSpeed * share);
        return false;
    }

    /**
     * 1: turn on the spot to face the ball; one who does not know where it is (not seen for 3 s)
     * looks around for it, turning on at his full rate, so that each decision senses another part
     * of the pitch. Facing where the stale memory puts it instead can leave him looking at the same
     * empty spot for minutes (a shot that went wide, extrapolated past the goal line).
     */
    static final Behaviour TURN_TO_BALL = (c, p) -> {
        if (!c.ballKnown(p)) {
            p.standFacing(Angles.wrap(p.heading + SCAN_AHEAD));
            return false;
        }
        double b = ActionContext.bearing(p, c.ballX(p), c.ballY(p));
        p.standFacing(b);
        return Math.abs(Angles.diff(b, p.heading)) < Angles.rad(10);
    };

    /**
     * 2: stand between the ball and the own goal, 4 m from the ball; a goalkeeper instead steps
     * off his line onto the ball's line to the goal centre, up to 3 m out, to narrow the angle.
     */
    static final Behaviour BLOCKING_SHOOT = (c, p) -> {
        double bx = c.ballX(p);
        double by = c.ballY(p);
        double gx = ActionContext.ownGoalX(p);
        if (p.role == Role.GK) {
            double dx = bx - gx;
            double dy = by;
            double d = Num.max(1e-6, Math.sqrt(dx * dx + dy * dy));
            double out = Num.min(3.0, 0.12 * d + 0.5);
            runTo(c, p, gx + dx / d * out, dy / d * out, 1.0);
            return false;
        }
        double dx = gx - bx;
        double dy = -by;
        double d = Num.max(1e-6, Math.sqrt(dx * dx + dy * dy));
        double k = Num.min(4.0, d * 0.5) / d;
        runTo(c, p, bx + dx * k, by + dy * k, 1.0);
        return false;
    };

    /**
     * 3: return to the formation position; a defender never takes it up beyond the deepest
     * opponent he knows of, since without offside a forward would be left free behind him.
     */
    static final Behaviour ZONE_DEFENSE = (c, p) -> {
        double hx = c.homeX(p);
        if (p.role == Role.DEF) {
            int s = p.side.attackSign();
            hx = s * Num.min(s * hx, deepestKnownOpponent(c, p) - 2.0);
        }
        return position(c, p, hx, c.homeY(p));
    };

    /** 4: pick the known opponent nearest one's zone, then keep 2 m goal-side of him. */
    static final Behaviour MAN_TO_MAN = new Behaviour() {
        @Override
        public void start(ActionContext c, Player p) {
            p.actionTarget = c.nearestKnownOutfieldOpponent(p, c.homeX(p), c.homeY(p));
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            if (p.actionTarget < 0) {
                return ZONE_DEFENSE.tick(c, p);
            }
            Memory m = c.memory(p.index);
            double ox = m.x(p.actionTarget);
            double oy = m.y(p.actionTarget);
            double gx = ActionContext.ownGoalX(p);
            double dx = gx - ox;
            double dy = -oy;
            double d = Num.max(1e-6, Math.sqrt(dx * dx + dy * dy));
            position(c, p, ox + dx / d * 2.0, oy + dy / d * 2.0);
            return false;
        }
    };

    /** 5: mark the nearest known opponent 1.5 m from him on his line to the ball. */
    static final Behaviour MARKING = new Behaviour() {
        @Override
        public void start(ActionContext c, Player p) {
            p.actionTarget = c.nearestKnownOutfieldOpponent(p, p.x, p.y);
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            if (p.actionTarget < 0) {
                return ZONE_DEFENSE.tick(c, p);
            }
            Memory m = c.memory(p.index);
            double ox = m.x(p.actionTarget);
            double oy = m.y(p.actionTarget);
            double dx = c.ballX(p) - ox;
            double dy = c.ballY(p) - oy;
            double d = Num.max(1e-6, Math.sqrt(dx * dx + dy * dy));
            double k = Num.min(1.5, d) / d;
            runTo(c, p, ox + dx * k, oy + dy * k, 1.0);
            return false;
        }
    };

    /**
     * 6: press the ball carrier: cut him off 1 m goal-side of the first point of his run that one
     * can reach, and once within 1.2 m of the ball stand facing it; a loose ball he runs onto.
     * Only the player nearest the ball presses; one who knows a teammate nearer covers.
     */
    static final Behaviour DEFENSE_1 = (c, p) -> {
        if (!firstToBall(c, p)) {
            // A teammate is nearer: he presses, this player covers behind him.
            return Moves.DEFENSE_3.tick(c, p);
        }
        if (c.match().controller() < 0) {
            return chase(c, p);
        }
        // Close the carrier down where he is going, on his goal side: aim at the first point of the
        // ball's believed run that he can reach in time, so a carrier running past is cut off, not
        // followed.
        Memory m = c.memory(p.index);
        double bx = c.ballX(p);
        double by = c.ballY(p);
        double d = Planar.dist(p.x, p.y, bx, by);
        if (d < 1.2) {
            faceBall(c, p);
            return false;
        }
        double lead = interceptTime(p, bx, by, m.ballVx(), m.ballVy(), 1.0);
        double px = bx + m.ballVx() * lead;
        double py = by + m.ballVy() * lead;
        double gx = ActionContext.ownGoalX(p) - px;
        double gy = -py;
        double g = Num.max(1e-6, Math.sqrt(gx * gx + gy * gy));
        p.runTo(ActionContext.clampX(px + gx / g * 1.0), ActionContext.clampY(py + gy / g * 1.0), p.topSpeed);
        return false;
    };

    /** Longest look-ahead of a pursuit, and its step, in seconds. */
    static final double PURSUIT_HORIZON = 2.0;
    static final double PURSUIT_STEP = 0.1;

    /**
     * The earliest time (0 to the horizon, in steps) at which p, running at top speed, can stand
     * {@code offset} metres goal-side of a ball at (bx, by) moving at (vx, vy); the horizon if
     * never. Aiming there meets a moving ball instead of trailing it.
     */
    static double interceptTime(Player p, double bx, double by, double vx, double vy, double offset) {
        double gx = ActionContext.ownGoalX(p);
        int steps = (int) Math.round(PURSUIT_HORIZON / PURSUIT_STEP);
        if (offset == 0.0) {
            // Meeting the ball itself (a tackle): the goal-side shift below is a signed zero, which
            // leaves the distance as it is, so the square root that sizes it can go.
            for (int k = 0; k <= steps; k++) {
                double t = k * PURSUIT_STEP;
                double reach = p.topSpeed * Num.max(0, t - 0.2) + 0.3;
                if (Planar.dist2(p.x, p.y, bx + vx * t, by + vy * t) <= reach * reach) {
                    return t;
                }
            }
            return PURSUIT_HORIZON;
        }
        for (int k = 0; k <= steps; k++) {
            double t = k * PURSUIT_STEP;
            double px = bx + vx * t;
            double py = by + vy * t;
            double ox = gx - px;
            double oy = -py;
            double o = Num.max(1e-6, Math.sqrt(ox * ox + oy * oy));
            double reach = p.topSpeed * Num.max(0, t - 0.2) + 0.3;
            if (Planar.dist2(p.x, p.y, px + ox / o * offset, py + oy / o * offset) <= reach * reach) {
                return t;
            }
        }
        return PURSUIT_HORIZON;
    }

    /**
     * 7: hold the line: on the ball-to-goal line at the depth of one's formation line, dropping
     * to stay goal-side of the deepest opponent he knows of (there is no offside to stop a
     * forward from waiting behind the line).
     */
    static final Behaviour DEFENSE_2 = (c, p) -> {
        int s = p.side.attackSign();
        double bx = s * c.ballX(p);
        double by = s * c.ballY(p);
        double lineX = Num.min(s * c.homeX(p), bx - 3.0);
        lineX = Num.min(lineX, deepestKnownOpponent(c, p) - 1.5);
        lineX = Num.max(lineX, -Pitch.HALF_LENGTH + 3.0);
        // Point at x' = lineX on the segment from the ball to the own goal centre, nudged to one's own side.
        double gx = -Pitch.HALF_LENGTH;
        double t = (bx - lineX) / Num.max(1e-6, bx - gx);
        double y = by + (0 - by) * Num.max(0, Num.min(1, t));
        y = 0.6 * y + 0.4 * s * c.homeY(p);
        position(c, p, s * lineX, s * y);
        return false;
    };

    /** The own-frame x' of the known outfield opponent nearest p's own goal line (+55 if none). */
    static double deepestKnownOpponent(ActionContext c, Player p) {
        Memory m = c.memory(p.index);
        int s = p.side.attackSign();
        int first = ActionContext.oppFirst(p);
        int keeper = c.match().keeper(p.side.opponent());
        double deepest = Pitch.HALF_LENGTH;
        for (int j = first; j < first + qsoccer.match.Match.TEAM_SIZE; j++) {
            if (j != keeper && m.known(j, c.now())) {
                deepest = Num.min(deepest, s * m.x(j));
            }
        }
        return deepest;
    }

    /**
     * 8: cover the space behind the teammate nearest the ball: on the ball's line to the own
     * goal centre, 5 m farther from the ball than he is (at most 60 % of the way to goal), so
     * the cover stands in the shooting lane a carrier who beats the press would use.
     */
    static final Behaviour DEFENSE_3 = (c, p) -> {
        double bx = c.ballX(p);
        double by = c.ballY(p);
        int t = c.nearestKnownTeammate(p, bx, by);
        double behind = 5.0;
        if (t >= 0) {
            Memory m = c.memory(p.index);
            behind += Planar.dist(m.x(t), m.y(t), bx, by);
        }
        double dx = ActionContext.ownGoalX(p) - bx;
        double dy = -by;
        double d = Num.max(1e-6, Math.sqrt(dx * dx + dy * dy));
        double k = Num.min(behind, d * 0.6) / d;
        position(c, p, bx + dx * k, by + dy * k);
        return false;
    };

    /**
     * 9: without the ball, the one who should go for it chases it: a player who knows a teammate
     * nearer the ball by 2 m or more keeps his zone instead, so that a team does not swarm, and
     * one whose teammate holds it (the referee's call, known to all) comes to support him. With
     * the ball, he shields it: he eases away from the nearest opponent he knows of.
     */
    static final Behaviour CHASE_BALL = (c, p) -> {
        if (c.hasBall(p)) {
            int j = c.nearestKnownOpponent(p, p.x, p.y);
            if (j < 0) {
                p.standFacing(p.heading);
                return false;
            }
            Memory m = c.memory(p.index);
            double ax = p.x - m.x(j);
            double ay = p.y - m.y(j);
            double d = Num.max(1e-6, Math.sqrt(ax * ax + ay * ay));
            p.runTo(ActionContext.clampX(p.x + ax / d * 3), ActionContext.clampY(p.y + ay / d * 3), 2.5);
            return false;
        }
        int holder = c.match().controller();
        if (holder >= 0 && c.match().player(holder).side == p.side) {
            // A teammate has it: come to help him, as attack type 3 does.
            Moves.ATTACK_3.tick(c, p);
            return false;
        }
        if (!firstToBall(c, p)) {
            ZONE_DEFENSE.tick(c, p);
            return false;
        }
        return chase(c, p);
    };

    /** Whether no teammate p knows of is nearer the believed ball by 2 m or more. */
    static boolean firstToBall(ActionContext c, Player p) {
        double bx = c.ballX(p);
        double by = c.ballY(p);
        int t = c.nearestKnownTeammate(p, bx, by);
        if (t < 0) {
            return true;
        }
        Memory m = c.memory(p.index);
        return Planar.dist(m.x(t), m.y(t), bx, by) + 2.0 > Planar.dist(p.x, p.y, bx, by);
    }

    /** Runs to meet the ball where its believed motion takes it. */
    static boolean chase(ActionContext c, Player p) {
        Memory m = c.memory(p.index);
        double bx = c.ballX(p);
        double by = c.ballY(p);
        double d = Planar.dist(p.x, p.y, bx, by);
        double lead = Num.min(1.5, d / p.topSpeed);
        p.runTo(ActionContext.clampX(bx + m.ballVx() * lead * 0.7),
                ActionContext.clampY(by + m.ballVy() * lead * 0.7), p.topSpeed);
        return false;
    }

    /**
     * 10: the point near one's position farthest from known opponents: the start point (6 m
     * ahead of him with the ball, else 4 m ahead of his formation spot) and 8 points 8 m around
     * it, each scored by its gap to the nearest known opponent plus 0.15 per metre forward, so
     * that of two equal gaps the one nearer the opponent goal wins.
     */
    static final Behaviour FINDING_SPACE = new Behaviour() {
        @Override
        public void start(ActionContext c, Player p) {
            int s = p.side.attackSign();
            double hx = c.hasBall(p) ? p.x + s * 6 : c.homeX(p) + s * 4;
            double hy = c.hasBall(p) ? p.y : c.homeY(p);
            double bestX = hx;
            double bestY = hy;
            double bestGap = c.opponentGap(p, hx, hy);
            for (int k = 0; k < 8; k++) {
                double a = k * Math.PI / 4;
                double cx = ActionContext.clampX(hx + Math.cos(a) * 8);
                double cy = ActionContext.clampY(hy + Math.sin(a) * 8);
                double gap = c.opponentGap(p, cx, cy) + 0.15 * s * (cx - hx);
                if (gap > bestGap) {
                    bestGap = gap;
                    bestX = cx;
                    bestY = cy;
                }
            }
            p.actionX = bestX;
            p.actionY = bestY;
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            if (c.hasBall(p)) {
                return dribbleTo(c, p, p.actionX, p.actionY, 1.0);
            }
            return position(c, p, p.actionX, p.actionY);
        }
    };

    /**
     * 11: toward the opponent penalty area, but no more than 25 m beyond the ball: without
     * offside a forward who waits in the box takes no part in the build-up.
     */
    static final Behaviour ATTACK_1 = (c, p) -> {
        double ballOwnX = p.side.attackSign() * c.ballX(p);
        double tx = ActionContext.wx(p, Num.min(42.0, ballOwnX + 25.0));
        double ty = ActionContext.wy(p, Num.max(-14, Num.min(14, p.ownY())));
        if (c.hasBall(p)) {
            return dribbleTo(c, p, tx, ty, 1.0);
        }
        return runTo(c, p, tx, ty, 0.85);
    };

    /** 12: wide on one's wing, 15 m further up. */
    static final Behaviour ATTACK_2 = (c, p) -> {
        int s = p.side.attackSign();
        double home = c.match().formation(p.side).baseY(p.slot);
        double wing = (home != 0 ? Math.signum(home) : (p.ownY() >= 0 ? 1 : -1)) * 30.0;
        double tx = s * Num.min(45.0, p.ownX() + 15.0);
        double ty = s * wing;
        if (c.hasBall(p)) {
            return dribbleTo(c, p, tx, ty, 1.0);
        }
        return runTo(c, p, tx, ty, 1.0);
    };

    /** 13: 8 m behind the ball on one's side of it, to offer a safe pass; with the ball, drop back. */
    static final Behaviour ATTACK_3 = (c, p) -> {
        int s = p.side.attackSign();
        if (c.hasBall(p)) {
            return dribbleTo(c, p, p.x - s * 6.0, p.y, 0.6);
        }
        double bx = s * c.ballX(p);
        double by = s * c.ballY(p);
        double side = p.ownY() >= by ? 1 : -1;
        return position(c, p, s * (bx - 8.0), s * (by + side * 6.0));
    };

    /** 14: run with the ball at the opponent goal. */
    static final Behaviour DRIBBLE = (c, p) -> {
        int s = p.side.attackSign();
        double tx = s * Num.min(p.ownX() + 10.0, Pitch.HALF_LENGTH - 6.0);
        double ty = s * (p.ownY() * 0.8);
        if (p.ownX() > Pitch.HALF_LENGTH - 8.0) {
            ty = s * (p.ownY() * 0.5);
        }
        return dribbleTo(c, p, tx, ty, 1.0);
    };

    /** 28: without the ball turn 120 degrees toward the side the ball was last seen; with it, face the goal. */
    static final Behaviour TURNING = new Behaviour() {
        @Override
        public void start(ActionContext c, Player p) {
            if (c.hasBall(p)) {
                p.actionX = ActionContext.bearing(p, ActionContext.oppGoalX(p), 0);
            } else {
                double toBall = Angles.diff(ActionContext.bearing(p, c.ballX(p), c.ballY(p)), p.heading);
                double dir = toBall >= 0 ? 1 : -1;
                p.actionX = Angles.wrap(p.heading + dir * Angles.rad(120));
            }
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            p.standFacing(p.actionX);
            return Math.abs(Angles.diff(p.actionX, p.heading)) < Angles.rad(8);
        }
    };
}
