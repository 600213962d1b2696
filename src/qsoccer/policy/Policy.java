package qsoccer.policy;

/** Decides for a player: perception (as the 35 inputs) in, one legal action out. */
public interface Policy {
    /** Chooses an action id 1-28 that is legal in {@code d}. */
    int choose(Decision d);

    /** The name the trace and the replay record, e.g. {@code rule} or {@code random}. */
    String name();
}
