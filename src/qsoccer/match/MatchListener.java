package qsoccer.match;

/** Receives the match's event stream as it happens. */
@FunctionalInterface
public interface MatchListener {
    /** Called once per event, in order. */
    void onEvent(MatchEvent event);
}
