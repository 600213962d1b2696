package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.util.function.IntFunction;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.policy.ClientPolicy;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;
import qsoccer.policy.RulePolicy;

/**
 * A match stepped by a client plays exactly as the match loop plays it when the client chooses
 * what the policy would have: the stop inside a tick changes nothing.
 */
class SteppingTest {
    private static Simulation sim(long seed, double minutes, Policy[] policies) {
        return new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), minutes, seed, policies);
    }

    /** The policies with the home outfielders in {@code controlled} (slots) handed to a client. */
    private static Policy[] withClients(Policy[] base, int... controlled) {
        Policy[] p = base.clone();
        for (int slot : controlled) {
            p[slot] = new ClientPolicy();
        }
        return p;
    }

    /** The trace of a match without its policy column (a client's player is named client). */
    private static String moves(TraceWriter t) {
        return t.text().replaceAll(",[a-z]+\n", "\n");
    }

    /** Plays a stepped match, the client answering each player with {@code brain(i)}; returns the trace and the stops. */
    private static String stepped(Simulation s, IntFunction<Policy> brain, int[] stops, int[] together) {
        TraceWriter t = new TraceWriter();
        s.addDecisionListener(t);
        Policy[] brains = new Policy[Match.PLAYERS];
        while (s.playToClientDecision()) {
            stops[0]++;
            int n = 0;
            for (int i = 0; i < Match.PLAYERS; i++) {
                if (s.mustDecide(i)) {
                    n++;
                    if (brains[i] == null) {
                        brains[i] = brain.apply(i);
                    }
                    s.decide(i, brains[i].choose(s.lastDecision(i)));
                }
            }
            assertTrue(n > 0, "a stop has someone to decide");
            together[0] = Math.max(together[0], n);
        }
        assertTrue(s.match().isOver());
        assertFalse(s.playToClientDecision(), "over is over");
        return moves(t);
    }

    private static String played(Simulation s) {
        TraceWriter t = new TraceWriter();
        s.addDecisionListener(t);
        s.run();
        return moves(t);
    }

    @Test
    void aClientThatChoosesAsTheRulesReplaysTheRuleMatch() {
        int[] all = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        String normal = played(sim(4, 2, SimulationTest.policies("rule", "rule")));
        int[] stops = new int[1];
        int[] together = new int[1];
        String client = stepped(sim(4, 2, withClients(SimulationTest.policies("rule", "rule"), all)), i -> new RulePolicy(),
                stops, together);
        assertEquals(normal, client);
        assertEquals(10, together[0], "at the kick-off all ten decide together");
        assertTrue(stops[0] > 500, "stops " + stops[0]);
    }

    @Test
    void aClientThatChoosesAtRandomReplaysTheRandomMatch() {
        // A random choice draws from the player's own stream, which the client's Decision carries.
        String normal = played(sim(8, 2, SimulationTest.policies("random", "rule")));
        String client = stepped(sim(8, 2, withClients(SimulationTest.policies("random", "rule"), 3, 7, 9)),
                i -> new RandomPolicy(), new int[1], new int[1]);
        assertEquals(normal, client);
    }

    @Test
    void onlyClientsPlayersAreAskedAndOnlyLegalActionsTaken() {
        Simulation s = sim(2, 1, withClients(SimulationTest.policies("rule", "rule"), 9));
        assertTrue(s.playToClientDecision());
        for (int i = 0; i < Match.PLAYERS; i++) {
            assertEquals(i == 9, s.mustDecide(i), "player " + i);
        }
        assertThrows(IllegalArgumentException.class, () -> s.decide(8, 3), "not a client's player");
        boolean has = s.lastDecision(9).legal(Action.DRIBBLE.id());
        int illegal = has ? Action.TACKLE.id() : Action.DRIBBLE.id();
        assertThrows(IllegalArgumentException.class, () -> s.decide(9, illegal));
        assertThrows(IllegalArgumentException.class, () -> s.decide(9, 0));
        assertThrows(IllegalArgumentException.class, () -> s.decide(9, 29));
        assertThrows(IllegalStateException.class, s::playToClientDecision, "no action given yet");
        assertThrows(IllegalStateException.class, s::tick, "a stepped match is not ticked");
        assertEquals(Role.ATT, s.lastDecision(9).role);
        s.decide(9, Action.CHASE_BALL.id());
        assertTrue(s.playToClientDecision());
        assertTrue(s.mustDecide(9));
        assertTrue(s.match().time() > 0);
    }

    @Test
    void steppingAllocatesNothingOnceWarm() {
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        int[] all = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
        Simulation s = sim(3, 90, withClients(SimulationTest.policies("rule", "random"), all));
        Policy brain = new RandomPolicy();
        Runnable steps = () -> {
            for (int k = 0; k < 10_000 && s.playToClientDecision(); k++) {
                for (int i = 1; i <= 10; i++) {
                    if (s.mustDecide(i)) {
                        s.decide(i, brain.choose(s.lastDecision(i)));
                    }
                }
            }
        };
        steps.run();
        long tid = Thread.currentThread().getId();
        long before = bean.getThreadAllocatedBytes(tid);
        steps.run();
        long bytes = bean.getThreadAllocatedBytes(tid) - before;
        assertTrue(bytes < 64 * 1024, "allocated " + bytes + " bytes in 10,000 stops");
    }
}
