package qsoccer.action;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.match.Skill;
import qsoccer.perception.Memory;
import qsoccer.physics.Pitch;

/**
 * Behaviours of the passing and shooting actions (15-25). A kick from the feet first turns the
 * player toward the target (holding the ball), then strikes; a first-time ball (header, volley,
 * overhead kick) is met where it comes. Targets come from the kicker's memory.
 */
final class Kicks {
    private Kicks() {}

    /** A kick is struck once the player faces within this angle of it (or after MAX_TURN_TIME). */
    static final double STRIKE_ANGLE = Angles.rad(40);
    static final double MAX_TURN_TIME = 0.8;
    static final double G = 9.81;

    /** A kick from the feet: choose the target at the start, turn, strike. */
    abstract static class FromFeet implements Behaviour {
        final Action action;

        FromFeet(Action action) {
            this.action = action;
        }

        /** Chooses the target point into p.actionX / p.actionY. */
        abstract void aim(ActionContext c, Player p);

        /** Strikes toward the target; the ball is at his feet. */
        abstract void strike(ActionContext c, Player p);

        @Override
        public void start(ActionContext c, Player p) {
            if (c.hasBall(p)) {
                aim(c, p);
            }
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            if (!c.hasBall(p)) {
                return true;
            }
            double b = ActionContext.bearing(p, p.actionX, p.actionY);
            if (Math.abs(Angles.diff(b, p.heading)) > STRIKE_ANGLE && c.now() - p.actionStart < MAX_TURN_TIME) {
                p.standFacing(b);
                return false;
            }
            strike(c, p);
            p.standFacing(p.heading);
            return true;
        }
    }

    /**
     * A first-time ball without control: run to meet a loose ball and strike it when it is within
     * reach at the right height; with the ball at the feet, the fallback from the feet is used.
     * While an opponent holds the ball there is nothing to strike, so the player holds the
     * defensive line (as {@code DEFENSE_2}) until his next decision; once a teammate has it, the
     * action ends. Before, it also ended while an opponent held the ball, leaving the player
     * standing: a trained team chose these four actions in 26 % of its decisions without the ball,
     * and stood; with this, six trained teams conceded 0.55 goals per match fewer.
     */
    abstract static class FirstTime implements Behaviour {
        final FromFeet fromFeet;
        final double minZ;
        final boolean head;

        FirstTime(FromFeet fromFeet, double minZ, boolean head) {
            this.fromFeet = fromFeet;
            this.minZ = minZ;
            this.head = head;
        }

        /** Strikes the ball where it is now. */
        abstract void meet(ActionContext c, Player p);

        @Override
        public void start(ActionContext c, Player p) {
            fromFeet.start(c, p);
            p.actionPhase = c.hasBall(p) ? 0 : 1;
        }

        @Override
        public boolean tick(ActionContext c, Player p) {
            if (c.hasBall(p)) {
                if (p.actionPhase == 1) {
                    // He took the ball down on the way: play it from the feet.
                    fromFeet.aim(c, p);
                    p.actionPhase = 0;
                }
                return fromFeet.tick(c, p);
            }
            Match m = c.match();
            if (m.controller() >= 0) {
                if (m.player(m.controller()).side != p.side) {
                    return Moves.DEFENSE_2.tick(c, p);
                }
                return true;
            }
            double z = m.ball().z;
            double maxZ = head ? p.headReachHeight : Num.min(p.headReachHeight, 2.2);
            // Contact is physical: the engine decides whether the ball is truly within his reach.
            if (z >= minZ && z <= maxZ && m.canPlayBall(p.index)) {
                meet(c, p);
                return true;
            }
            Moves.chase(c, p);
            return false;
        }
    }

    // ---- Targets -----------------------------------------------------------------------------

    /**
     * How well known teammate {@code t}, remembered at (tx, ty), suits a pass by p; NaN leaves him
     * out. Implementations are stateless constants, so a search allocates nothing.
     */
    @FunctionalInterface
    interface MateScore {
        double score(ActionContext c, Player p, int t, double tx, double ty);
    }

    /** The known teammate (as p remembers him) with the highest score, ties to the first; -1 if none. */
    static int bestKnownMate(ActionContext c, Player p, MateScore scorer) {
        Memory m = c.memory(p.index);
        int best = -1;
        double bestScore = -1e9;
        int first = ActionContext.mateFirst(p);
        for (int t = first; t < first + Match.TEAM_SIZE; t++) {
            if (t == p.index || !m.known(t, c.now())) {
                continue;
            }
            double score = scorer.score(c, p, t, m.x(t), m.y(t));
            if (score > bestScore) {
                bestScore = score;
                best = t;
            }
        }
        return best;
    }

