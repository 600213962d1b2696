package qsoccer.replay;

import static qsoccer.replay.ReplayFormat.AWAY_GOALS;
import static qsoccer.replay.ReplayFormat.BALL_X;
import static qsoccer.replay.ReplayFormat.BALL_Y;
import static qsoccer.replay.ReplayFormat.BALL_Z;
import static qsoccer.replay.ReplayFormat.CHANNELS;
import static qsoccer.replay.ReplayFormat.FLAGS;
import static qsoccer.replay.ReplayFormat.FLAG_CUT;
import static qsoccer.replay.ReplayFormat.HOME_GOALS;
import static qsoccer.replay.ReplayFormat.PER_PLAYER;
import static qsoccer.replay.ReplayFormat.PLAYER_BASE;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import qsoccer.action.Action;
import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;

/**
 * A recorded match in memory: its metadata, its frames in one flat array of 16-bit fixed-point
 * channels, its events, and its decisions in parallel primitive columns indexed by player. The
 * recorder appends to one while the match runs (a live viewer may read it meanwhile, hence the
 * lock); the reader fills one from a file.
 */
public final class Replay implements FrameSource {
    private final MatchInfo info;

    private int frames;
    private int[] ticks;
    private short[] data;

    private final List<MatchEvent> events = new ArrayList<>();

    private int decisions;
    private int[] decisionTick;
    private byte[] decisionPlayer;
    private long[] decisionInputs;
    private byte[] decisionAction;
    /** Offset of a decision's 28 scores in {@link #scores}, or -1 when it has none. */
    private int[] decisionScores;
    private float[] scores = new float[0];
    private int scoreValues;
    private final int[][] byPlayer = new int[Match.PLAYERS][];
    private final int[] byPlayerCount = new int[Match.PLAYERS];

    private boolean complete;

    /** An empty recording with room for about this many frames and decisions before it grows. */
    Replay(MatchInfo info, int frameCapacity, int decisionCapacity) {
        this.info = info;
        int fc = Math.max(16, frameCapacity);
        int dc = Math.max(16, decisionCapacity);
        ticks = new int[fc];
        data = new short[fc * CHANNELS];
        decisionTick = new int[dc];
        decisionPlayer = new byte[dc];
        decisionInputs = new long[dc];
        decisionAction = new byte[dc];
        decisionScores = new int[dc];
        int per = Math.max(16, dc / Match.PLAYERS);
        for (int i = 0; i < Match.PLAYERS; i++) {
            byPlayer[i] = new int[per];
        }
    }

    // ---- Appending (recorder and reader) ----------------------------------------------------

    /** Appends a frame at step {@code tick} from {@link ReplayFormat#CHANNELS} channel values. */
    synchronized void addFrame(int tick, short[] channels) {
        if (frames == ticks.length) {
            int n = grow(frames);
            ticks = Arrays.copyOf(ticks, n);
            data = Arrays.copyOf(data, n * CHANNELS);
        }
        ticks[frames] = tick;
        System.arraycopy(channels, 0, data, frames * CHANNELS, CHANNELS);
        frames++;
    }

    /** Appends an event. */
    synchronized void addEvent(MatchEvent e) {
        events.add(e);
    }

    /** Appends a decision; {@code s} holds 28 scores from {@code off}, or is null. */
    synchronized void addDecision(int tick, int player, long inputs, int action, double[] s) {
        int k = startDecision(tick, player, inputs, action, s != null);
        if (s != null) {
            int o = decisionScores[k];
            for (int j = 0; j < Action.COUNT; j++) {
                scores[o + j] = (float) s[j];
            }
        }
    }

    /** Appends a decision with scores as read from a file ({@code s} from {@code off}), or none. */
    synchronized void addDecision(int tick, int player, long inputs, int action, float[] s, int off) {
        int k = startDecision(tick, player, inputs, action, s != null);
        if (s != null) {
            System.arraycopy(s, off, scores, decisionScores[k], Action.COUNT);
        }
    }

