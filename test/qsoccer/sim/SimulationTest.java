package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.perception.Inputs;
import qsoccer.policy.ExplorePolicy;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;
import qsoccer.policy.RulePolicy;

/** The match loop is deterministic per seed and only ever starts legal actions. */
class SimulationTest {
    static Policy[] policies(String home, String away) {
        Policy[] p = new Policy[Match.PLAYERS];
        TeamSheet sheet = TeamSheet.defaultHome();
        for (int i = 0; i < Match.PLAYERS; i++) {
            String kind = i < Match.TEAM_SIZE ? home : away;
            boolean keeper = sheet.players().get(i % Match.TEAM_SIZE).role() == Role.GK;
            p[i] = keeper || kind.equals("rule") ? new RulePolicy() : new RandomPolicy();
        }
        return p;
    }

    static String trace(long seed, double minutes, String home, String away) {
        Simulation sim = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), minutes, seed,
                policies(home, away));
        TraceWriter t = new TraceWriter();
        sim.addDecisionListener(t);
        sim.run();
        return t.text();
    }

    @Test
    void sameSeedSameTraceDifferentSeedDifferentTrace() {
        String a = trace(11, 1, "random", "random");
        String b = trace(11, 1, "random", "random");
        String c = trace(12, 1, "random", "random");
        assertEquals(a, b);
        assertNotEquals(a, c);
    }

    @Test
    void traceRowsAreLegalAndCarryTheRole() {
        String text = trace(3, 1, "random", "rule");
        String[] lines = text.split("\n");
        assertEquals(TraceWriter.HEADER, lines[0]);
        assertTrue(lines.length > 1000, "decisions: " + lines.length);
        for (int i = 1; i < lines.length; i++) {
            String[] f = lines[i].split(",");
            assertEquals(7, f.length, lines[i]);
            long bits = Inputs.parse(f[4]);
            assertTrue(bits >= 0, lines[i]);
            Role role = Role.fromCode(f[3]);
            for (Role r : Role.values()) {
                assertEquals(r == role, Inputs.get(bits, Inputs.I_AM_GOALKEEPER + r.ordinal()), lines[i]);
            }
            int action = Integer.parseInt(f[5]);
            assertTrue(Action.of(action).legal(Inputs.get(bits, Inputs.I_HAVE_BALL)), lines[i]);
            if (role == Role.GK) {
                assertEquals("rule", f[6], "keepers always play by the rules");
            }
        }
    }

    @Test
    void clockRunsTwoHalvesAndStops() {
        Simulation sim = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 2, 5,
                policies("random", "random"));
        int[] kickOffs = new int[1];
        boolean[] half = new boolean[1];
        sim.addMatchListener(e -> {
            switch (e.type()) {
                case KICK_OFF -> kickOffs[0]++;
                case HALF_TIME -> {
                    half[0] = true;
                    assertEquals(60.0, e.time(), 1e-9);
                }
                default -> { }
            }
        });
        sim.run();
        Match m = sim.match();
        assertTrue(m.isOver());
        assertEquals(120.0, m.time(), 1e-9);
        assertTrue(half[0]);
        // One at the start is emitted before listeners attach; one for the second half, one per goal.
        int goals = m.goals(qsoccer.match.Side.HOME) + m.goals(qsoccer.match.Side.AWAY);
        assertEquals(1 + goals, kickOffs[0]);
    }

    /** Every player's position and the ball's after each step, hashed. */
    static long worldHash(Simulation sim) {
        long[] h = {17};
        sim.addTickListener(s -> {
            Match m = s.match();
            h[0] = 31 * h[0] + Double.doubleToLongBits(m.ball().x) + 7 * Double.doubleToLongBits(m.ball().y);
            for (int i = 0; i < Match.PLAYERS; i++) {
                h[0] = 31 * h[0] + Double.doubleToLongBits(m.player(i).x);
            }
        });
        sim.run();
        return h[0];
    }

    @Test
    void randomPlayersSpareTheEncoderAndPlayTheSameMatch() {
        Simulation spared = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 1, 9,
                policies("random", "random"));
        long a = worldHash(spared);
        Simulation encoded = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 1, 9,
                policies("random", "random"));
        long[] withInputs = new long[1];
        encoded.addDecisionListener((p, d, action, policy) -> {
            if (d.inputs != 0) {
                withInputs[0]++;
            }
        });
        long b = worldHash(encoded);
        assertEquals(a, b, "the encoder must not change the match");
        assertEquals(encoded.decisionCount(), withInputs[0], "a listener gets every decision's inputs");
        assertEquals(spared.decisionCount(), encoded.decisionCount());
        // Without a listener, a random outfielder's inputs were never encoded; the rule keeper's were.
        int outfielder = 5;
        int keeper = 0;
        assertEquals(0L, spared.lastDecision(outfielder).inputs);
        assertNotEquals(0L, spared.lastDecision(keeper).inputs);
        assertTrue(new RulePolicy().readsInputs());
        assertFalse(new RandomPolicy().readsInputs());
        assertFalse(new ExplorePolicy(new RandomPolicy(), 0.5).readsInputs(), "exploring around random reads nothing");
        assertTrue(new ExplorePolicy(new RulePolicy(), 0.5).readsInputs(), "exploring passes the question on");
    }
}
