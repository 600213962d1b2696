package qsoccer.policy;

import qsoccer.nn.Network;

/** The 35-35-28 network as a player's brain: the legal action with the highest output. */
public final class NetworkPolicy implements Policy {
    private final Network network;
    private final boolean explain;

    /**
     * @param network a network this policy alone uses (networks keep scratch state)
     * @param explain whether to leave the 28 outputs in the decision for a viewer (costs a pass)
     */
    public NetworkPolicy(Network network, boolean explain) {
        this.network = network;
        this.explain = explain;
    }

    /** The network behind the choices. */
    public Network network() {
        return network;
    }

    @Override
    public int choose(Decision d) {
        // Output k is action k+1, so the legal mask (bit id-1) is the network's output mask.
        int best = network.bestAction(d.inputs, d.legalMask) + 1;
        d.hasScores = explain;
        if (explain) {
            network.scores(d.inputs, d.scores);
        }
        return best;
    }

    @Override
    public String name() {
        return "network";
    }
}
