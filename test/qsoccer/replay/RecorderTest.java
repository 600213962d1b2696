package qsoccer.replay;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.action.Action;
import qsoccer.geom.Angles;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.sim.Simulation;
import qsoccer.sim.TraceWriter;

/** A recorded match replayed is the same match, and recording it changes nothing. */
class RecorderTest {
    @TempDir
    Path tmp;

    /** A second, unrecorded simulation of the same seed, sampled at the steps the recorder keeps. */
    static List<double[]> truth(long seed, double minutes, String home, String away) {
        Simulation sim = TestMatches.sim(seed, minutes, home, away);
        List<double[]> rows = new ArrayList<>();
        rows.add(snapshot(sim.match()));
        sim.addTickListener(s -> {
            if (s.match().ticks() % ReplayFormat.DEFAULT_FRAME_INTERVAL == 0 || s.match().isOver()) {
                rows.add(snapshot(s.match()));
            }
        });
        sim.run();
        return rows;
    }

    static double[] snapshot(Match m) {
        double[] v = new double[6 + 4 * Match.PLAYERS];
        v[0] = m.ticks();
        v[1] = m.ball().x;
        v[2] = m.ball().y;
        v[3] = m.ball().z;
        v[4] = m.goals(Side.HOME);
        v[5] = m.goals(Side.AWAY);
        for (int i = 0; i < Match.PLAYERS; i++) {
            Player p = m.player(i);
            v[6 + 4 * i] = p.x;
            v[7 + 4 * i] = p.y;
            v[8 + 4 * i] = p.heading;
            v[9 + 4 * i] = p.action;
        }
        return v;
    }

    @Test
    void replayedPositionsAreTheSimulationsWithinOneCentimetre() {
        Replay r = TestMatches.recorded(7, 2, "rule", "random");
        // Through the file too: what is read back must be what was recorded.
        Replay back = ReplayReader.decode(ReplayWriter.encode(r), "mem");
        List<double[]> truth = truth(7, 2, "rule", "random");
        assertEquals(truth.size(), r.frameCount());
        assertEquals(truth.size(), back.frameCount());
        assertEquals(2 * 60 / 0.1 + 1, r.frameCount(), "a frame every 0.1 s and one at the start");
        double pos = 0.5 / ReplayFormat.POSITION_SCALE + 1e-9;
        double head = Math.PI / 32768 + 1e-9;
        Frame f = new Frame();
        Frame g = new Frame();
        for (int k = 0; k < truth.size(); k++) {
            double[] t = truth.get(k);
            r.frame(k, f);
            back.frame(k, g);
            assertEquals((int) t[0], r.frameTick(k));
            assertEquals(t[0] * Match.DT, f.time, 1e-9);
            assertEquals(t[1], f.ballX, pos, "ball x at frame " + k);
            assertEquals(t[2], f.ballY, pos);
            assertEquals(t[3], f.ballZ, pos);
            assertEquals((int) t[4], f.homeGoals);
            assertEquals((int) t[5], f.awayGoals);
            for (int i = 0; i < Match.PLAYERS; i++) {
                assertEquals(t[6 + 4 * i], f.x[i], pos, "x of player " + i + " at frame " + k);
                assertEquals(t[7 + 4 * i], f.y[i], pos);
                assertEquals(0, Angles.diff(t[8 + 4 * i], f.heading[i]), head);
                assertEquals((int) t[9 + 4 * i], f.action[i]);
                assertEquals(f.x[i], g.x[i], 0);
                assertEquals(f.y[i], g.y[i], 0);
                assertEquals(f.heading[i], g.heading[i], 0);
                assertEquals(f.action[i], g.action[i]);
            }
            assertEquals(f.ballZ, g.ballZ, 0);
        }
        assertTrue(r.complete() && back.complete());
    }

    @Test
    void recordingDoesNotChangeTheMatch() {
        Simulation plain = TestMatches.sim(5, 2, "random", "rule");
        TraceWriter a = new TraceWriter();
        plain.addDecisionListener(a);
        plain.run();
        Simulation recorded = TestMatches.sim(5, 2, "random", "rule");
        TraceWriter b = new TraceWriter();
        recorded.addDecisionListener(b);
        Recorder.attach(recorded, 5);
        recorded.run();
        assertEquals(a.text(), b.text());
        assertEquals(plain.match().goals(Side.HOME), recorded.match().goals(Side.HOME));
        assertEquals(plain.match().goals(Side.AWAY), recorded.match().goals(Side.AWAY));
    }

