package qsoccer.policy;

/**
 * A player decided for by a program outside the match loop (through {@code serve}): the match
 * loop stops at his decisions and takes the action it is given, so {@link #choose} is never
 * asked. Trace and replay name him {@code client}.
 */
public final class ClientPolicy implements Policy {
    /** The name recorded for such a player. */
    public static final String NAME = "client";

    @Override
    public int choose(Decision d) {
        throw new IllegalStateException("a client's player is decided for through Simulation.playToClientDecision");
    }

    @Override
    public String name() {
        return NAME;
    }
}
