package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.knowledge.QTable;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.Simulation;

/** Switch credit on a short constructed possession, by hand: the goal reaches the decisions since the ball was won. */
class GoalCreditTest {
    private Simulation sim;
    private Policy[] all;
    private GoalCredit[] credits;

    private void decide(int index, long inputs, int action, double time) {
        Decision d = new Decision(new SplittableRandom(1));
        d.inputs = inputs;
        d.time = time;
        for (GoalCredit g : credits) {
            g.onDecision(sim.match().player(index), d, action, all[index]);
        }
    }

    @Test
    void aGoalCreditsTheScorersPossessionAndCostsTheConcedersTheirs() {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        all = new Policy[Match.PLAYERS];
        System.arraycopy(Lineups.side("rule", home), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(Lineups.side("rule", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        sim = new Simulation(home, away, 10, 1, all);
        QTable[] homeTables = new QTable[Match.TEAM_SIZE];
        QTable[] awayTables = new QTable[Match.TEAM_SIZE];
        for (int k = 1; k < Match.TEAM_SIZE; k++) {
            homeTables[k] = new QTable();
            awayTables[k] = new QTable();
        }
        GoalCredit h = new GoalCredit(Side.HOME, sim, k -> homeTables[k]);
        GoalCredit a = new GoalCredit(Side.AWAY, sim, k -> awayTables[k]);
        credits = new GoalCredit[] {h, a};
        int away9 = Match.TEAM_SIZE + 8;
        int away5 = Match.TEAM_SIZE + 5;
        for (GoalCredit g : new GoalCredit[] {h, a}) {
            g.onEvent(new MatchEvent(5.0, EventType.CONTROL, Side.AWAY, away9, -1, 0, true));
        }
        decide(3, 0b1L, 9, 6.0);        // home 3 chases while away have the ball: before the possession
        decide(away5, 0b100L, 9, 7.0);  // away 5, still their possession: before they lose it
        for (GoalCredit g : new GoalCredit[] {h, a}) {
            g.onEvent(new MatchEvent(8.0, EventType.CONTROL, Side.HOME, 3, -1, 0, true));
        }
        decide(3, 0b10L, 15, 9.0);      // home 3 passes, 3 s before the goal
        decide(away5, 0b100L, 2, 9.5);  // away 5 defends, 2.5 s before it
        decide(9, 0b11L, 1, 10.0);      // home 9 runs, 2 s before
        decide(9, 0b111L, 20, 11.0);    // home 9 shoots
        for (GoalCredit g : new GoalCredit[] {h, a}) {
            g.onEvent(new MatchEvent(11.0, EventType.SHOT, Side.HOME, 9, -1, 20, true));
            g.onEvent(new MatchEvent(12.0, EventType.GOAL, Side.HOME, 9, -1, 0, true));
        }
        assertEquals(0, homeTables[3].visits(0b1L, 9), "before the ball was won");
        assertEquals(729.0, homeTables[3].q(0b10L, 15), 1e-9);    // 1000 * 0.9^3
        assertEquals(810.0, homeTables[9].q(0b11L, 1), 1e-9);     // 1000 * 0.9^2
        assertEquals(1000.0, homeTables[9].q(0b111L, 20), 1e-9);  // the scoring shot
        assertEquals(0, awayTables[5].visits(0b100L, 9), "before the ball was lost");
        assertEquals(-500 * Math.pow(0.9, 2.5), awayTables[5].q(0b100L, 2), 1e-9);
        // After the goal nothing is pending: a second goal credits only what comes after it.
        decide(9, 0b111L, 20, 13.0);
        for (GoalCredit g : new GoalCredit[] {h, a}) {
            g.onEvent(new MatchEvent(13.0, EventType.KICK_OFF, Side.AWAY, -1, -1, 0, true));
            g.onEvent(new MatchEvent(14.0, EventType.GOAL, Side.HOME, 9, -1, 0, true));
        }
        assertEquals(1, homeTables[9].visits(0b111L, 20));
    }
}
