package qsoccer.action;

import qsoccer.geom.Planar;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.perception.Memory;

/** Behaviours of the interception actions (26-27): close in on the carrier, then tackle. */
final class Challenges {
    private Challenges() {}

    /** Runs at the believed ball; once it looks within reach, asks the match for the tackle. */
    static Behaviour tackle(boolean sliding, Action action) {
        // Commit a little inside the true reach, since the ball's position is only perceived.
        double commit = (sliding ? Match.SLIDE_REACH : Match.TACKLE_REACH) * 0.9;
        return (c, p) -> {
            Match m = c.match();
            if (m.controller() >= 0 && m.player(m.controller()).side == p.side) {
                return true;
            }
            double bx = c.ballX(p);
            double by = c.ballY(p);
            if (Planar.dist2(p.x, p.y, bx, by) <= commit * commit && m.controller() >= 0) {
                m.tackle(p.index, sliding, action.id());
                return true;
            }
            // Meet the ball where the carrier is taking it, not where it was.
            Memory mem = c.memory(p.index);
            double lead = Moves.interceptTime(p, bx, by, mem.ballVx(), mem.ballVy(), 0.0);
            p.runTo(ActionContext.clampX(bx + mem.ballVx() * lead), ActionContext.clampY(by + mem.ballVy() * lead),
                    p.topSpeed);
            return false;
        };
    }

    /**
     * 26: close in on the carrier where he is taking the ball and tackle once the ball looks
     * within 1.26 m (90 % of the 1.4 m {@link Match#TACKLE_REACH}, as the ball is only
     * perceived); Tackle, Aggressive, Strength and Defensive against the carrier's skills decide it.
     */
    static final Behaviour TACKLE = tackle(false, Action.TACKLE);
    /**
     * 27: the same run, then a slide once the ball looks within 2.16 m (90 % of the 2.4 m
     * {@link Match#SLIDE_REACH}), read from Sliding; won or lost, a slide leaves the tackler on
     * the ground for 1.2 s.
     */
    static final Behaviour SLIDING = tackle(true, Action.SLIDING);
}
