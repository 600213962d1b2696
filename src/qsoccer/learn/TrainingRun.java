package qsoccer.learn;

import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.ExplorePolicy;
import qsoccer.policy.Policy;
import qsoccer.policy.Lineups;
import qsoccer.sim.Simulation;

/** Plays a learning team's training matches against an opponent (the rule-based team by default), one after another. */
public final class TrainingRun {
    private TrainingRun() {}

    /** What one training match did. */
    public record MatchReport(int goalsFor, int goalsAgainst, long decisions, long rewards, long simNanos,
                              long learnNanos) {
    }

    /** One training match against the full rule team: {@link #trainOne(LearningTeam, TeamSheet, Policy[], long, double)}. */
    public static MatchReport trainOne(LearningTeam team, TeamSheet opponentSheet, long seed, double minutes) {
        return trainOne(team, opponentSheet, Lineups.side("rule", opponentSheet), seed, minutes);
    }

    /**
     * One training match: the team (home, exploring) against the opponent (away: its 11 policies
     * in sheet order) on {@code seed}, learning as it plays, then the between-match work
     * (transfer, filter, networks; overlapped, the retraining goes on while the next training
     * match is played: {@link LearningTeam#afterMatch}). With qsoccer's switches, the learners
     * also observe the opponents ({@code observe}) and goals are credited along the possession
     * ({@code credit}).
     */
    public static MatchReport trainOne(LearningTeam team, TeamSheet opponentSheet, Policy[] opponent, long seed,
                                       double minutes) {
        double eps = ExplorePolicy.scheduledEpsilon(team.matchesTrained());
        Policy[] all = new Policy[Match.PLAYERS];
        System.arraycopy(team.playingPolicies(eps, false), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(opponent, 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        Simulation sim = new Simulation(team.sheet(), opponentSheet, minutes, seed, all);
        RewardTracker tracker = new RewardTracker(team, Side.HOME, sim);
        Variant v = team.variant();
        Observation observed = v.observe() ? Observation.attach(team, Side.AWAY, sim) : null;
        if (v.credit()) {
            new GoalCredit(Side.HOME, sim, slot -> team.learner(slot) == null ? null : team.learner(slot).table);
            if (observed != null) {
                new GoalCredit(Side.AWAY, sim, observed::table);
            }
        }
        team.tablesChanging();
        long t0 = System.nanoTime();
        sim.run();
        long t1 = System.nanoTime();
        team.afterMatch();
        long t2 = System.nanoTime();
        return new MatchReport(sim.match().goals(Side.HOME), sim.match().goals(Side.AWAY), sim.decisionCount(),
                tracker.rewardsGiven(), t1 - t0, t2 - t1);
    }
}
