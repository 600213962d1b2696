package qsoccer.replay;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.MatchListener;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.physics.Ball;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.sim.DecisionListener;
import qsoccer.sim.Simulation;
import qsoccer.sim.TickListener;

/**
 * Records a simulation into a {@link Replay} while it runs: a frame every
 * {@link ReplayFormat#DEFAULT_FRAME_INTERVAL} steps, every event and every decision. It only
 * reads the match (it draws no random numbers and changes no state), so a recorded match plays
 * exactly as an unrecorded one. Per frame it copies 94 numbers into a reused array; nothing is
 * allocated per tick but the occasional growth of the replay's columns.
 */
public final class Recorder implements TickListener, DecisionListener, MatchListener {
    private final Replay replay;
    private final int interval;
    private final double dt;
    private final short[] scratch = new short[ReplayFormat.CHANNELS];
    private boolean cut;

    private Recorder(Replay replay, int interval, double dt) {
        this.replay = replay;
        this.interval = interval;
        this.dt = dt;
    }

    /**
     * Starts recording a simulation, keeping a frame every 0.1 s; call before it runs. The first
     * frame is the state now.
     *
     * @param seed the seed the simulation was made with (kept in the file; the simulation does not tell)
     */
    public static Recorder attach(Simulation sim, long seed) {
        return attach(sim, seed, ReplayFormat.DEFAULT_FRAME_INTERVAL);
    }

    /** Starts recording a simulation, keeping a frame every {@code interval} steps. */
    public static Recorder attach(Simulation sim, long seed, int interval) {
        if (interval < 1 || interval > Short.MAX_VALUE) {
            throw new IllegalArgumentException("frame interval must be 1-32767 steps, got " + interval);
        }
        Match m = sim.match();
        List<String> policies = new ArrayList<>(Match.PLAYERS);
        for (int i = 0; i < Match.PLAYERS; i++) {
            policies.add(sim.policy(i).name());
        }
        double minutes = m.halfLength() * 2 / 60.0;
        MatchInfo info = new MatchInfo(seed, minutes, Match.DT, interval, m.sheet(Side.HOME),
                m.sheet(Side.AWAY), policies);
        long steps = Math.round(info.length() / Match.DT);
        // About 3.7 decisions a step (22 players, one every 0.2-0.5 s): room for four before growing.
        Replay r = new Replay(info, (int) Math.min(1 << 22, steps / interval + 2), (int) Math.min(1 << 22, steps * 4));
        Recorder rec = new Recorder(r, interval, Match.DT);
        if (m.ticks() == 0) {
            // The match announces its first kick-off in its constructor, before anyone can listen.
            r.addEvent(firstKickOff(m));
        }
        rec.capture(m);
        sim.addMatchListener(rec);
        sim.addDecisionListener(rec);
        sim.addTickListener(rec);
        return rec;
    }

    /**
     * The match's first kick-off, which it announces in its constructor, before anyone can listen:
     * for those who join a match that has not started.
     */
    public static MatchEvent firstKickOff(Match m) {
        return new MatchEvent(0, EventType.KICK_OFF, Side.HOME, homeKicker(m), -1, 0, true);
    }

    /** The home player standing on the centre spot at the first kick-off. */
    private static int homeKicker(Match m) {
        int best = 0;
        double bestD = Double.MAX_VALUE;
        for (int i = 0; i < Match.TEAM_SIZE; i++) {
            Player p = m.player(i);
            double d = p.x * p.x + p.y * p.y;
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    /** The recording so far (complete after the final whistle); a live viewer may read it meanwhile. */
    public Replay replay() {
        return replay;
    }

    /** Plays {@code sim}, which has not started, to the end while recording it, and writes the replay to {@code file}. */
    public static void record(Simulation sim, long seed, Path file) {
        Recorder r = attach(sim, seed);
        sim.run();
        r.write(file);
    }

    /** Writes the recording to a file atomically. */
    public void write(Path file) {
        ReplayWriter.write(replay, file);
    }

    @Override
    public void afterTick(Simulation sim) {
        Match m = sim.match();
        if (m.ticks() % interval == 0 || m.isOver()) {
            capture(m);
            if (m.isOver()) {
                replay.finish();
            }
        }
    }

    @Override
    public void onDecision(Player p, Decision d, int action, Policy policy) {
        replay.addDecision(tick(d.time), p.index, d.inputs, action, d.hasScores ? d.scores : null);
    }

    @Override
    public void onEvent(MatchEvent e) {
        replay.addEvent(e);
        if (e.type() == EventType.KICK_OFF) {
            cut = true;
        }
    }

    private int tick(double time) {
        return (int) Math.round(time / dt);
    }

    private void capture(Match m) {
        short[] c = scratch;
        Ball b = m.ball();
        c[ReplayFormat.FLAGS] = (short) (cut ? ReplayFormat.FLAG_CUT : 0);
        cut = false;
        c[ReplayFormat.BALL_X] = ReplayFormat.position(b.x);
        c[ReplayFormat.BALL_Y] = ReplayFormat.position(b.y);
        c[ReplayFormat.BALL_Z] = ReplayFormat.position(b.z);
        c[ReplayFormat.HOME_GOALS] = (short) m.goals(Side.HOME);
        c[ReplayFormat.AWAY_GOALS] = (short) m.goals(Side.AWAY);
        for (int i = 0; i < Match.PLAYERS; i++) {
            Player p = m.player(i);
            int k = ReplayFormat.PLAYER_BASE + ReplayFormat.PER_PLAYER * i;
            c[k] = ReplayFormat.position(p.x);
            c[k + 1] = ReplayFormat.position(p.y);
            c[k + 2] = ReplayFormat.heading(p.heading);
            c[k + 3] = (short) p.action;
        }
        replay.addFrame((int) m.ticks(), c);
    }
}
