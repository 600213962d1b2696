package qsoccer.learn;

import qsoccer.nn.Network;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/**
 * The 35-35-28 network as a player's brain: the legal action with the highest output. The
 * network does not change while it plays, and the legal actions follow from the inputs (input 3),
 * so a choice once computed for an input vector is remembered in a small direct-mapped cache:
 * the same choices, fewer passes.
 */
public final class NetworkPolicy implements Policy {
    private static final int CACHE_BITS = 12;
    private static final int CACHE_MASK = (1 << CACHE_BITS) - 1;

    private final Network network;
    private final boolean explain;
    // Cached input vectors plus one (0 marks an empty slot) and the action chosen for each.
    private final long[] cachedInputs = new long[1 << CACHE_BITS];
    private final byte[] cachedAction = new byte[1 << CACHE_BITS];

    /**
     * @param network a network this policy alone uses (networks keep scratch state), which must
     *                not be trained while the policy plays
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
        if (explain) {
            d.hasScores = true;
            network.scores(d.inputs, d.scores);
            return network.bestAction(d.inputs, d.legalMask) + 1;
        }
        d.hasScores = false;
        long key = d.inputs + 1;
        int slot = (int) ((d.inputs * 0x9E3779B97F4A7C15L) >>> (64 - CACHE_BITS)) & CACHE_MASK;
        if (cachedInputs[slot] == key) {
            return cachedAction[slot];
        }
        // Output k is action k+1, so the legal mask (bit id-1) is the network's output mask.
        int best = network.bestAction(d.inputs, d.legalMask) + 1;
        cachedInputs[slot] = key;
        cachedAction[slot] = (byte) best;
        return best;
    }

    @Override
    public String name() {
        return "network";
    }
}
