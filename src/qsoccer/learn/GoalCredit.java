package qsoccer.learn;

import java.util.function.IntFunction;

import qsoccer.knowledge.PossessionChain;
import qsoccer.knowledge.QTable;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.MatchListener;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.sim.DecisionListener;
import qsoccer.sim.Simulation;

/**
 * Switch {@code credit} (qsoccer's, not the thesis's): credit that reaches the goal. Figure 5-1's
 * rewards reach only the decision before the next reward event, so a goal three passes later
 * barely reaches the pass that made it, and a shot that misses (a lost ball, worth 0) looks worse
 * than a safe pass (80-90). Here, when a side scores, every decision its tracked players made
 * since the side won the ball gets one more update with target {@code GOAL * 0.9^(seconds before
 * the goal)}, the scoring shot {@code GOAL} itself; when it concedes, every decision since it lost
 * the ball gets {@code -CONCEDE * 0.9^(seconds before the goal)}. On a 0-100 scale of the
 * sub-goal rewards a goal of 1000 dominates them, as scoring should.
 */
public final class GoalCredit implements DecisionListener, MatchListener {
    /** The value of a goal to the scoring side's decisions. */
    public static final double GOAL = 1000;
    /** The cost of a goal to the conceding side's decisions. */
    public static final double CONCEDE = 500;
    /** The credit's decay per second before the goal. */
    public static final double DECAY = 0.9;

    private final Side side;
    private final Match match;
    private final IntFunction<QTable> tables;
    private final PossessionChain[] chains = new PossessionChain[Match.TEAM_SIZE];
    private final double goal;
    private final double concede;
    private Side possession;

    /**
     * Credits the tracked outfielders of {@code side} (slots with a table: {@code tables} gives
     * each tracked slot's table, null for one not tracked) with the default values.
     */
    public GoalCredit(Side side, Simulation sim, IntFunction<QTable> tables) {
        this(side, sim, tables, GOAL, CONCEDE);
    }

    GoalCredit(Side side, Simulation sim, IntFunction<QTable> tables, double goal, double concede) {
        this.side = side;
        this.match = sim.match();
        this.tables = tables;
        this.goal = goal;
        this.concede = concede;
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            if (tables.apply(k) != null) {
                chains[k] = new PossessionChain();
            }
        }
        sim.addDecisionListener(this);
        sim.addMatchListener(this);
    }

    private PossessionChain chainOf(int playerIndex) {
        if (playerIndex < 0) {
            return null;
        }
        Player p = match.player(playerIndex);
        return p.side == side ? chains[p.slot] : null;
    }

    @Override
    public void onDecision(Player p, Decision d, int action, Policy policy) {
        PossessionChain c = chainOf(p.index);
        if (c != null) {
            c.record(d.inputs, action, d.time);
        }
    }

    private void clearAll() {
        for (PossessionChain c : chains) {
            if (c != null) {
                c.clear();
            }
        }
    }

    @Override
    public void onEvent(MatchEvent e) {
        switch (e.type()) {
            case SHOT -> {
                PossessionChain c = chainOf(e.player());
                if (c != null) {
                    c.markShot();
                }
            }
            case CONTROL -> {
                if (e.side() != possession) {
                    // The ball changed sides: a new possession for both.
                    possession = e.side();
                    clearAll();
                }
            }
            case GOAL -> {
                boolean scored = e.side() == side;
                double g = scored ? goal : -concede;
                for (int k = 0; k < Match.TEAM_SIZE; k++) {
                    if (chains[k] != null) {
                        boolean shot = scored && e.player() >= 0 && match.player(e.player()).side == side
                                && match.player(e.player()).slot == k;
                        chains[k].credit(e.time(), g, DECAY, shot, tables.apply(k));
                    }
                }
                possession = null;
            }
            case KICK_OFF, FULL_TIME -> {
                possession = null;
                clearAll();
            }
            default -> {
            }
        }
    }
}