    private int startDecision(int tick, int player, long inputs, int action, boolean hasScores) {
        if (decisions == decisionTick.length) {
            int n = grow(decisions);
            decisionTick = Arrays.copyOf(decisionTick, n);
            decisionPlayer = Arrays.copyOf(decisionPlayer, n);
            decisionInputs = Arrays.copyOf(decisionInputs, n);
            decisionAction = Arrays.copyOf(decisionAction, n);
            decisionScores = Arrays.copyOf(decisionScores, n);
        }
        int k = decisions++;
        decisionTick[k] = tick;
        decisionPlayer[k] = (byte) player;
        decisionInputs[k] = inputs;
        decisionAction[k] = (byte) action;
        if (hasScores) {
            if (scoreValues + Action.COUNT > scores.length) {
                scores = Arrays.copyOf(scores, Math.max(grow(scores.length), scoreValues + Action.COUNT));
            }
            decisionScores[k] = scoreValues;
            scoreValues += Action.COUNT;
        } else {
            decisionScores[k] = -1;
        }
        int[] mine = byPlayer[player];
        if (byPlayerCount[player] == mine.length) {
            mine = Arrays.copyOf(mine, grow(mine.length));
            byPlayer[player] = mine;
        }
        mine[byPlayerCount[player]++] = k;
        return k;
    }

    /**
     * Takes over whole frame columns at once (the reader's fast path; the arrays become the
     * replay's own): {@code n} frames, their steps, and their channels frame after frame.
     */
    synchronized void loadFrames(int n, int[] frameTicks, short[] channels) {
        frames = n;
        ticks = frameTicks;
        data = channels;
    }

    /**
     * Takes over whole decision columns at once (the reader's fast path), in the match's order;
     * {@code scoreAt[k]} is decision k's offset into {@code allScores}, or -1.
     */
    synchronized void loadDecisions(int n, int[] tick, byte[] player, long[] inputs, byte[] action, int[] scoreAt,
                                    float[] allScores) {
        decisions = n;
        decisionTick = tick;
        decisionPlayer = player;
        decisionInputs = inputs;
        decisionAction = action;
        decisionScores = scoreAt;
        scores = allScores;
        scoreValues = allScores.length;
        java.util.Arrays.fill(byPlayerCount, 0);
        for (int k = 0; k < n; k++) {
            byPlayerCount[player[k]]++;
        }
        for (int p = 0; p < Match.PLAYERS; p++) {
            byPlayer[p] = new int[Math.max(16, byPlayerCount[p])];
            byPlayerCount[p] = 0;
        }
        for (int k = 0; k < n; k++) {
            int p = player[k];
            byPlayer[p][byPlayerCount[p]++] = k;
        }
    }

    /** Marks the recording as finished: no frame will follow. */
    synchronized void finish() {
        complete = true;
    }

    private static int grow(int n) {
        return n + (n >> 1) + 16;
    }

    // ---- Reading ------------------------------------------------------------------------------

    @Override
    public MatchInfo info() {
        return info;
    }

    @Override
    public synchronized boolean complete() {
        return complete;
    }

    /** Number of frames. */
    public synchronized int frameCount() {
        return frames;
    }

    /** The simulation step at which frame f was taken. */
    public synchronized int frameTick(int f) {
        check(f);
        return ticks[f];
    }

    /** Match time of frame f in seconds. */
    public synchronized double frameTime(int f) {
        check(f);
        return ticks[f] * info.dt();
    }

    /** Whether a kick-off (players reset to their halves) happened since the frame before f. */
    public synchronized boolean cutBefore(int f) {
        check(f);
        return (data[f * CHANNELS + FLAGS] & FLAG_CUT) != 0;
    }

    /** Fills {@code out} with frame f exactly as stored. */
    public synchronized void frame(int f, Frame out) {
        check(f);
        fill(f, f, 0, out);
        out.time = ticks[f] * info.dt();
    }

    @Override
    public synchronized double firstTime() {
        return frames == 0 ? 0 : ticks[0] * info.dt();
    }

    @Override
    public synchronized double lastTime() {
        return frames == 0 ? 0 : ticks[frames - 1] * info.dt();
    }

    @Override
    public synchronized void sample(double time, Frame out) {
        if (frames == 0) {
            out.clear(time);
            return;
        }
        double first = ticks[0] * info.dt();
        double last = ticks[frames - 1] * info.dt();
        double t = Math.max(first, Math.min(last, time));
        double q = t / info.dt();
        int f = floorFrame(q);
        if (f >= frames - 1 || q <= ticks[f]) {
            fill(f, f, 0, out);
        } else {
            double a = (q - ticks[f]) / (ticks[f + 1] - ticks[f]);
            // After a goal everyone jumps to the kick-off: hold the old frame rather than glide.
            if ((data[(f + 1) * CHANNELS + FLAGS] & FLAG_CUT) != 0) {
                a = 0;
            }
            fill(f, f + 1, a, out);
        }
        out.time = t;
    }

