package qsoccer.action;

import qsoccer.match.Player;

/**
 * How one action is carried out, tick by tick, until it completes, fails or the player's next
 * decision. Behaviours keep no state of their own: what they need lives in the player's action
 * fields, so one instance serves every player and a tick allocates nothing.
 */
public interface Behaviour {
    /** Called once when the action is chosen. */
    default void start(ActionContext c, Player p) {
    }

    /**
     * Steers the player for one step.
     *
     * @return true when the action has completed or failed
     */
    boolean tick(ActionContext c, Player p);
}
