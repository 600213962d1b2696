package qsoccer.sim;

import java.util.ArrayList;
import java.util.List;

import qsoccer.action.Action;
import qsoccer.action.ActionContext;
import qsoccer.action.ActionExecutor;
import qsoccer.match.Match;
import qsoccer.match.MatchListener;
import qsoccer.match.Player;
import qsoccer.match.TeamSheet;
import qsoccer.perception.Encoder;
import qsoccer.perception.Memory;
import qsoccer.perception.Sensors;
import qsoccer.policy.ClientPolicy;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/**
 * The match loop: steps the match, asks each player's policy at his decision times (perceive,
 * encode, choose a legal action, start it), steps the behaviours every tick, and feeds listeners.
 *
 * <p>Players whose policy is a {@link ClientPolicy} are decided for from outside, step by step:
 * {@link #playToClientDecision} plays until one or more of them must decide and stops inside
 * that tick, after everyone due has perceived and before anyone due has chosen; the caller gives
 * their actions with {@link #decide(int, int)}, and the next call finishes the tick and plays on.
 * A player's perception reads only the world and the perception stream, and starting an action
 * changes only the player's own action state, so perceiving all who are due before choosing
 * for any of them plays exactly as {@link #tick} does, which perceives and chooses player by player.
 */
public final class Simulation {
    private final Match match;
    private final Memory[] memories = new Memory[Match.PLAYERS];
    private final Decision[] decisions = new Decision[Match.PLAYERS];
    private final Policy[] policies;
    private final boolean[] readsInputs = new boolean[Match.PLAYERS];
    private final boolean[] hadBall = new boolean[Match.PLAYERS];
    // Stepping for clients: who is decided from outside, who is due in the tick under way (and
    // whether he has the ball), and the actions given for those of the clients.
    private final boolean[] client = new boolean[Match.PLAYERS];
    private final boolean[] due = new boolean[Match.PLAYERS];
    private final boolean[] dueHas = new boolean[Match.PLAYERS];
    private final int[] given = new int[Match.PLAYERS];
    private final boolean hasClients;
    private boolean waiting;
    private final ActionExecutor executor;
    private final MatchSeeds seeds;
    private final List<DecisionListener> decisionListeners = new ArrayList<>();
    private final List<TickListener> tickListeners = new ArrayList<>();
    private long decisionCount;
    // Off unless measuring: two clock reads per decision are a few per cent of one.
    private boolean timeDecisions;
    private long decisionNanos;

    /**
     * @param home     home team sheet
     * @param away     away team sheet
     * @param minutes  simulated minutes
     * @param seed     the match's one seed
     * @param policies 22 policies, indexed like the match's players (0-10 home, 11-21 away)
     */
    public Simulation(TeamSheet home, TeamSheet away, double minutes, long seed, Policy[] policies) {
        if (policies.length != Match.PLAYERS) {
            throw new IllegalArgumentException("need 22 policies");
        }
        this.seeds = new MatchSeeds(seed);
        this.match = new Match(home, away, minutes, seeds.engine());
        this.policies = policies.clone();
        boolean any = false;
        for (int i = 0; i < Match.PLAYERS; i++) {
            memories[i] = new Memory();
            decisions[i] = new Decision(seeds.policy(i));
            readsInputs[i] = policies[i].readsInputs();
            client[i] = policies[i] instanceof ClientPolicy;
            any |= client[i];
        }
        this.hasClients = any;
        this.executor = new ActionExecutor(new ActionContext(match, memories, seeds.execution()));
    }

    /** The match being played. */
    public Match match() {
        return match;
    }

    /** Player i's memory. */
    public Memory memory(int i) {
        return memories[i];
    }

    /**
     * Player i's last decision (inputs, legal actions, scores). Its inputs are 0 when his policy
     * does not read them and no decision listener is attached.
     */
    public Decision lastDecision(int i) {
        return decisions[i];
    }

    /** Player i's policy. */
    public Policy policy(int i) {
        return policies[i];
    }

    /** Decisions made so far. */
    public long decisionCount() {
        return decisionCount;
    }

    /** Adds a receiver of the event stream. */
    public void addMatchListener(MatchListener l) {
        match.addListener(l);
    }

    /** Adds a receiver of every decision. */
    public void addDecisionListener(DecisionListener l) {
        decisionListeners.add(l);
    }

    /**
     * Clocks every decision from now on (perceive, encode, choose, start the action), for
     * measuring what a decision costs in play; {@link #decisionNanos} adds the times up. Only
     * the decisions of {@link #tick} are clocked (a stepped match's are not).
     */
    public void timeDecisions() {
        timeDecisions = true;
    }

    /** The clock time of the decisions made since {@link #timeDecisions}, clock reads included. */
    public long decisionNanos() {
        return decisionNanos;
    }

    /** Adds a receiver called after every step. */
    public void addTickListener(TickListener l) {
        tickListeners.add(l);
    }

    /** Plays the match to the final whistle. */
    public void run() {
        while (!match.isOver()) {
            tick();
        }
    }

