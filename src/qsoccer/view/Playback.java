package qsoccer.view;

import java.util.List;

import qsoccer.match.EventType;
import qsoccer.match.MatchEvent;
import qsoccer.replay.FrameSource;
import qsoccer.replay.MatchInfo;

/**
 * The viewer's state without any Swing: which source, what time, playing or paused, at which
 * speed, zones and help shown, which player selected. The window's timer calls
 * {@link #advance(double)} with the wall-clock time that passed; keys and buttons call the rest.
 */
public final class Playback {
    /** The speeds offered, as multiples of real time. */
    private static final double[] SPEEDS = {0.25, 0.5, 1, 2, 4, 8, 16};
    static final int REAL_TIME = 2;
    /** Shift-step jumps this many seconds. */
    static final double JUMP = 5.0;
    /** A goal's banner stays up this long in match time. */
    static final double BANNER_SECONDS = 3.0;

    private FrameSource source;
    private double time;
    private boolean playing;
    private int speed = REAL_TIME;
    private boolean zones;
    private boolean help;
    private int selected = -1;
    private List<MatchEvent> goals = List.of();
    private int eventsSeen = -1;

    public Playback(FrameSource source) {
        load(source);
    }

    /** Switches to another source, from its start, paused for a replay and playing for a live match. */
    public void load(FrameSource s) {
        source = s;
        time = s.firstTime();
        playing = !s.complete();
        selected = -1;
        eventsSeen = -1;
        s.want(time);
    }

    public FrameSource source() {
        return source;
    }

    public double time() {
        return time;
    }

    public boolean playing() {
        return playing;
    }

    public double speed() {
        return SPEEDS[speed];
    }

    public boolean zones() {
        return zones;
    }

    public boolean help() {
        return help;
    }

    /** The selected player (0-21), or -1. */
    public int selected() {
        return selected;
    }

    /** Moves time on by {@code wallSeconds} of real time at the current speed, if playing. */
    public void advance(double wallSeconds) {
        if (!playing) {
            return;
        }
        setTime(time + Math.max(0, wallSeconds) * speed());
        if (source.complete() && time >= source.lastTime() - 1e-9) {
            playing = false;
        }
    }

    /** Play or pause; play at the end of a replay starts it again. */
    public void togglePlay() {
        if (!playing && source.complete() && time >= source.lastTime() - 1e-9) {
            setTime(source.firstTime());
        }
        playing = !playing;
    }

    /**
     * Pauses and moves to the frame after the one the clock shows: the clock cuts to the tenth
     * ({@link Clock#precise}), so paused at 1.37 s, shown as 1.3, a step goes to 1.4, and every
     * step shows the next tenth.
     */
    public void stepForward() {
        playing = false;
        double fs = source.info().frameSeconds();
        setTime((shownFrame(fs) + 1) * fs);
    }

    /** Pauses and moves to the frame before the one the clock shows. */
    public void stepBack() {
        playing = false;
        double fs = source.info().frameSeconds();
        setTime((shownFrame(fs) - 1) * fs);
    }

    // The frame the clock shows: cut, as the clock cuts, with the same allowance for a time that
    // lies a rounding error below a frame.
    private long shownFrame(double fs) {
        return (long) Math.floor(time / fs + 1e-6);
    }

    /** Jumps {@link #JUMP} seconds forward (or back, with a negative sign). */
    public void jump(int sign) {
        setTime(time + sign * JUMP);
    }

    public void faster() {
        speed = Math.min(SPEEDS.length - 1, speed + 1);
    }

    public void slower() {
        speed = Math.max(0, speed - 1);
    }

    /** To the first frame. */
    public void home() {
        setTime(source.firstTime());
    }

    /** To the last frame there is (the live edge of a match being played). */
    public void end() {
        setTime(source.lastTime());
    }

    /** To a time, clamped to the frames there are. */
    public void seek(double t) {
        setTime(t);
    }

    public void toggleZones() {
        zones = !zones;
    }

    public void toggleHelp() {
        help = !help;
    }

    public void closeHelp() {
        help = false;
    }

    /** Selects a player (0-21), or clears the selection with -1. */
    public void select(int player) {
        selected = player;
    }

    private void setTime(double t) {
        source.want(t);
        time = Math.max(source.firstTime(), Math.min(source.lastTime(), t));
    }

    /** A line for the scoreboard's right: speed and state. */
    public String status() {
        double s = speed();
        String sp = s >= 1 ? "x" + (int) s : s == 0.5 ? "x1/2" : "x1/4";
        String state = playing ? "playing" : "paused";
        if (!source.complete()) {
            state = "live, " + state;
        }
        return sp + "  " + state + "  (H: help)";
    }

    /** The goals of the match so far, in order (cached: copied again only when events came in). */
    public List<MatchEvent> goals() {
        int n = source.eventCount();
        if (n != eventsSeen) {
            goals = source.events().stream().filter(e -> e.type() == EventType.GOAL).toList();
            eventsSeen = n;
        }
        return goals;
    }

    /** The banner for a goal scored in the last few seconds before now, or null. */
    public String banner() {
        List<MatchEvent> events = goals();
        for (int k = events.size() - 1; k >= 0; k--) {
            MatchEvent e = events.get(k);
            if (e.time() > time + 1e-9) {
                continue;
            }
            if (time - e.time() > BANNER_SECONDS) {
                return null;
            }
            MatchInfo info = source.info();
            String who = e.player() >= 0 && MatchInfo.side(e.player()) == e.side()
                    ? " - " + info.label(e.player()) + " " + info.player(e.player()).name()
                    : " (own goal)";
            return "GOAL  " + info.sheet(e.side()).name() + who;
        }
        return null;
    }
}
