package qsoccer.replay;

import java.util.List;

import qsoccer.match.MatchEvent;
import qsoccer.sim.Simulation;

/**
 * A live match feed: a match played while it is watched, the viewer's other frame source. The
 * simulation runs on its own thread into a recorder, and the viewer reads the growing recording
 * (the replay's lock keeps the two apart); it lives here, not in the viewer, so the viewer only
 * reads frames and never runs a match. The thread plays only a little ahead of the time the
 * viewer asks for, so the match unfolds at real time times the viewer's speed, pauses when the
 * viewer pauses, and can still be stepped back through.
 */
public final class LiveMatch implements FrameSource, AutoCloseable {
    /** How far (match seconds) the simulation may run ahead of what the viewer wants. */
    public static final double LEAD = 1.0;
    /** Steps taken between two looks at the viewer's wish. */
    static final int BATCH = 4;

    private final Simulation sim;
    private final Replay replay;
    private final Thread thread;
    private final Object pace = new Object();
    private double wanted;
    private boolean stopped;
    private volatile Throwable failure;

    /** Wraps a simulation that has not started; {@code seed} is the one it was made with. */
    public LiveMatch(Simulation sim, long seed) {
        this.sim = sim;
        this.replay = Recorder.attach(sim, seed).replay();
        this.thread = new Thread(this::play, "qsoccer-live-match");
        thread.setDaemon(true);
    }

    /** Starts playing (up to {@link #LEAD} seconds ahead of the viewer). */
    public LiveMatch start() {
        thread.start();
        return this;
    }

    private void play() {
        try {
            while (!sim.match().isOver()) {
                synchronized (pace) {
                    while (!stopped && sim.match().time() >= wanted + LEAD) {
                        pace.wait();
                    }
                    if (stopped) {
                        return;
                    }
                }
                for (int k = 0; k < BATCH && !sim.match().isOver(); k++) {
                    sim.tick();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException | Error e) {
            // Kept for the viewer to report in one line; a bug in the match must neither vanish
            // with its thread nor print a stack trace.
            failure = e;
        }
    }

    /** What stopped the match thread by failing, or null. */
    @Override
    public Throwable failure() {
        return failure;
    }

    @Override
    public void want(double time) {
        synchronized (pace) {
            if (time > wanted) {
                wanted = time;
                pace.notifyAll();
            }
        }
    }

    /** Stops the match thread and waits briefly for it. */
    @Override
    public void close() {
        synchronized (pace) {
            stopped = true;
            pace.notifyAll();
        }
        try {
            thread.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** The recording so far. */
    public Replay replay() {
        return replay;
    }

    @Override
    public MatchInfo info() {
        return replay.info();
    }

    @Override
    public double firstTime() {
        return replay.firstTime();
    }

    @Override
    public double lastTime() {
        return replay.lastTime();
    }

    @Override
    public boolean complete() {
        return replay.complete();
    }

    @Override
    public void sample(double time, Frame out) {
        replay.sample(time, out);
    }

    @Override
    public int eventCount() {
        return replay.eventCount();
    }

    @Override
    public List<MatchEvent> events() {
        return replay.events();
    }

    @Override
    public DecisionRecord decisionAt(int player, double time) {
        return replay.decisionAt(player, time);
    }
}
