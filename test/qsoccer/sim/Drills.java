package qsoccer.sim;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/** Test support: training-ground drills, a few players on an otherwise empty pitch. */
final class Drills {
    private Drills() {}

    /** A policy that plays one action whenever it is legal, and otherwise turns to the ball. */
    static Policy always(Action a) {
        return new Policy() {
            @Override
            public int choose(Decision d) {
                return Action.inMask(d.legalMask, a.id()) ? a.id() : Action.TURN_TO_BALL.id();
            }

            @Override
            public String name() {
                return "always-" + a;
            }
        };
    }

    /** 22 policies that stand and watch the ball. */
    static Policy[] bystanders() {
        Policy[] p = new Policy[Match.PLAYERS];
        for (int i = 0; i < Match.PLAYERS; i++) {
            p[i] = always(Action.TURN_TO_BALL);
        }
        return p;
    }

    /** A 90-minute match of the default sheets on {@code seed}, its pitch cleared for a drill. */
    static Simulation drill(Policy[] policies, long seed) {
        Simulation sim = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 90, seed, policies);
        clearThePitch(sim.match());
        return sim;
    }

    /** Moves everybody out of play along the touchlines. */
    static void clearThePitch(Match m) {
        for (int i = 0; i < Match.PLAYERS; i++) {
            park(m.player(i), -50 + (i % Match.TEAM_SIZE) * 1.2, i < Match.TEAM_SIZE ? -36 : 36, 0);
        }
    }

    /** Puts a player, standing, at (x, y) facing a heading in radians. */
    static void park(Player p, double x, double y, double heading) {
        p.x = x;
        p.y = y;
        p.vx = 0;
        p.vy = 0;
        p.heading = heading;
        p.targetX = x;
        p.targetY = y;
        p.targetSpeed = 0;
    }
}
