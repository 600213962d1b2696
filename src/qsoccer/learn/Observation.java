package qsoccer.learn;

import qsoccer.knowledge.ExperienceLog;
import qsoccer.knowledge.QTable;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.match.Side;
import qsoccer.policy.Decision;
import qsoccer.sim.Simulation;

/**
 * Switch {@code observe} (qsoccer's, not the thesis's): the learners also learn from the
 * opponents' decisions. Each opposing outfielder's decisions, with his own 35 inputs as he
 * perceived them and the action he chose, are valued by the learning team's reward scheme from
 * his side's point of view (his pass completed is a completed pass, his goal a goal) along his own
 * chain of decisions, and go into the table of a learner of his role ({@link LearningTeam#observerOf}),
 * and so, with transfer, into the role's data. Against the rule team this is a teacher whose
 * every decision is experience, valued by what it earned.
 */
final class Observation implements RewardTracker.Receiver {
    private final Learner[] into = new Learner[Match.TEAM_SIZE];
    private final ExperienceLog[] logs = new ExperienceLog[Match.TEAM_SIZE];
    private final double gamma;
    private RewardTracker tracker;

    private Observation(LearningTeam team, Side observed, Simulation sim, double gamma) {
        this.gamma = gamma;
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            Player p = sim.match().player(Match.first(observed) + k);
            if (p.role != Role.GK) {
                into[k] = team.observerOf(k, p.role);
                if (into[k] != null) {
                    logs[k] = new ExperienceLog();
                    logs[k].valueRule(into[k].choice);
                }
            }
        }
    }

    /** Observes the outfielders of {@code observed} in {@code sim} for {@code team}; returns the tracker. */
    static Observation attach(LearningTeam team, Side observed, Simulation sim) {
        Observation o = new Observation(team, observed, sim, LearningTeam.GAMMA);
        boolean[] tracked = new boolean[Match.TEAM_SIZE];
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            tracked[k] = o.into[k] != null;
        }
        o.tracker = new RewardTracker(observed, sim, RewardScheme.of(team.variant()), tracked, o);
        return o;
    }

    /** The tracker valuing the observed decisions. */
    RewardTracker tracker() {
        return tracker;
    }

    /** The table an observed slot's decisions go into, or null for one not observed. */
    QTable table(int slot) {
        return into[slot] == null ? null : into[slot].table;
    }

    @Override
    public void decided(int slot, Decision d, int action) {
        logs[slot].record(d.inputs, action, d.time);
        QTable taught = into[slot].taught;
        if (taught != null) {
            // Switch teacher: what he chose here is a vote for the state's incumbent.
            taught.update(d.inputs, action, 0);
        }
    }

    @Override
    public void reward(int slot, double reward) {
        logs[slot].reward(reward, into[slot].table, gamma);
    }

    @Override
    public void rewardEarlier(int slot, int back, double reward) {
        logs[slot].rewardEarlier(back, reward, into[slot].table, gamma);
    }
}
