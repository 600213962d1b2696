package qsoccer.learn;

import qsoccer.action.Action;
import qsoccer.knowledge.ActionChoice;
import qsoccer.knowledge.QTable;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;

/**
 * Greedy on an averaged Q table: the legal action with the highest average reward seen in this
 * state (ties: the most visited, then the lowest id); a state never seen gets a random legal action.
 */
public final class TablePolicy implements Policy {
    private final QTable table;
    private final ActionChoice choice;

    /** A policy reading (not copying) this table, so it follows the table as it learns. */
    public TablePolicy(QTable table) {
        this(table, ActionChoice.GREEDY);
    }

    /** The same, choosing by {@code choice} instead of the highest average. */
    public TablePolicy(QTable table, ActionChoice choice) {
        this.table = table;
        this.choice = choice;
    }

    /** The table behind the choices. */
    public QTable table() {
        return table;
    }

    @Override
    public int choose(Decision d) {
        int best = choice.choose(table, d.inputs, d.legalMask);
        int seen = table.actionsSeen(d.inputs) & d.legalMask;
        d.hasScores = seen != 0;
        if (d.hasScores) {
            for (int a = 1; a <= Action.COUNT; a++) {
                d.scores[a - 1] = Action.inMask(seen, a) ? table.q(d.inputs, a) : Double.NaN;
            }
        }
        if (best == 0) {
            return RandomPolicy.pickUniform(d.legalMask, d.rng.nextInt(Integer.bitCount(d.legalMask)));
        }
        return best;
    }

    @Override
    public String name() {
        return "table";
    }
}