    @Test
    void eventsAndDecisionsAreKept() {
        Simulation sim = TestMatches.sim(3, 2, "scored", "rule");
        List<MatchEvent> seen = new ArrayList<>();
        sim.addMatchListener(seen::add);
        Recorder rec = Recorder.attach(sim, 3);
        sim.run();
        Replay r = ReplayReader.decode(ReplayWriter.encode(rec.replay()), "mem");
        assertEquals("scored", r.info().policies().get(3));
        assertEquals("rule", r.info().policies().get(0), "the keeper plays by the rules");
        assertEquals(3, r.info().seed());
        assertEquals(2.0, r.info().minutes());
        assertEquals(Match.DT, r.info().dt());

        List<MatchEvent> events = r.events();
        MatchEvent first = events.get(0);
        assertEquals(EventType.KICK_OFF, first.type());
        assertEquals(0.0, first.time());
        assertEquals(Side.HOME, first.side());
        assertEquals(seen, events.subList(1, events.size()), "every event after the first kick-off, as it came");
        long goals = events.stream().filter(e -> e.type() == EventType.GOAL).count();
        Frame last = new Frame();
        r.frame(r.frameCount() - 1, last);
        assertEquals(goals, last.homeGoals + last.awayGoals);
        assertEquals(EventType.FULL_TIME, events.get(events.size() - 1).type());

        assertEquals(sim.decisionCount(), r.decisionCount());
        assertEquals(rec.replay().decisionCount(), r.decisionCount());
        for (int k = 0; k < r.decisionCount(); k += 37) {
            DecisionRecord want = rec.replay().decision(k);
            DecisionRecord got = r.decision(k);
            assertEquals(want.time(), got.time(), 1e-9);
            assertEquals(want.player(), got.player());
            assertEquals(want.inputs(), got.inputs());
            assertEquals(want.action(), got.action());
            assertTrue(got.legal(got.action()));
            assertArrayEquals(want.scores(), got.scores());
            boolean scored = got.player() >= 1 && got.player() < Match.TEAM_SIZE;
            assertEquals(scored, got.hasScores(), "player " + got.player());
            if (scored) {
                for (int id = 1; id <= Action.COUNT; id++) {
                    float s = got.scores()[id - 1];
                    assertEquals(got.legal(id), !Float.isNaN(s));
                    if (got.legal(id)) {
                        assertEquals((float) (10.0 * id + got.time()), s, 1e-3);
                    }
                }
            }
        }
        // The last decision of a player at a time is the latest one at or before it.
        DecisionRecord d = r.decisionAt(7, 30.0);
        assertNotNull(d);
        assertEquals(7, d.player());
        assertTrue(d.time() <= 30.0 && d.time() > 30.0 - 0.6, "time " + d.time());
        assertEquals(r.decisionAt(7, d.time()), d);
        assertNull(r.decisionAt(7, -1));
    }

    @Test
    void sampleInterpolatesBetweenFramesButNotAcrossAKickOff() {
        Replay r = TestMatches.recorded(3, 2, "rule", "rule");
        Frame a = new Frame();
        Frame b = new Frame();
        Frame mid = new Frame();
        int k = 200;
        r.frame(k, a);
        r.frame(k + 1, b);
        r.sample((a.time + b.time) / 2, mid);
        for (int i = 0; i < Match.PLAYERS; i++) {
            assertEquals((a.x[i] + b.x[i]) / 2, mid.x[i], 1e-9);
        }
        assertEquals((a.ballZ + b.ballZ) / 2, mid.ballZ, 1e-9);
        // Clamped outside the recording.
        r.sample(-5, mid);
        assertEquals(0, mid.time);
        r.sample(1e6, mid);
        assertEquals(r.lastTime(), mid.time);
        for (int f = 1; f < r.frameCount(); f++) {
            if (r.cutBefore(f)) {
                r.frame(f - 1, a);
                r.frame(f, b);
                r.sample(a.time + 0.05, mid);
                assertEquals(a.x[0], mid.x[0], 0, "held, not glided, before a kick-off");
                return;
            }
        }
        // The half-time kick-off always cuts.
        throw new AssertionError("no kick-off cut found");
    }

    @Test
    void sameSeedSameBytesAndAtomicWrite() throws Exception {
        Replay a = TestMatches.recorded(9, 1, "random", "random");
        Replay b = TestMatches.recorded(9, 1, "random", "random");
        Path fa = tmp.resolve("a.qsr");
        ReplayWriter.write(a, fa);
        assertArrayEquals(Files.readAllBytes(fa), ReplayWriter.encode(b));
        try (var list = Files.list(tmp)) {
            assertEquals(List.of(fa), list.toList(), "no temporary file left behind");
        }
        assertFalse(ReplayReader.read(fa).events().isEmpty());
    }
}
