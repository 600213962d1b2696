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
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/**
 * The match loop: steps the match, asks each player's policy at his decision times (perceive,
 * encode, choose a legal action, start it), steps the behaviours every tick, and feeds listeners.
 */
public final class Simulation {
    private final Match match;
    private final Memory[] memories = new Memory[Match.PLAYERS];
    private final Decision[] decisions = new Decision[Match.PLAYERS];
    private final Policy[] policies;
    private final boolean[] readsInputs = new boolean[Match.PLAYERS];
    private final boolean[] hadBall = new boolean[Match.PLAYERS];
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
        for (int i = 0; i < Match.PLAYERS; i++) {
            memories[i] = new Memory();
            decisions[i] = new Decision(seeds.policy(i));
            readsInputs[i] = policies[i].readsInputs();
        }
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
     * measuring what a decision costs in play; {@link #decisionNanos} adds the times up.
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

    /** One time step: decisions due now, behaviours, then the world. */
    public void tick() {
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
        for (int i = 0; i < Match.PLAYERS; i++) {
            executor.tick(match.player(i));
        }
        match.step();
        for (int i = 0; i < tickListeners.size(); i++) {
            tickListeners.get(i).afterTick(this);
        }
    }

    private void decide(Player p, boolean has, double now) {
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
        int a = policies[i].choose(d);
        if (!Action.inMask(d.legalMask, a)) {
            throw new IllegalStateException("policy " + policies[i].name() + " chose illegal action " + a);
        }
        hadBall[i] = has;
        p.nextDecision = now + p.decisionInterval;
        decisionCount++;
        for (int k = 0; k < decisionListeners.size(); k++) {
            decisionListeners.get(k).onDecision(p, d, a, policies[i]);
        }
        executor.start(p, a);
    }
}
