package qsoccer.sim;

import qsoccer.match.Player;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/** Receives every decision a player makes: who, what he perceived (the 35 inputs) and what he chose. */
@FunctionalInterface
public interface DecisionListener {
    /** Called after the policy chose and before the action starts. */
    void onDecision(Player player, Decision decision, int action, Policy policy);
}
