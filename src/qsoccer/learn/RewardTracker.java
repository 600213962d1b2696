package qsoccer.learn;

import java.util.List;

import qsoccer.match.Formation;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.MatchListener;
import qsoccer.match.Player;
import qsoccer.match.Side;
import qsoccer.perception.Zones;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.sim.DecisionListener;
import qsoccer.sim.Simulation;
import qsoccer.sim.TickListener;

/**
 * The training loop's ears on a match: logs each learner's decisions, recognises the reward
 * events of the match (from its event stream and, for the ball carried into the box and the right
 * zone, from the positions each step), asks the reward scheme what they are worth, and has the
 * reward propagated back along the learner's chain of decisions.
 *
 * <p>The ball is won and lost when it is taken under control: "the agent can get the ball" (thesis
 * Figure 5-1) is read as getting it, not touching it. A first-time kick of the opponents' ball (a
 * volleyed clearance) wins nothing by itself; whoever then takes the ball wins it from the side
 * that last had it. Counting first-time kicks as touches too was built and measured: the same
 * decision was then often paid for winning and at once for losing the ball (a clearance straight
 * back to the opponents), and the default experiment's {@code proposed} team did worse (see the
 * README's "The thesis's claim in a run").
 */
public final class RewardTracker implements DecisionListener, MatchListener, TickListener {
    /** A learner is in his zone within this distance of his formation position ... */
    public static final double ZONE_ENTER = 8.0;
    /** ... and leaves it beyond this one (hysteresis, so a player on the edge is not paid twice). */
    public static final double ZONE_LEAVE = 12.0;

    private final LearningTeam team;
    private final Side side;
    private final RewardScheme scheme;
    private final double gamma;
    private final Match match;
    private final boolean[] inBox = new boolean[Match.TEAM_SIZE];
    private final boolean[] inZone = new boolean[Match.TEAM_SIZE];
    // A learner's last kick (pass or shot) whose outcome is still to come, and how many decisions
    // he has made since: its outcome is credited to the kicking decision, not to the later ones.
    private final boolean[] kickPending = new boolean[Match.TEAM_SIZE];
    private final int[] sinceKick = new int[Match.TEAM_SIZE];
    private int lastController = -1;
    private long rewardsGiven;

    /** Tracks the learners of {@code team}, playing on {@code side} of {@code sim}. */
    public RewardTracker(LearningTeam team, Side side, Simulation sim) {
        this(team, side, sim, LearningTeam.GAMMA);
    }

    /**
     * The same with another discount along the chains, for measurements: with 0 each reward
     * stays with the decision that earned it and the table holds plain average rewards.
     */
    RewardTracker(LearningTeam team, Side side, Simulation sim, double gamma) {
        this.gamma = gamma;
        this.team = team;
        this.side = side;
        this.scheme = RewardScheme.of(team.variant());
        this.match = sim.match();
        sim.addDecisionListener(this);
        sim.addMatchListener(this);
        sim.addTickListener(this);
    }

    /** Reward events that reached a learner. */
    public long rewardsGiven() {
        return rewardsGiven;
    }

    private Learner learnerOf(int playerIndex) {
        if (playerIndex < 0) {
            return null;
        }
        Player p = match.player(playerIndex);
        return p.side == side ? team.learner(p.slot) : null;
    }

    @Override
    public void onDecision(Player p, Decision d, int action, Policy policy) {
        Learner l = learnerOf(p.index);
        if (l != null) {
            l.log.record(d.inputs, action, d.time);
            if (kickPending[l.slot]) {
                sinceKick[l.slot]++;
            }
        }
    }

    /** A reward for what the learner is doing now: his newest decision earned it. */
    private void give(Learner l, boolean teamHasBall, RewardEvent e) {
        double r = scheme.reward(l.role, teamHasBall, e);
        if (!Double.isNaN(r)) {
            l.log.reward(r, l.table, gamma);
            rewardsGiven++;
            // The whole chain is rewarded: a pending kick's decision went with it.
            kickPending[l.slot] = false;
        }
    }

    /**
     * A reward for the outcome of the learner's last kick (a pass taken or lost, a goal from his
     * shot): the decision that kicked earned it, even if he has decided again since.
     */
    private void giveForKick(Learner l, boolean teamHasBall, RewardEvent e) {
        if (!kickPending[l.slot]) {
            give(l, teamHasBall, e);
            return;
        }
        double r = scheme.reward(l.role, teamHasBall, e);
        if (!Double.isNaN(r)) {
            l.log.rewardEarlier(sinceKick[l.slot], r, l.table, gamma);
            rewardsGiven++;
        }
        kickPending[l.slot] = false;
    }

