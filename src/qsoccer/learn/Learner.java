package qsoccer.learn;

import qsoccer.knowledge.ActionChoice;
import qsoccer.knowledge.ExperienceLog;
import qsoccer.knowledge.QTable;
import qsoccer.match.Role;
import qsoccer.nn.Network;

/** One learning outfield player: his experience (the averaged Q table), his decision chain and his network. */
public final class Learner {
    /** Place in the team sheet (0-10). */
    public final int slot;
    /** Shirt number, which names his model files. */
    public final int number;
    public final Role role;
    final ExperienceLog log = new ExperienceLog();
    QTable table = new QTable();
    Network network;
    /**
     * The opponents' decisions observed into his table, counted (switch teacher; shared by the
     * role's learners with transfer), or null without the switch.
     */
    QTable taught;
    /** How his table chooses and values a state (the team's rule, with his taught counts). */
    ActionChoice choice = ActionChoice.GREEDY;

    Learner(int slot, int number, Role role) {
        this.slot = slot;
        this.number = number;
        this.role = role;
    }

    /** His experience. */
    public QTable table() {
        return table;
    }

    /** His network, or null when the variant has none or it is not trained yet. */
    public Network network() {
        return network;
    }
}
