package qsoccer.replay;

import java.util.List;

import qsoccer.match.MatchEvent;

/**
 * Something the viewer can play: a loaded replay, or a live match that is still being played
 * (whose frames grow while it is watched). Implementations are safe to read from one thread while
 * another appends.
 */
public interface FrameSource {
    /** The match's metadata. */
    MatchInfo info();

    /** Time of the first frame available, seconds. */
    double firstTime();

    /** Time of the last frame available now, seconds. */
    double lastTime();

    /** Whether every frame is there (a loaded replay, or a live match after the final whistle). */
    boolean complete();

    /**
     * Fills {@code out} with the state at {@code time}, clamped to the available frames and
     * interpolated between the two frames around it (not across a kick-off, where players jump).
     */
    void sample(double time, Frame out);

    /** Number of events so far. */
    int eventCount();

    /** The events so far, in order (a snapshot). */
    List<MatchEvent> events();

    /** Player i's last decision at or before {@code time}, or null when he has made none yet. */
    DecisionRecord decisionAt(int player, double time);

    /** A hint that the viewer wants frames up to {@code time}; a live source plays on to reach it. */
    default void want(double time) {
    }

    /** What stopped a live source's match by failing, for the viewer to report; null if nothing did. */
    default Throwable failure() {
        return null;
    }
}