    /** Long pass: the most advanced, at least 20 m away, with room around him, not marked at the passer's feet. */
    private static final MateScore LONG_PASS_SCORE = (c, p, t, tx, ty) -> {
        double d = Planar.dist(p.x, p.y, tx, ty);
        double score = p.side.attackSign() * tx + (d >= 20 ? 100 : 0) + 0.5 * Num.min(10, c.opponentGap(p, tx, ty));
        return c.blockedAtTheFoot(p, tx, ty) ? score - 60 : score;
    };

    /** Short pass: forward, about 15 m, free lane and room, never the keeper or toward the own goal. */
    private static final MateScore SHORT_PASS_SCORE = (c, p, t, tx, ty) -> {
        double d = Planar.dist(p.x, p.y, tx, ty);
        double score = 0.4 * p.side.attackSign() * (tx - p.x) - 0.15 * Math.abs(d - 15) + Num.min(8, c.opponentGap(p, tx, ty));
        if (d < 4 || d > 30) {
            score -= 40;
        }
        if (!c.laneSafe(p, tx, ty)) {
            score -= 25;
        }
        if (c.match().player(t).role == Role.GK) {
            score -= 10;
        }
        if (ActionContext.towardOwnGoal(p, tx, ty)) {
            score -= 50;
        }
        return score;
    };

    /** Through pass: at least 5 m ahead, with open space 7 m in front of him, not too far. */
    private static final MateScore THROUGH_SCORE = (c, p, t, tx, ty) -> {
        int s = p.side.attackSign();
        double gain = s * (tx - p.x);
        if (gain < 5) {
            return Double.NaN;
        }
        double lx = tx + s * 7;
        return gain * 0.3 + c.opponentGap(p, lx, ty) - 0.1 * Planar.dist(p.x, p.y, lx, ty);
    };

    /** The best-scored known teammate by LONG_PASS_SCORE (most advanced, 20 m away, room, a free start). */
    static int longPassTarget(ActionContext c, Player p) {
        return bestKnownMate(c, p, LONG_PASS_SCORE);
    }

    /** The best-scored known teammate (see SHORT_PASS_SCORE: 4-30 m away, free lane, forward preferred). */
    static int shortPassTarget(ActionContext c, Player p) {
        return bestKnownMate(c, p, SHORT_PASS_SCORE);
    }

    /** The best-placed known teammate well ahead, for a ball into the space in front of him; else a short pass's. */
    static int throughTarget(ActionContext c, Player p) {
        int best = bestKnownMate(c, p, THROUGH_SCORE);
        return best >= 0 ? best : shortPassTarget(c, p);
    }

    /** Aims at teammate t's remembered position moved {@code lead} metres toward the opponent goal. */
    static void aimAtMate(ActionContext c, Player p, int t, double lead) {
        p.actionTarget = t;
        if (t < 0) {
            // Nobody known: play it forward into the middle.
            p.actionX = ActionContext.clampX(p.x + p.side.attackSign() * 20);
            p.actionY = p.y * 0.6;
            return;
        }
        Memory m = c.memory(p.index);
        p.actionX = ActionContext.clampX(m.x(t) + p.side.attackSign() * lead);
        p.actionY = ActionContext.clampY(m.y(t));
    }

    /** A goal target: the corner (0.3 m inside the post) farther from the known keeper, at a height. */
    static void aimAtGoal(ActionContext c, Player p) {
        Memory m = c.memory(p.index);
        double gx = ActionContext.oppGoalX(p);
        double keeperY = 0;
        int first = ActionContext.oppFirst(p);
        for (int j = first; j < first + Match.TEAM_SIZE; j++) {
            if (c.match().player(j).role == Role.GK && m.known(j, c.now())) {
                keeperY = m.y(j);
            }
        }
        double corner = Pitch.GOAL_HALF_WIDTH - 0.3;
        double y;
        if (Math.abs(keeperY) < 0.3) {
            y = c.rng.nextBoolean() ? corner : -corner;
        } else {
            y = keeperY > 0 ? -corner : corner;
        }
        p.actionX = gx;
        p.actionY = y;
    }

    /** Elevation for a driven ball at a speed to pass (dx metres away) at height tz. */
    static double driveElevation(double d, double speed, double tz, double z0) {
        double t = d / Num.max(1.0, speed * 0.92);
        double vz = (tz - z0) / t + 0.5 * G * t;
        return Math.asin(Num.max(-0.3, Num.min(0.95, vz / speed)));
    }

    // ---- The actions ---------------------------------------------------------------------------

