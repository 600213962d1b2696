package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.Simulation;

/** The ball is won by taking it under control from the opponents; a first-time touch of theirs wins nothing yet. */
class RewardTrackerTest {
    private static final long INPUTS = 0b101L;

    /** A home learner (slot) who has just decided, and the away side last on the ball. */
    private static RewardTracker tracker(LearningTeam team, int slot, int action) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        Policy[] all = new Policy[Match.PLAYERS];
        System.arraycopy(Lineups.side("rule", home), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(Lineups.side("rule", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        Simulation sim = new Simulation(home, away, 10, 1, all);
        RewardTracker t = new RewardTracker(team, Side.HOME, sim);
        int away9 = Match.TEAM_SIZE + 8;
        t.onEvent(new MatchEvent(1.0, EventType.CONTROL, Side.AWAY, away9, -1, 0, true));
        Player p = sim.match().player(slot);
        Decision d = new Decision(new SplittableRandom(1));
        d.inputs = INPUTS;
        d.time = 1.5;
        t.onDecision(p, d, action, all[slot]);
        return t;
    }

    @Test
    void aFirstTimeKickOfTheOpponentsBallWinsNothingUntilSomeoneTakesIt() {
        LearningTeam team = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 1);
        int slot = 3;
        int action = Action.VOLLEY_SHOOT.id();
        RewardTracker t = tracker(team, slot, action);
        // He volleys the opponents' ball away: a touch, but the ball is not his (see the class
        // comment), so nothing is won yet.
        t.onEvent(new MatchEvent(1.6, EventType.PASS, Side.HOME, slot, -1, action, true));
        assertEquals(0, team.learner(slot).table().size());
        assertEquals(0, t.rewardsGiven());
    }

    @Test
    void takingItUnderControlWinsIt() {
        LearningTeam team = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 1);
        int slot = 3;
        int action = Action.CHASE_BALL.id();
        RewardTracker t = tracker(team, slot, action);
        t.onEvent(new MatchEvent(1.6, EventType.CONTROL, Side.HOME, slot, -1, 0, true));
        assertEquals(100.0, team.learner(slot).table().q(INPUTS, action));
    }

    @Test
    void playingOnATeammatesBallWinsNothing() {
        LearningTeam team = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 1);
        int slot = 3;
        int action = Action.VOLLEY_SHOOT.id();
        RewardTracker t = tracker(team, slot, action);
        t.onEvent(new MatchEvent(1.55, EventType.CONTROL, Side.HOME, 4, -1, 0, true));
        t.onEvent(new MatchEvent(1.6, EventType.PASS, Side.HOME, slot, -1, action, true));
        assertEquals(0, team.learner(slot).table().size(), "no reward yet: his kick waits for its outcome");
    }

    /** The rewards a receiver is handed for the tracked slots, in order, as "slot:back:reward". */
    private static final class Log implements RewardTracker.Receiver {
        final java.util.List<String> rewards = new java.util.ArrayList<>();
        int decisions;

        @Override
        public void decided(int slot, Decision d, int action) {
            decisions++;
        }

        @Override
        public void reward(int slot, double reward) {
            rewards.add(slot + ":0:" + reward);
        }

        @Override
        public void rewardEarlier(int slot, int back, double reward) {
            rewards.add(slot + ":" + back + ":" + reward);
        }
    }

    private static Simulation ruleMatch(long seed) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        Policy[] all = new Policy[Match.PLAYERS];
        System.arraycopy(Lineups.side("rule", home), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(Lineups.side("random", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        return new Simulation(home, away, 3, seed, all);
    }

    @Test
    void aReceiverHearsWhatALearningTeamLearnsFrom() {
        // The same match twice: once for a learning team's chains, once for a receiver of all ten outfielders.
        Simulation a = ruleMatch(6);
        LearningTeam team = new LearningTeam(Variant.DECOMPOSITION, TeamSheet.defaultHome(), 1);
        RewardTracker learning = new RewardTracker(team, Side.HOME, a);
        a.run();
        Simulation b = ruleMatch(6);
        boolean[] outfield = new boolean[Match.TEAM_SIZE];
        for (int k = 1; k < Match.TEAM_SIZE; k++) {
            outfield[k] = true;
        }
        Log log = new Log();
        RewardTracker heard = new RewardTracker(Side.HOME, b, new DecomposedRewards(), outfield, log);
        b.run();
        assertEquals(learning.rewardsGiven(), heard.rewardsGiven());
        assertEquals(learning.rewardsGiven(), log.rewards.size());
        assertTrue(log.rewards.size() > 50, "rewards " + log.rewards.size());
        assertTrue(log.rewards.stream().anyMatch(r -> !r.contains(":0:")), "a kick's outcome goes to the kicking decision");
        // Home's decisions less the keeper's.
        long keeper = b.decisionCount() - log.decisions;
        assertTrue(keeper > 0 && log.decisions > 1000, "decisions " + log.decisions);
        // Only the tracked are rewarded: one tracked player hears only his own.
        Simulation c = ruleMatch(6);
        boolean[] nine = new boolean[Match.TEAM_SIZE];
        nine[9] = true;
        Log one = new Log();
        new RewardTracker(Side.HOME, c, new DecomposedRewards(), nine, one);
        c.run();
        assertTrue(!one.rewards.isEmpty() && one.rewards.stream().allMatch(r -> r.startsWith("9:")), one.rewards.toString());
        assertEquals(log.rewards.stream().filter(r -> r.startsWith("9:")).toList(), one.rewards);
    }
}
