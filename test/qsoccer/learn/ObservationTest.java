package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.Role;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.Simulation;

/** Switch observe: an opponent's decisions, valued from his side's point of view, go into a learner of his role. */
class ObservationTest {
    private static Simulation ruleMatch(Policy[] all) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        System.arraycopy(Lineups.side("rule", home), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(Lineups.side("rule", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        return new Simulation(home, away, 10, 1, all);
    }

    @Test
    void anOpponentsCompletedPassIsCreditedToHisInputsAndActionInTheLearnersTable() {
        Variant v = Variant.parse("proposed+observe");
        LearningTeam team = new LearningTeam(v, TeamSheet.defaultHome(), 1);
        Policy[] all = new Policy[Match.PLAYERS];
        Simulation sim = ruleMatch(all);
        Observation o = Observation.attach(team, Side.AWAY, sim);
        RewardTracker t = o.tracker();
        int away5 = Match.TEAM_SIZE + 5;   // a midfielder
        int away9 = Match.TEAM_SIZE + 9;
        assertEquals(Role.MID, sim.match().player(away5).role);
        // Away 5 takes the ball, decides (his own inputs) to pass, and the pass reaches away 9.
        t.onEvent(new MatchEvent(1.0, EventType.CONTROL, Side.AWAY, away5, -1, 0, true));
        Decision d = new Decision(new SplittableRandom(1));
        long inputs = 0b100L;
        d.inputs = inputs;
        d.time = 1.2;
        int pass = Action.SHORT_PASS.id();
        t.onDecision(sim.match().player(away5), d, pass, all[away5]);
        t.onEvent(new MatchEvent(1.3, EventType.PASS, Side.AWAY, away5, -1, pass, true));
        Decision d2 = new Decision(new SplittableRandom(2));
        d2.inputs = 0b1000L;
        d2.time = 1.5;
        t.onDecision(sim.match().player(away5), d2, Action.CHASE_BALL.id(), all[away5]);
        t.onEvent(new MatchEvent(1.8, EventType.CONTROL, Side.AWAY, away9, -1, 0, true));
        t.onEvent(new MatchEvent(1.8, EventType.PASS_COMPLETED, Side.AWAY, away5, away9, pass, true));
        // Figure 5-1: a midfielder's completed pass is worth 90, credited to the decision that kicked
        // (not the chase after it), into the home learner in the same slot, a midfielder too.
        Learner into = team.learner(5);
        assertEquals(Role.MID, into.role);
        assertEquals(90.0, into.table().q(inputs, pass));
        assertEquals(1, into.table().visits(inputs, pass));
        assertEquals(0, into.table().visits(0b1000L, Action.CHASE_BALL.id()));
        for (Learner l : team.learners()) {
            if (l != into) {
                assertEquals(0, l.table().size(), "only his role's learner in his slot");
            }
        }
        assertEquals(null, into.taught, "no teacher counts without the switch");
    }

    @Test
    void withTeacherEachObservedDecisionIsCountedForTheRole() {
        LearningTeam team = new LearningTeam(Variant.parse("proposed+observe+evidence+teacher"), TeamSheet.defaultHome(), 1);
        Policy[] all = new Policy[Match.PLAYERS];
        Simulation sim = ruleMatch(all);
        RewardTracker t = Observation.attach(team, Side.AWAY, sim).tracker();
        int away5 = Match.TEAM_SIZE + 5;
        Decision d = new Decision(new SplittableRandom(1));
        d.inputs = 0b100L;
        d.time = 1.2;
        t.onDecision(sim.match().player(away5), d, Action.DRIBBLE.id(), all[away5]);
        t.onDecision(sim.match().player(away5), d, Action.DRIBBLE.id(), all[away5]);
        // Counted at once, rewarded or not, and shared by the role's learners (transfer).
        assertEquals(2, team.learner(5).taught.visits(0b100L, Action.DRIBBLE.id()));
        assertTrue(team.learner(6).taught == team.learner(5).taught);
        assertTrue(team.learner(1).taught != team.learner(5).taught);
        assertEquals(0, team.learner(5).table().size());
    }

    @Test
    void aTrainingMatchWithObservationLearnsMoreThanWithout() {
        LearningTeam plain = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 3);
        LearningTeam observing = new LearningTeam(Variant.parse("proposed+observe"), TeamSheet.defaultHome(), 3);
        TrainingRun.trainOne(plain, TeamSheet.defaultAway(), 9, 2.0);
        TrainingRun.trainOne(observing, TeamSheet.defaultAway(), 9, 2.0);
        assertTrue(observing.knowledge() > plain.knowledge(), observing.knowledge() + " vs " + plain.knowledge());
    }
}
