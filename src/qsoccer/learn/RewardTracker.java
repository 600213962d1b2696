package qsoccer.learn;

import qsoccer.match.Formation;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.MatchListener;
import qsoccer.match.Player;
import qsoccer.match.Role;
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
 * reward propagated back along the learner's chain of decisions. The same ears serve any
 * {@link Receiver} of the rewards (a {@code serve} client's players are told their sums).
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

    /**
     * Where the rewards of the tracked players go: a learning team's experience, or the sums a
     * client of {@code serve} is told. Players are named by their sheet slot (0-10).
     */
    public interface Receiver {
        /** The player in {@code slot} decided (inputs and action in {@code d} and {@code action}). */
        void decided(int slot, Decision d, int action);

        /** His newest decision earned {@code reward}. */
        void reward(int slot, double reward);

        /**
         * The decision {@code back} decisions before his newest earned {@code reward} (the outcome
         * of a kick, credited to the decision that kicked).
         */
        void rewardEarlier(int slot, int back, double reward);
    }

    private final Side side;
    private final RewardScheme scheme;
    private final Receiver receiver;
    private final Match match;
    // The tracked players' roles by slot; null for a player not tracked.
    private final Role[] roles = new Role[Match.TEAM_SIZE];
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
        this(side, sim, RewardScheme.of(team.variant()), learnerRoles(team), learnersOf(team, gamma));
    }

    /**
     * Tracks the players of {@code side} whose slots are set in {@code tracked} (outfielders:
     * a keeper earns nothing), valuing their reward events by {@code scheme} and handing the
     * rewards to {@code receiver}.
     */
    public RewardTracker(Side side, Simulation sim, RewardScheme scheme, boolean[] tracked, Receiver receiver) {
        this(side, sim, scheme, rolesOf(sim, side, tracked), receiver);
    }

    private RewardTracker(Side side, Simulation sim, RewardScheme scheme, Role[] roles, Receiver receiver) {
        this.side = side;
        this.scheme = scheme;
        this.receiver = receiver;
        this.match = sim.match();
        System.arraycopy(roles, 0, this.roles, 0, Match.TEAM_SIZE);
        sim.addDecisionListener(this);
        sim.addMatchListener(this);
        sim.addTickListener(this);
    }

    private static Role[] rolesOf(Simulation sim, Side side, boolean[] tracked) {
        Role[] r = new Role[Match.TEAM_SIZE];
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            r[k] = tracked[k] ? sim.match().player(Match.first(side) + k).role : null;
        }
        return r;
    }

    private static Role[] learnerRoles(LearningTeam team) {
        Role[] r = new Role[Match.TEAM_SIZE];
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            Learner l = team.learner(k);
            r[k] = l == null ? null : l.role;
        }
        return r;
    }

    /** The learners' decision chains as the receiver: decisions logged, rewards propagated back with {@code gamma}. */
    private static Receiver learnersOf(LearningTeam team, double gamma) {
        return new Receiver() {
            @Override
            public void decided(int slot, Decision d, int action) {
                team.learner(slot).log.record(d.inputs, action, d.time);
            }

            @Override
            public void reward(int slot, double reward) {
                Learner l = team.learner(slot);
                l.log.reward(reward, l.table, gamma);
            }

            @Override
            public void rewardEarlier(int slot, int back, double reward) {
                Learner l = team.learner(slot);
                l.log.rewardEarlier(back, reward, l.table, gamma);
            }
        };
    }

    /** Reward events that reached a learner. */
    public long rewardsGiven() {
        return rewardsGiven;
    }

    /** The tracked slot of a player, or -1 for one not tracked (or none). */
    private int slotOf(int playerIndex) {
        if (playerIndex < 0) {
            return -1;
        }
        Player p = match.player(playerIndex);
        return p.side == side && roles[p.slot] != null ? p.slot : -1;
    }

    @Override
    public void onDecision(Player p, Decision d, int action, Policy policy) {
        int slot = slotOf(p.index);
        if (slot >= 0) {
            receiver.decided(slot, d, action);
            if (kickPending[slot]) {
                sinceKick[slot]++;
            }
        }
    }

    /** A reward for what the learner is doing now: his newest decision earned it. */
    private void give(int slot, boolean teamHasBall, RewardEvent e) {
        double r = scheme.reward(roles[slot], teamHasBall, e);
        if (!Double.isNaN(r)) {
            receiver.reward(slot, r);
            rewardsGiven++;
            // The whole chain is rewarded: a pending kick's decision went with it.
            kickPending[slot] = false;
        }
    }

    /**
     * A reward for the outcome of the learner's last kick (a pass taken or lost, a goal from his
     * shot): the decision that kicked earned it, even if he has decided again since.
     */
    private void giveForKick(int slot, boolean teamHasBall, RewardEvent e) {
        if (!kickPending[slot]) {
            give(slot, teamHasBall, e);
            return;
        }
        double r = scheme.reward(roles[slot], teamHasBall, e);
        if (!Double.isNaN(r)) {
            receiver.rewardEarlier(slot, sinceKick[slot], r);
            rewardsGiven++;
        }
        kickPending[slot] = false;
    }

    private void giveAll(boolean teamHasBall, RewardEvent e) {
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            if (roles[k] != null) {
                give(k, teamHasBall, e);
            }
        }
    }

    @Override
    public void onEvent(MatchEvent e) {
        switch (e.type()) {
            case PASS, SHOT -> {
                int kicker = slotOf(e.player());
                if (kicker >= 0) {
                    kickPending[kicker] = true;
                    sinceKick[kicker] = 0;
                }
            }
            case CONTROL -> {
                int prev = lastController;
                lastController = e.player();
                int taker = slotOf(e.player());
                if (taker >= 0 && prev != e.player()) {
                    // The ball is his again: no earlier kick of his is waiting for an outcome.
                    kickPending[taker] = false;
                }
                if (prev < 0 || prev == e.player()) {
                    return;
                }
                Side prevSide = match.player(prev).side;
                if (prevSide == e.side()) {
                    return;
                }
                // The ball changed sides: the last holder lost it, the new one won it.
                int lost = slotOf(prev);
                if (lost >= 0) {
                    giveForKick(lost, true, RewardEvent.LOST_BALL);
                }
                int won = slotOf(e.player());
                if (won >= 0) {
                    give(won, false, RewardEvent.WON_BALL);
                }
            }
            case PASS_COMPLETED -> {
                int passer = slotOf(e.player());
                if (passer >= 0) {
                    Player receiver = match.player(e.other());
                    boolean box = Zones.inOpponentPenaltyArea(receiver.ownX(), receiver.ownY());
                    // One reward for the pass: into the box is worth more to an attacker, a
                    // completed pass more to a midfielder; the kicking decision takes the larger.
                    RewardEvent best = RewardEvent.PASS_COMPLETED;
                    if (box && scheme.reward(roles[passer], true, RewardEvent.BALL_INTO_BOX)
                            > scheme.reward(roles[passer], true, RewardEvent.PASS_COMPLETED)) {
                        best = RewardEvent.BALL_INTO_BOX;
                    }
                    giveForKick(passer, true, best);
                }
            }
            case GOAL -> {
                int scorer = slotOf(e.player());
                if (scorer >= 0) {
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
            if (roles[k] == null) {
                continue;
            }
            Player p = match.player(first + k);
            double ox = p.ownX();
            double oy = p.ownY();
            boolean box = controller == p.index && Zones.inOpponentPenaltyArea(ox, oy);
            if (box && !inBox[k]) {
                give(k, true, RewardEvent.BALL_INTO_BOX);
            }
            inBox[k] = box;
            double dx = ox - f.homeX(k, bx, by);
            double dy = oy - f.homeY(k, bx, by);
            double d2 = dx * dx + dy * dy;
            if (!inZone[k] && d2 <= ZONE_ENTER * ZONE_ENTER) {
                inZone[k] = true;
                if (!teamHasBall) {
                    give(k, false, RewardEvent.RIGHT_ZONE);
                }
            } else if (inZone[k] && d2 > ZONE_LEAVE * ZONE_LEAVE) {
                inZone[k] = false;
            }
        }
    }
}
