package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.nn.Network;
import qsoccer.policy.Decision;

/** The network policy's cache changes no choice: it equals the network's best legal output. */
class NetworkPolicyTest {
    @Test
    void cachedChoicesEqualTheNetworksBestLegalOutput() {
        Network net = new Network(35, 35, 28, new SplittableRandom(2));
        NetworkPolicy cached = new NetworkPolicy(net.copy(), false);
        NetworkPolicy explained = new NetworkPolicy(net.copy(), true);
        SplittableRandom r = new SplittableRandom(3);
        long[] pool = new long[300];
        for (int i = 0; i < pool.length; i++) {
            pool[i] = r.nextLong() & ((1L << 35) - 1);
        }
        Decision a = new Decision(new SplittableRandom(1));
        Decision b = new Decision(new SplittableRandom(1));
        for (int i = 0; i < 20_000; i++) {
            long in = pool[r.nextInt(pool.length)];
            a.inputs = in;
            b.inputs = in;
            a.legalMask = Action.legalMask((in & 4L) != 0);
            b.legalMask = a.legalMask;
            int want = net.bestAction(in, a.legalMask) + 1;
            assertEquals(want, cached.choose(a));
            assertEquals(want, explained.choose(b));
        }
    }
}