    /** One time step: decisions due now, behaviours, then the world. Not for a match with clients' players. */
    public void tick() {
        if (hasClients) {
            throw new IllegalStateException("a match with clients' players is played by playToClientDecision");
        }
        double now = match.time();
        int controller = match.controller();
        for (int i = 0; i < Match.PLAYERS; i++) {
            Player p = match.player(i);
            boolean has = controller == i;
            // Gaining or losing the ball makes the running action's legality moot: decide at once.
            if (now >= p.nextDecision - 1e-9 || has != hadBall[i]) {
                if (timeDecisions) {
                    long t0 = System.nanoTime();
                    decide(p, has, now);
                    decisionNanos += System.nanoTime() - t0;
                } else {
                    decide(p, has, now);
                }
            }
        }
        advance();
    }

    /** The rest of a tick once the decisions due are made: behaviours, the world, the listeners. */
    private void advance() {
        for (int i = 0; i < Match.PLAYERS; i++) {
            executor.tick(match.player(i));
        }
        match.step();
        for (int i = 0; i < tickListeners.size(); i++) {
            tickListeners.get(i).afterTick(this);
        }
    }

    /**
     * Plays until one or more clients' players must decide, or to the final whistle. Stopped,
     * {@link #mustDecide} says who must, {@link #lastDecision} what each perceived (his inputs
     * and legal actions); give each his action with {@link #decide(int, int)} before calling
     * again.
     *
     * @return true when clients' players must decide, false once the match is over
     * @throws IllegalStateException if a player who must decide has no action yet
     */
    public boolean playToClientDecision() {
        if (waiting) {
            for (int i = 0; i < Match.PLAYERS; i++) {
                if (due[i] && client[i] && given[i] == 0) {
                    throw new IllegalStateException("player " + i + " must decide first");
                }
            }
            finishTick();
        }
        while (!match.isOver()) {
            if (beginTick()) {
                waiting = true;
                return true;
            }
            finishTick();
        }
        return false;
    }

    /** Whether player i must decide now, in a stop of {@link #playToClientDecision}. */
    public boolean mustDecide(int i) {
        return waiting && due[i] && client[i];
    }

    /**
     * Gives the action of a client's player who must decide now.
     *
     * @throws IllegalArgumentException if he need not decide now or the action is not legal for him
     */
    public void decide(int i, int action) {
        if (!mustDecide(i)) {
            throw new IllegalArgumentException("player " + i + " need not decide now");
        }
        if (action < 1 || action > Action.COUNT || !Action.inMask(decisions[i].legalMask, action)) {
            throw new IllegalArgumentException("action " + action + " is not legal for player " + i + " now");
        }
        given[i] = action;
    }

    /** The first half of a stepped tick: who is due, and each of them perceives. Whether a client's player is due. */
    private boolean beginTick() {
        double now = match.time();
        int controller = match.controller();
        boolean clientDue = false;
        for (int i = 0; i < Match.PLAYERS; i++) {
            Player p = match.player(i);
            boolean has = controller == i;
            boolean d = now >= p.nextDecision - 1e-9 || has != hadBall[i];
            due[i] = d;
            if (d) {
                dueHas[i] = has;
                given[i] = 0;
                sense(p, has, now);
                clientDue |= client[i];
            }
        }
        return clientDue;
    }

    /** The second half: the players due choose (clients' players as given) and start, then the world steps. */
    private void finishTick() {
        waiting = false;
        for (int i = 0; i < Match.PLAYERS; i++) {
            if (due[i]) {
                due[i] = false;
                act(match.player(i), dueHas[i], client[i] ? given[i] : policies[i].choose(decisions[i]));
            }
        }
        advance();
    }

    private void decide(Player p, boolean has, double now) {
        sense(p, has, now);
        act(p, has, policies[p.index].choose(decisions[p.index]));
    }

    /** Perceives and encodes for player p's decision now, into his {@link Decision}. */
    private void sense(Player p, boolean has, double now) {
        int i = p.index;
        // The heading's cosine and sine once, for the senses and the encoder.
        double hx = p.cosHeading();
        double hy = p.sinHeading();
        Sensors.perceive(match, i, memories[i], seeds.perception(), hx, hy);
        Decision d = decisions[i];
        // The encoder only reads the world and the memory, so skipping it changes nothing else.
        d.inputs = readsInputs[i] || !decisionListeners.isEmpty() ? Encoder.encode(match, i, memories[i], hx, hy) : 0L;
        d.legalMask = Action.legalMask(has);
        d.role = p.role;
        d.player = i;
        d.time = now;
    }

    /** Starts action a of player p's decision (sensed by {@link #sense}). */
    private void act(Player p, boolean has, int a) {
        int i = p.index;
        Decision d = decisions[i];
        if (!Action.inMask(d.legalMask, a)) {
            throw new IllegalStateException("policy " + policies[i].name() + " chose illegal action " + a);
        }
        hadBall[i] = has;
        p.nextDecision = d.time + p.decisionInterval;
        decisionCount++;
        for (int k = 0; k < decisionListeners.size(); k++) {
            decisionListeners.get(k).onDecision(p, d, a, policies[i]);
        }
        executor.start(p, a);
    }
}