    /** 15: a lofted pass to the most advanced teammate. */
    static final FromFeet LONG_PASS = new FromFeet(Action.LONG_PASS) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtMate(c, p, longPassTarget(c, p), 3.0);
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            double el = Angles.rad(24 + Num.min(12, d * 0.2));
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), c.loftedSpeed(d * 0.85, el), el, 0,
                    Skill.PASSING, Skill.SHOOT_POWER, action, EventType.PASS);
        }
    };

    /** 16: a ground pass to the best nearby teammate. */
    static final FromFeet SHORT_PASS = new FromFeet(Action.SHORT_PASS) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtMate(c, p, shortPassTarget(c, p), 1.0);
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), c.groundPassSpeed(d), 0, 0,
                    Skill.PASSING, Skill.TECHNIQUE, action, EventType.PASS);
        }
    };

    /** 17: a firm ground ball into the space 7 m ahead of a forward teammate. */
    static final FromFeet THROUGH_PASS = new FromFeet(Action.THROUGH_PASS) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtMate(c, p, throughTarget(c, p), 7.0);
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), c.groundPassSpeed(d) * 1.05, 0, 0,
                    Skill.PASSING, Skill.FLAIR, action, EventType.PASS);
        }
    };

    /** 18: a cross into the box, to a known teammate there or toward the penalty spot. */
    static final FromFeet CENTERING = new FromFeet(Action.CENTERING) {
        @Override
        void aim(ActionContext c, Player p) {
            Memory m = c.memory(p.index);
            int s = p.side.attackSign();
            double spotX = s * (Pitch.HALF_LENGTH - Pitch.PENALTY_SPOT);
            int best = -1;
            double bestD = 1e9;
            int first = ActionContext.mateFirst(p);
            for (int t = first; t < first + Match.TEAM_SIZE; t++) {
                if (t == p.index || !m.known(t, c.now())) {
                    continue;
                }
                double ox = s * m.x(t);
                double oy = s * m.y(t);
                if (ox > Pitch.HALF_LENGTH - Pitch.PENALTY_DEPTH && Math.abs(oy) < Pitch.PENALTY_HALF_WIDTH) {
                    double d = Planar.dist(m.x(t), m.y(t), spotX, 0);
                    if (d < bestD) {
                        bestD = d;
                        best = t;
                    }
                }
            }
            p.actionTarget = best;
            if (best >= 0) {
                p.actionX = m.x(best);
                p.actionY = m.y(best);
            } else {
                p.actionX = spotX;
                p.actionY = -p.y * 0.1;
            }
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            double el = Angles.rad(22);
            // Curve bends the cross in toward goal: spin toward the goal side of the flight.
            double bearing = ActionContext.bearing(p, p.actionX, p.actionY);
            double toGoal = Angles.diff(ActionContext.bearing(p, ActionContext.oppGoalX(p), 0), bearing);
            double spin = Math.signum(toGoal) * 3.0 * p.skills.fraction(Skill.CURVE);
            c.kick(p, bearing, c.loftedSpeed(d * 0.95, el), el, spin,
                    Skill.CROSSING, Skill.CURVE, action, EventType.PASS);
        }
    };

    /** 19 with the ball at the feet: knock it up and head it on, a short chipped pass read from Heading. */
    static final FromFeet HEADING_PASS_FEET = new FromFeet(Action.HEADING_PASS) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtMate(c, p, shortPassTarget(c, p), 1.0);
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Num.min(20, Planar.dist(p.x, p.y, p.actionX, p.actionY));
            double el = Angles.rad(30);
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), c.loftedSpeed(d, el), el, 0,
                    Skill.HEADING, Skill.JUMPING, action, EventType.PASS);
        }
    };

    /** 19: meet a ball in the air with the head and nod it to a teammate. */
    static final FirstTime HEADING_PASS = new FirstTime(HEADING_PASS_FEET, 1.2, true) {
        @Override
        void meet(ActionContext c, Player p) {
            aimAtMate(c, p, shortPassTarget(c, p), 1.0);
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            double sp = Num.min(6 + 10 * p.skills.fraction(Skill.HEADING), 4 + d * 0.6);
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), sp, Angles.rad(8), 0,
                    Skill.HEADING, Skill.JUMPING, Action.HEADING_PASS, EventType.PASS);
        }
    };

    /** Shoots at the aimed point with a speed, from the feet, reading two skills. */
    static void shoot(ActionContext c, Player p, double speed, double height, Skill accuracy, Skill power, Action a) {
        double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
        double el = driveElevation(d, speed, height, c.match().ball().z);
        c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), speed, el, 0, accuracy, power, a, EventType.SHOT);
    }

    /** 20: a driven shot at the far corner from the keeper. */
    static final FromFeet NORMAL_SHOOT = new FromFeet(Action.NORMAL_SHOOT) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
        }

        @Override
        void strike(ActionContext c, Player p) {
            shoot(c, p, ActionContext.maxKickSpeed(p) * 0.82, 0.5 + c.rng.nextDouble() * 1.2,
                    Skill.SHOOT_ACCURACY, Skill.SHOOT_POWER, action);
        }
    };

    /** 21: a full-power shot from range. */
    static final FromFeet LONG_SHOOT = new FromFeet(Action.LONG_SHOOT) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
        }

        @Override
        void strike(ActionContext c, Player p) {
            shoot(c, p, ActionContext.maxKickSpeed(p), 0.8 + c.rng.nextDouble() * 1.2,
                    Skill.LONG_SHOT, Skill.SHOOT_POWER, action);
        }
    };

    /** 22: a chip that drops under the bar just behind the line. */
    static final FromFeet LOOP_SHOOT = new FromFeet(Action.LOOP_SHOOT) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
            p.actionY *= 0.5;
        }

        @Override
        void strike(ActionContext c, Player p) {
            double d = Planar.dist(p.x, p.y, p.actionX, p.actionY);
            double el = Angles.rad(38);
            c.kick(p, ActionContext.bearing(p, p.actionX, p.actionY), c.loftedSpeed(d + 1.2, el), el, 0,
                    Skill.TECHNIQUE, Skill.CURVE, action, EventType.SHOT);
        }
    };

    /** 23 from the feet: a half-volley, read from Technique. */
    static final FromFeet VOLLEY_FEET = new FromFeet(Action.VOLLEY_SHOOT) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
        }

        @Override
        void strike(ActionContext c, Player p) {
            shoot(c, p, ActionContext.maxKickSpeed(p) * 0.9, 0.6 + c.rng.nextDouble(),
                    Skill.TECHNIQUE, Skill.SHOOT_POWER, action);
        }
    };

    /** 23: strike a bouncing or dropping ball first time at goal. */
    static final FirstTime VOLLEY_SHOOT = new FirstTime(VOLLEY_FEET, 0.15, false) {
        @Override
        void meet(ActionContext c, Player p) {
            aimAtGoal(c, p);
            shoot(c, p, ActionContext.maxKickSpeed(p) * 0.9, 0.6 + c.rng.nextDouble(),
                    Skill.TECHNIQUE, Skill.SHOOT_POWER, Action.VOLLEY_SHOOT);
        }
    };

    /** 24 from the feet: flick it up and head it at goal, a soft shot read from Heading. */
    static final FromFeet HEADING_SHOOT_FEET = new FromFeet(Action.HEADING_SHOOT) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
        }

        @Override
        void strike(ActionContext c, Player p) {
            shoot(c, p, 10 + 6 * p.skills.fraction(Skill.HEADING), 1.0, Skill.HEADING, Skill.JUMPING, action);
        }
    };

    /** 24: head a ball in the air at goal. */
    static final FirstTime HEADING_SHOOT = new FirstTime(HEADING_SHOOT_FEET, 1.2, true) {
        @Override
        void meet(ActionContext c, Player p) {
            aimAtGoal(c, p);
            double sp = 11 + 9 * (p.skills.fraction(Skill.HEADING) + p.skills.fraction(Skill.STRENGTH)) / 2;
            shoot(c, p, sp, 0.6, Skill.HEADING, Skill.JUMPING, Action.HEADING_SHOOT);
        }
    };

    /** 25 from the feet: flick it up and strike it overhead, a wild shot read from Technique. */
    static final FromFeet OVERHEAD_FEET = new FromFeet(Action.OVERHEAD_KICK) {
        @Override
        void aim(ActionContext c, Player p) {
            aimAtGoal(c, p);
        }

        @Override
        void strike(ActionContext c, Player p) {
            shoot(c, p, ActionContext.maxKickSpeed(p) * 0.75, 1.2, Skill.TECHNIQUE, Skill.BALANCE, action);
        }
    };

    /** 25: a bicycle kick at a ball in the air. */
    static final FirstTime OVERHEAD_KICK = new FirstTime(OVERHEAD_FEET, 0.8, false) {
        @Override
        void meet(ActionContext c, Player p) {
            aimAtGoal(c, p);
            shoot(c, p, ActionContext.maxKickSpeed(p) * 0.8, 1.2, Skill.TECHNIQUE, Skill.JUMPING,
                    Action.OVERHEAD_KICK);
        }
    };
}