    private void giveAll(boolean teamHasBall, RewardEvent e) {
        List<Learner> ls = team.learners();
        // Indexed, not for-each: no iterator on every goal.
        for (int i = 0; i < ls.size(); i++) {
            give(ls.get(i), teamHasBall, e);
        }
    }

    @Override
    public void onEvent(MatchEvent e) {
        switch (e.type()) {
            case PASS, SHOT -> {
                Learner kicker = learnerOf(e.player());
                if (kicker != null) {
                    kickPending[kicker.slot] = true;
                    sinceKick[kicker.slot] = 0;
                }
            }
            case CONTROL -> {
                int prev = lastController;
                lastController = e.player();
                Learner taker = learnerOf(e.player());
                if (taker != null && prev != e.player()) {
                    // The ball is his again: no earlier kick of his is waiting for an outcome.
                    kickPending[taker.slot] = false;
                }
                if (prev < 0 || prev == e.player()) {
                    return;
                }
                Side prevSide = match.player(prev).side;
                if (prevSide == e.side()) {
                    return;
                }
                // The ball changed sides: the last holder lost it, the new one won it.
                Learner lost = learnerOf(prev);
                if (lost != null) {
                    giveForKick(lost, true, RewardEvent.LOST_BALL);
                }
                Learner won = learnerOf(e.player());
                if (won != null) {
                    give(won, false, RewardEvent.WON_BALL);
                }
            }
            case PASS_COMPLETED -> {
                Learner passer = learnerOf(e.player());
                if (passer != null) {
                    Player receiver = match.player(e.other());
                    boolean box = Zones.inOpponentPenaltyArea(receiver.ownX(), receiver.ownY());
                    // One reward for the pass: into the box is worth more to an attacker, a
                    // completed pass more to a midfielder; the kicking decision takes the larger.
                    RewardEvent best = RewardEvent.PASS_COMPLETED;
                    if (box && scheme.reward(passer.role, true, RewardEvent.BALL_INTO_BOX)
                            > scheme.reward(passer.role, true, RewardEvent.PASS_COMPLETED)) {
                        best = RewardEvent.BALL_INTO_BOX;
                    }
                    giveForKick(passer, true, best);
                }
            }
            case GOAL -> {
                Learner scorer = learnerOf(e.player());
                if (scorer != null) {
                    giveForKick(scorer, true, e.side() == side ? RewardEvent.SCORE : RewardEvent.OWN_GOAL);
                }
                giveAll(e.side() == side, e.side() == side ? RewardEvent.TEAM_SCORED : RewardEvent.TEAM_CONCEDED);
                lastController = -1;
            }
            case KICK_OFF -> lastController = -1;
            case FULL_TIME -> {
                if (match.goals(side) > match.goals(side.opponent())) {
                    giveAll(true, RewardEvent.TEAM_WIN);
                }
            }
            default -> {
            }
        }
    }

    @Override
    public void afterTick(Simulation sim) {
        int first = Match.first(side);
        int controller = match.controller();
        boolean teamHasBall = match.lastControl() == side;
        Formation f = match.formation(side);
        int sign = side.attackSign();
        double bx = sign * match.ball().x;
        double by = sign * match.ball().y;
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            Learner l = team.learner(k);
            if (l == null) {
                continue;
            }
            Player p = match.player(first + k);
            double ox = p.ownX();
            double oy = p.ownY();
            boolean box = controller == p.index && Zones.inOpponentPenaltyArea(ox, oy);
            if (box && !inBox[k]) {
                give(l, true, RewardEvent.BALL_INTO_BOX);
            }
            inBox[k] = box;
            double dx = ox - f.homeX(k, bx, by);
            double dy = oy - f.homeY(k, bx, by);
            double d2 = dx * dx + dy * dy;
            if (!inZone[k] && d2 <= ZONE_ENTER * ZONE_ENTER) {
                inZone[k] = true;
                if (!teamHasBall) {
                    give(l, false, RewardEvent.RIGHT_ZONE);
                }
            } else if (inZone[k] && d2 > ZONE_LEAVE * ZONE_LEAVE) {
                inZone[k] = false;
            }
        }
    }
}
