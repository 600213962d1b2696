package qsoccer.match;

import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.physics.Ball;
import qsoccer.physics.Pitch;

/**
 * The goalkeeper's engine rules, reflexes rather than decisions: where he may use his hands, how
 * far and how soon his dive reaches, and how he shifts across his line for a shot or comes for a
 * loose ball heading into his goal. His catch or parry itself is the match's, which owns the ball.
 */
final class Goalkeeping {
    /** How fast a keeper can shift across his goal while a shot is in flight, in m/s. */
    static final double STEP_SPEED = 1.5;
    /** A loose ball (no shot) within this distance of a goal line and heading into the goal brings the keeper to it. */
    static final double COVER_RANGE = 30.0;
    /** ... if it moves faster than this (m/s); a slower ball is anyone's to fetch. */
    static final double COVER_MIN_SPEED = 0.5;
    /** How fast a keeper's dive stretches his reach once he has reacted to a shot, in m/s. */
    static final double DIVE_SPEED = 4.0;
    /** A set keeper's reach before he dives: arms and legs spread where he stands. */
    static final double SET_REACH = 1.4;

    private Goalkeeping() {}

    /** Whether p is a goalkeeper standing in his own penalty area, where he may use his hands. */
    static boolean inOwnArea(Player p) {
        if (p.role != Role.GK) {
            return false;
        }
        double ox = p.ownX();
        return ox <= -Pitch.HALF_LENGTH + Pitch.PENALTY_DEPTH && Math.abs(p.y) <= Pitch.PENALTY_HALF_WIDTH;
    }

    /** How far a keeper can reach with a dive: Jumping and Balance stretch it from 1.4 m to 2.4 m. */
    static double reach(Player p) {
        return 1.4 + 0.6 * p.skills.fraction(Skill.JUMPING) + 0.4 * p.skills.fraction(Skill.BALANCE);
    }

    /** A keeper's reaction to a shot: 0.25 s for the slowest Respond, 0.1 s for the quickest. */
    static double reaction(Player k) {
        return 0.25 - 0.15 * k.skills.fraction(Skill.RESPOND);
    }

    /**
     * A keeper's reach with his hands {@code sinceShot} seconds after an opponent's shot. He needs
     * his reaction time before he can dive, and the dive takes time to stretch out: until then
     * only a ball that comes within his spread arms and legs is his. So a shot from close range,
     * which arrives in a few tenths of a second, beats a reach that a shot from 20 m does not.
     * Before, his full dive was there at once: central shots from 5-10 m with the nearest
     * opponent 6 m away, against the random team, scored 20 % (real chances like them about half;
     * two of 16 from under 5 m went in) and keepers saved 82 % of the shots on target in
     * rule-against-rule matches (real keepers about 70 %); now 53 % (7 of 12 from under 5 m) and
     * 79 %. A set keeper against an unopposed shot from 11 m or farther has the time to dive
     * either way.
     */
    static double handsReach(Player k, double sinceShot) {
        double diving = sinceShot - reaction(k);
        return Num.min(reach(k), SET_REACH + DIVE_SPEED * Num.max(0.0, diving));
    }

    /**
     * The keeper {@code k} facing a shot struck {@code sinceShot} seconds ago: once he has reacted
     * (see {@link #reaction}) he moves across his line toward where the ball will pass it.
     */
    static void reflex(Player k, Ball ball, double now, double sinceShot) {
        if (now < k.downUntil || sinceShot < reaction(k) || !inOwnArea(k)) {
            return;
        }
        double goalX = -k.side.attackSign() * Pitch.HALF_LENGTH;
        if ((goalX - ball.x) * ball.vx <= 0 || Math.abs(ball.vx) < 1e-6) {
            return;
        }
        double t = (k.x - ball.x) / ball.vx;
        if (t < 0) {
            return;
        }
        double y = ball.y + ball.vy * t;
        double limit = Pitch.GOAL_HALF_WIDTH + 0.5;
        y = Num.max(-limit, Num.min(limit, y));
        // With the ball in flight there is time for a step or two, not a run: the dive
        // (his reach) covers the rest.
        k.runTo(k.x, y, STEP_SPEED);
    }

    /**
     * A keeper's reflex for a loose ball that is no shot (a cross or a pass gone astray, a
     * deflection, a rebound) but will cross his goal line between the posts: he runs to meet its
     * path, staying in his area where he may use his hands, as any keeper comes for a ball rolling
     * into his goal. Without it a keeper who had placed himself on the line from the ball to the
     * goal centre watched such a ball roll past him, out of reach, into the net: random teams
     * scored most of their goals against the rule team with crosses from midfield.
     */
    static void coverLooseBall(Ball ball, double now, Player homeKeeper, Player awayKeeper) {
        double vx = ball.vx;
        if (Math.abs(vx) < 1e-6 || vx * vx + ball.vy * ball.vy < COVER_MIN_SPEED * COVER_MIN_SPEED) {
            return;
        }
        // The goal the ball moves toward, and its keeper: a side's goal lies at -attackSign * HALF_LENGTH.
        double goalX = Math.signum(vx) * Pitch.HALF_LENGTH;
        Player k = Side.HOME.attackSign() == -Math.signum(vx) ? homeKeeper : awayKeeper;
        if (now < k.downUntil || !inOwnArea(k) || Math.abs(goalX - ball.x) > COVER_RANGE) {
            return;
        }
        double y = ball.y + ball.vy * (goalX - ball.x) / vx;
        if (Math.abs(y) > Pitch.GOAL_HALF_WIDTH + 0.5) {
            return;
        }
        double t = Planar.closestT(k.x, k.y, ball.x, ball.y, goalX, y);
        double tx = ball.x + t * (goalX - ball.x);
        double ty = ball.y + t * (y - ball.y);
        // Within his area (a little inside its edges), where his hands are allowed.
        double inner = Pitch.HALF_LENGTH - Pitch.PENALTY_DEPTH + 0.5;
        tx = goalX > 0 ? Num.max(inner, tx) : Num.min(-inner, tx);
        ty = Num.max(-Pitch.PENALTY_HALF_WIDTH + 0.5, Num.min(Pitch.PENALTY_HALF_WIDTH - 0.5, ty));
        k.runTo(tx, ty, k.topSpeed);
    }
}
