package qsoccer.sim;

import java.util.SplittableRandom;

import qsoccer.match.Match;

/**
 * The independent random streams of one match, all split in a fixed order from one seed, so that
 * what one part draws never shifts what another part gets (recording, tracing or a policy's
 * extra draws change nothing else).
 */
public final class MatchSeeds {
    private final SplittableRandom engine;
    private final SplittableRandom perception;
    private final SplittableRandom execution;
    private final SplittableRandom[] policies = new SplittableRandom[Match.PLAYERS];

    /** Streams for a match with this seed. */
    public MatchSeeds(long seed) {
        SplittableRandom root = new SplittableRandom(seed);
        engine = root.split();
        perception = root.split();
        execution = root.split();
        for (int i = 0; i < Match.PLAYERS; i++) {
            policies[i] = root.split();
        }
    }

    /** Ball control, tackles and saves. */
    public SplittableRandom engine() {
        return engine;
    }

    /** Sensor noise and misses. */
    public SplittableRandom perception() {
        return perception;
    }

    /** Kick noise. */
    public SplittableRandom execution() {
        return execution;
    }

    /** Player i's own stream for his policy. */
    public SplittableRandom policy(int i) {
        return policies[i];
    }
}