    /** The index of the last frame at or before step q (0 when q is before the first). */
    private int floorFrame(double q) {
        int lo = 0;
        int hi = frames - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (ticks[mid] <= q) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    private void fill(int f0, int f1, double a, Frame out) {
        int b0 = f0 * CHANNELS;
        int b1 = f1 * CHANNELS;
        out.ballX = lerp(data[b0 + BALL_X], data[b1 + BALL_X], a);
        out.ballY = lerp(data[b0 + BALL_Y], data[b1 + BALL_Y], a);
        out.ballZ = lerp(data[b0 + BALL_Z], data[b1 + BALL_Z], a);
        out.homeGoals = data[b0 + HOME_GOALS];
        out.awayGoals = data[b0 + AWAY_GOALS];
        for (int i = 0; i < Match.PLAYERS; i++) {
            int c = PLAYER_BASE + PER_PLAYER * i;
            out.x[i] = lerp(data[b0 + c], data[b1 + c], a);
            out.y[i] = lerp(data[b0 + c + 1], data[b1 + c + 1], a);
            double h0 = ReplayFormat.radians(data[b0 + c + 2]);
            double h1 = ReplayFormat.radians(data[b1 + c + 2]);
            out.heading[i] = a == 0 ? Angles.wrap(h0) : Angles.wrap(h0 + a * Angles.diff(h1, h0));
            out.action[i] = data[b0 + c + 3];
        }
    }

    private static double lerp(short v0, short v1, double a) {
        double m0 = ReplayFormat.metres(v0);
        return a == 0 ? m0 : m0 + a * (ReplayFormat.metres(v1) - m0);
    }

    @Override
    public synchronized int eventCount() {
        return events.size();
    }

    @Override
    public synchronized List<MatchEvent> events() {
        return List.copyOf(events);
    }

    /** Number of decisions. */
    public synchronized int decisionCount() {
        return decisions;
    }

    /** Decision k (0-based, in time order). */
    public synchronized DecisionRecord decision(int k) {
        if (k < 0 || k >= decisions) {
            throw new IndexOutOfBoundsException("decision " + k + " of " + decisions);
        }
        float[] s = null;
        if (decisionScores[k] >= 0) {
            s = Arrays.copyOfRange(scores, decisionScores[k], decisionScores[k] + Action.COUNT);
        }
        return new DecisionRecord(decisionTick[k] * info.dt(), decisionPlayer[k], decisionInputs[k],
                decisionAction[k], s);
    }

    /** Number of decisions player i made. */
    public synchronized int decisionCount(int player) {
        return byPlayerCount[player];
    }

    @Override
    public synchronized DecisionRecord decisionAt(int player, double time) {
        int[] mine = byPlayer[player];
        int n = byPlayerCount[player];
        double q = time / info.dt() + 1e-6;
        int lo = 0;
        int hi = n - 1;
        int found = -1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            if (decisionTick[mine[mid]] <= q) {
                found = mid;
                lo = mid + 1;
            } else {
                hi = mid - 1;
            }
        }
        return found < 0 ? null : decision(mine[found]);
    }

    // ---- For the writer ------------------------------------------------------------------------

    /**
     * The columns as they stand, for the writer. Appends only write past the counts (or into new
     * arrays), so what lies below the counts never changes and may be read without the lock.
     */
    synchronized Columns columns() {
        return new Columns(frames, ticks, data, List.copyOf(events), decisions, decisionTick, decisionPlayer,
                decisionInputs, decisionAction, decisionScores, scores);
    }

    /** A consistent view of the recorded columns (see {@link #columns()}). */
    record Columns(int frames, int[] ticks, short[] data, List<MatchEvent> events, int decisions,
                   int[] decisionTick, byte[] decisionPlayer, long[] decisionInputs, byte[] decisionAction,
                   int[] decisionScores, float[] scores) {
    }

    private void check(int f) {
        if (f < 0 || f >= frames) {
            throw new IndexOutOfBoundsException("frame " + f + " of " + frames);
        }
    }
}
