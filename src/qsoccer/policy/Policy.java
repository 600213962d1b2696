package qsoccer.policy;

/** Decides for a player: perception (as the 35 inputs) in, one legal action out. */
public interface Policy {
    /** Chooses an action id 1-28 that is legal in {@code d}. */
    int choose(Decision d);

    /** The name the trace and the replay record, e.g. {@code rule} or {@code random}. */
    String name();

    /**
     * Whether {@link #choose} reads {@link Decision#inputs}. A policy that does not (the random
     * one) spares the encoder, a quarter of a random match's time, unless a decision listener
     * wants the inputs; its decisions then carry inputs 0.
     */
    default boolean readsInputs() {
        return true;
    }
}
