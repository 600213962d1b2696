package qsoccer.learn;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;

import qsoccer.action.Action;
import qsoccer.knowledge.ActionChoice;
import qsoccer.knowledge.QTable;
import qsoccer.knowledge.TrainingSet;
import qsoccer.match.Match;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.nn.Network;
import qsoccer.nn.Trainer;
import qsoccer.nn.Evaluation;
import qsoccer.perception.Inputs;
import qsoccer.policy.ExplorePolicy;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;
import qsoccer.policy.RulePolicy;
import qsoccer.sim.Parallel;
import qsoccer.sim.Seeds;

/**
 * A learning team: ten outfield learners (the keeper plays by the rules) with their experience and
 * networks, and what happens between matches: knowledge transfer, the training-set filter and the
 * network's offline training (thesis 4.2, 5.2, 5.3).
 */
public final class LearningTeam {
    /** Discount of the reward propagated back along a learner's chain of decisions. */
    public static final double GAMMA = 0.9;
    /** Network size (thesis 5.3). */
    public static final int HIDDEN = 35;
    /**
     * Back-propagation steps of each network's retraining after a match, each on an example drawn
     * in proportion to its state's visits, continuing from the previous weights. A fixed number,
     * so that the cost per match stays the same as knowledge grows.
     */
    public static final long RETRAIN_STEPS = 20_000;
    /** The evidence rule's confidence width c (switch {@code evidence}; see {@link ActionChoice#evidence}). */
    public static final double EVIDENCE_C = 60;

    private final Variant variant;
    private final TeamSheet sheet;
    private final long seed;
    private final Learner[] bySlot = new Learner[Match.TEAM_SIZE];
    private final List<Learner> learners = new ArrayList<>();
    /** With transfer: each role's merged data as of the last match (the learners' common start). */
    private final QTable[] roleBase = new QTable[Role.values().length];
    private int matchesTrained;
    private double lastMae = Double.NaN;
    private double lastAgreement = Double.NaN;
    // The networks trained by the last retraining (one per role with transfer) with their sets,
    // kept to measure MAE and agreement when asked.
    private final List<Trained> trained = new ArrayList<>();
    private boolean metricsStale;
    // Where the between-match time went, for the user (not part of the model).
    private long transferNanos;
    private long filterNanos;
    private long networkNanos;
    private long retrainWaitNanos;
    private int retrainThreads = 1;
    private boolean overlap;
    // The retraining started after the last training match, running while the next is played.
    private Retraining retraining;
    // The team's union of data is costly to count over 100,000+ entries and changes only
    // between matches: counted once, then kept until the next match's learning.
    private int countedKnowledge = -1;
    private int countedStates;

    /** A team that knows nothing yet. */
    public LearningTeam(Variant variant, TeamSheet sheet, long seed) {
        this.variant = variant;
        this.sheet = sheet;
        this.seed = seed;
        for (int r = 0; r < roleBase.length; r++) {
            roleBase[r] = new QTable();
        }
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            PlayerSheet ps = sheet.players().get(k);
            if (ps.role() != Role.GK) {
                Learner l = new Learner(k, ps.number(), ps.role());
                bySlot[k] = l;
                learners.add(l);
            }
        }
        QTable[] roleTaught = new QTable[Role.values().length];
        for (Learner l : learners) {
            if (variant.teacher()) {
                if (!variant.transfer()) {
                    l.taught = new QTable();
                } else {
                    if (roleTaught[l.role.ordinal()] == null) {
                        roleTaught[l.role.ordinal()] = new QTable();
                    }
                    l.taught = roleTaught[l.role.ordinal()];
                }
            }
            l.choice = choiceOf(variant, l.taught);
            l.log.valueRule(l.choice);
        }
    }

    public Variant variant() {
        return variant;
    }

    /** How a variant's tables choose a state's action and value it: the thesis's greedy rule, or the evidence rule. */
    private static ActionChoice choiceOf(Variant v, QTable taught) {
        if (!v.evidence()) {
            return ActionChoice.GREEDY;
        }
        return taught == null ? ActionChoice.evidence(EVIDENCE_C) : ActionChoice.evidence(EVIDENCE_C, taught);
    }

    /**
     * The learner whose table an observed opponent's decisions go into (switch {@code observe}):
     * the one in the same sheet slot when he has the same role, else the first of that role;
     * null for a role the team has no learner of (the keeper).
     */
    Learner observerOf(int slot, Role role) {
        Learner same = bySlot[slot];
        if (same != null && same.role == role) {
            return same;
        }
        for (Learner l : learners) {
            if (l.role == role) {
                return l;
            }
        }
        return null;
    }

    public TeamSheet sheet() {
        return sheet;
    }

    public long seed() {
        return seed;
    }

    /** Training matches played so far. */
    public int matchesTrained() {
        return matchesTrained;
    }

    void setMatchesTrained(int n) {
        matchesTrained = n;
    }

    /** The learners in sheet order. */
    public List<Learner> learners() {
        return learners;
    }

    /** The learner in a sheet slot, or null for the keeper. */
    public Learner learner(int slot) {
        return bySlot[slot];
    }

    /**
     * The 11 policies of this team for one match, in sheet order: the rule keeper, and each
     * learner's brain (his network when the variant has one and it is trained, else his table by
     * his choice rule (the thesis's greedy one, or the evidence rule); an untrained network
     * learner acts at random), wrapped in exploration when {@code epsilon} is above 0 (with
     * switch {@code explore}, at {@link ExplorePolicy#WITH_BALL} with the ball and
     * {@link ExplorePolicy#WITHOUT_BALL} without, instead of {@code epsilon}). Each call builds fresh policies (networks are copied), so
     * matches on different threads share nothing mutable except the tables being learned.
     * Learners whose networks hold the same weights (same-role learners with transfer) share one
     * network policy within the match, and so its cache of choices: the same choices, a quarter
     * fewer passes (measured on six matches of the seed-1 model: 64 % of decisions answered from
     * the cache against 52 % with a cache per player). A match runs on one thread, so sharing the
     * network's scratch space is safe. A retraining under way is waited for first.
     */
    public Policy[] policies(double epsilon, boolean explain) {
        finishRetraining();
        return playingPolicies(epsilon, explain);
    }

    /**
     * The policies of {@link #policies} with the networks as they are, without waiting for a
     * retraining under way: those of the retraining before it (the one-match lag of
     * {@link #afterMatch}), for the next training match.
     */
    Policy[] playingPolicies(double epsilon, boolean explain) {
        Policy[] p = new Policy[Match.TEAM_SIZE];
        Policy keeper = new RulePolicy();
        List<NetworkPolicy> brains = new ArrayList<>();
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            Learner l = bySlot[k];
            if (l == null) {
                p[k] = keeper;
                continue;
            }
            Policy brain;
            if (variant.network()) {
                brain = l.network == null ? new RandomPolicy() : sharedBrain(brains, l.network, explain);
            } else {
                brain = new TablePolicy(l.table, l.choice);
            }
            if (epsilon <= 0) {
                p[k] = brain;
            } else if (variant.explore()) {
                p[k] = new ExplorePolicy(brain, ExplorePolicy.WITH_BALL, ExplorePolicy.WITHOUT_BALL);
            } else {
                p[k] = new ExplorePolicy(brain, epsilon);
            }
        }
        return p;
    }

    /** A policy of {@code brains} whose network has the same weights as {@code net}, else a new one. */
    private static NetworkPolicy sharedBrain(List<NetworkPolicy> brains, Network net, boolean explain) {
        for (NetworkPolicy b : brains) {
            if (b.network().sameWeights(net)) {
                return b;
            }
        }
        NetworkPolicy b = new NetworkPolicy(net.copy(), explain);
        brains.add(b);
        return b;
    }

    /** A training match is about to change the tables: forget the counts of the last one. */
    void tablesChanging() {
        countedKnowledge = -1;
    }

    /**
     * After a training match: with transfer, same-role learners merge their experience and each
     * continues from the merged data; then, with the network switch, the training set is filtered
     * (per role with transfer, per player without) and each network is retrained offline, on up
     * to {@link #retrainThreads} threads.
     *
     * <p>In lockstep (the default) this returns once the retraining is done, and the next match
     * plays the new networks, as the thesis has it. With {@link #overlapRetraining} it returns
     * once the retraining has started on copies of the tables and networks: the next training
     * match is played meanwhile with the networks as they are, those of the retraining before
     * (waited for here). So match {@code k+1} plays the networks retrained after match
     * {@code k-1}, a lag of one match, as actor-learner designs have; the first match after
     * {@link #finishRetraining} plays the newest. The lag is fixed, so results do not depend on
     * threads or timing.
     */
    public void afterMatch() {
        countedKnowledge = -1;
        for (Learner l : learners) {
            l.log.clear();
        }
        long t0 = System.nanoTime();
        if (variant.transfer()) {
            for (Role r : new Role[] {Role.DEF, Role.MID, Role.ATT}) {
                shareRole(r);
            }
        }
        // The next match's changes are counted from here (and without transfer nobody reads them).
        for (Learner l : learners) {
            l.table.clearChanged();
        }
        transferNanos += System.nanoTime() - t0;
        matchesTrained++;
        if (variant.network()) {
            finishRetraining();
            startRetraining();
            if (!overlap) {
                finishRetraining();
            }
        }
    }

    /**
     * Knowledge transfer within a role. Every learner of the role started the match from the
     * same merged data (the role's base); what each added is his own experience of this match,
     * the pairs his table changed. The experiences are merged as the thesis says (frequencies
     * add, average rewards combine weighted by frequency) onto the base, and each learner
     * continues from the result. Merging the whole tables instead would count the shared base
     * once per learner, every match; and only the changed pairs are touched, so the cost follows
     * the match's experience, not the role's whole knowledge.
     */
    private void shareRole(Role r) {
        QTable base = roleBase[r.ordinal()];
        // The merged value of every pair some learner changed, computed against the base as it
        // was at kick-off (the base changes only once all are merged).
        QTable merged = new QTable();
        for (Learner l : learners) {
            if (l.role != r) {
                continue;
            }
            l.table.forEachChanged((in, a, f, q) -> {
                int vb = base.visits(in, a);
                int dv = f - vb;
                if (dv <= 0) {
                    return;
                }
                double qb = vb == 0 ? 0 : base.q(in, a);
                double sumNew = f * q - vb * qb;
                int vm = merged.visits(in, a);
                double qm;
                if (vm == 0) {
                    vm = vb;
                    qm = qb;
                } else {
                    qm = merged.q(in, a);
                }
                merged.put(in, a, vm + dv, (vm * qm + sumNew) / (vm + dv));
            });
        }
        merged.forEachChanged((in, a, f, q) -> {
            base.put(in, a, f, q);
            for (Learner l : learners) {
                if (l.role == r) {
                    l.table.put(in, a, f, q);
                }
            }
        });
        base.clearChanged();
    }

    /**
     * Lets the networks of a retraining train on up to {@code n} threads at once (default 1): in
     * lockstep the calling thread and {@code n-1} others; overlapped, {@code n} others beside the
     * match, and the calling thread too once it waits. Each network draws from its own seeded
     * stream and reads only its own learner's data, so the result is the same on any number;
     * only the wall-clock time changes. An experiment gives each job the cores its threads
     * leave over: 1 when it runs a job per core.
     */
    public void retrainThreads(int n) {
        if (n < 1) {
            throw new IllegalArgumentException("threads " + n + " is not positive");
        }
        retrainThreads = n;
    }

    /**
     * Lets each retraining run while the next training match is played, which then plays the
     * networks of the retraining before (see {@link #afterMatch}); off by default. The
     * {@code train} command turns it on, since one core plays while the others retrain; an
     * experiment keeps lockstep, since its jobs already keep every core busy, so the lag would
     * buy no time there. Measured, goals per match with the lag against without: 30 training
     * matches then the 50 evaluation matches of seed 7, 24 training seeds, -2.43 against -2.49;
     * 20 five-minute matches then 40 evaluation matches, 18 seeds, -1.14 against -1.19; the
     * default experiment's `proposed` jobs (70 matches, over its blocks, 16 seeds from run seeds
     * 1 and 2) -2.68 against -2.45. No difference in the first two; in the third the lag is
     * behind by 0.23 with a standard error of 0.13 (paired by seed), not clear but a lean.
     */
    public void overlapRetraining(boolean on) {
        overlap = on;
    }

    /** Starts filtering and retraining (overlapped, on copies of the tables and networks; see {@link #afterMatch}). */
    private void startRetraining() {
        long t0 = System.nanoTime();
        // With transfer, same-role learners hold the same merged data: the first of each role
        // trains, and the others get a copy of his network.
        List<Learner> own = new ArrayList<>();
        Learner[] twinOf = new Learner[learners.size()];
        for (int i = 0; i < learners.size(); i++) {
            Learner l = learners.get(i);
            if (variant.transfer()) {
                for (Learner d : own) {
                    if (d.role == l.role) {
                        twinOf[i] = d;
                    }
                }
            }
            if (twinOf[i] == null) {
                own.add(l);
            }
        }
        List<Callable<Retrained>> tasks = new ArrayList<>();
        int match = matchesTrained;
        for (Learner l : own) {
            // Overlapped, copied here, on this thread: the next match changes the table, and plays
            // the network. In lockstep nothing else touches them until the retraining is done.
            QTable data = overlap ? l.table.copy() : l.table;
            Network start = l.network == null ? null : overlap ? l.network.copy() : l.network;
            ActionChoice rule = overlap && l.taught != null ? choiceOf(variant, l.taught.copy()) : l.choice;
            tasks.add(() -> retrain(l, data, start, match, rule));
        }
        // In lockstep this thread joins at once and is one of the retraining threads; overlapped,
        // it plays the next match first and then helps with what is left.
        retraining = new Retraining(Parallel.start(overlap ? retrainThreads : retrainThreads - 1, tasks), twinOf);
        retrainWaitNanos += System.nanoTime() - t0;
    }

    /**
     * Waits for the retraining started after the last training match, if any, and gives the
     * learners its networks. Whatever reads the networks as trained (a model being saved, an
     * evaluation, MAE and agreement) calls this first; {@link #policies} does. Synchronized,
     * because parallel evaluation matches call {@link #policies} from several threads at once:
     * the first installs the networks, and the others see them installed.
     */
    public synchronized void finishRetraining() {
        if (retraining == null) {
            return;
        }
        long t0 = System.nanoTime();
        Retraining r = retraining;
        retraining = null;
        List<Retrained> results = r.jobs().join();
        retrainWaitNanos += System.nanoTime() - t0;
        trained.clear();
        metricsStale = true;
        for (Retrained done : results) {
            filterNanos += done.filterNanos();
            networkNanos += done.networkNanos();
            if (done.network() != null) {
                done.learner().network = done.network();
                trained.add(new Trained(done.network(), done.examples()));
            }
        }
        for (int i = 0; i < learners.size(); i++) {
            Learner twin = r.twinOf()[i];
            if (twin != null) {
                learners.get(i).network = twin.network == null ? null : twin.network.copy();
            }
        }
    }

    /** A retraining under way: its jobs, and for each learner the one whose network he copies, if any. */
    private record Retraining(Parallel.Running<Retrained> jobs, Learner[] twinOf) {}

    /** What retraining one learner's network gave: the network and its examples (null if none) and the times. */
    private record Retrained(Learner learner, Network network, Examples examples, long filterNanos,
                             long networkNanos) {}

    /**
     * Filters one learner's data (overlapped, a copy of it) into a training set and retrains
     * {@code start} on it, his network (overlapped, a copy), or a new one on his first retraining.
     */
    private Retrained retrain(Learner l, QTable data, Network start, int match, ActionChoice rule) {
        long t0 = System.nanoTime();
        TrainingSet set = TrainingSet.build(data, rule);
        long t1 = System.nanoTime();
        if (set.size() == 0) {
            return new Retrained(l, null, null, t1 - t0, 0);
        }
        Network net = start != null ? start : new Network(Inputs.COUNT, HIDDEN, Action.COUNT,
                new SplittableRandom(Seeds.derive(seed, Seeds.of("network-init"), l.slot)));
        Examples ex = new Examples(set);
        SplittableRandom rng = new SplittableRandom(Seeds.derive(seed, Seeds.of("network-train"), match, l.slot));
        Trainer.defaults().trainSampled(net, ex.inputs, ex.targets, ex.masks, set.stateVisits(),
                RETRAIN_STEPS, rng);
        return new Retrained(l, net, ex, t1 - t0, System.nanoTime() - t1);
    }

    /** A network of the last retraining and the set it was trained on. */
    private record Trained(Network network, Examples examples) {}

    /** A training set as the network sees it: inputs, 0-based target outputs, legal-output masks. */
    private static final class Examples {
        final long[] inputs;
        final int[] targets;
        final int[] masks;

        Examples(TrainingSet set) {
            inputs = set.inputs();
            int[] actions = set.actions();
            targets = new int[inputs.length];
            masks = new int[inputs.length];
            for (int e = 0; e < inputs.length; e++) {
                targets[e] = actions[e] - 1;
                masks[e] = Action.legalMask(Inputs.get(inputs[e], Inputs.I_HAVE_BALL));
            }
        }
    }

    /**
     * Measures the networks of the last retraining on their training sets, weighted by examples:
     * only when asked (a manifest, an experiment block), since a pass over every set after every
     * match would cost as much as the training.
     */
    private void measure() {
        finishRetraining();
        if (!metricsStale) {
            return;
        }
        double maeSum = 0;
        double agreeSum = 0;
        long examples = 0;
        for (Trained t : trained) {
            Examples ex = t.examples();
            Evaluation e = Trainer.evaluate(t.network(), ex.inputs, ex.targets, ex.masks);
            maeSum += e.mae() * ex.inputs.length;
            agreeSum += e.agreement() * ex.inputs.length;
            examples += ex.inputs.length;
        }
        if (examples > 0) {
            lastMae = maeSum / examples;
            lastAgreement = agreeSum / examples;
        }
        metricsStale = false;
    }

    /** Wall time spent on knowledge transfer between matches, in this process. */
    public long transferNanos() {
        return transferNanos;
    }

    /** Time spent filtering training sets, in this process (added over retraining threads). */
    public long filterNanos() {
        return filterNanos;
    }

    /**
     * Wall time the between-match work spent on the networks while no match was played: copying
     * the tables and networks for a retraining and waiting for a retraining to finish (in
     * lockstep, the whole of it).
     */
    public long retrainWaitNanos() {
        return retrainWaitNanos;
    }

    /** Time spent on the networks' back-propagation, in this process (added over retraining threads). */
    public long networkNanos() {
        return networkNanos;
    }

    /** Knowledge: distinct (inputs, action) data the team holds, over all its learners. */
    public int knowledge() {
        count();
        return countedKnowledge;
    }

    /** Training-set size: distinct input vectors the team holds, the size of a team-wide filter. */
    public int trainingSetSize() {
        count();
        return countedStates;
    }

    /** Counts the union of the learners' data, if not counted since the last match. */
    private void count() {
        if (countedKnowledge >= 0) {
            return;
        }
        QTable u = new QTable();
        for (Learner l : learners) {
            l.table.forEach((in, a, f, q) -> {
                if (u.visits(in, a) == 0) {
                    u.put(in, a, 1, 0);
                }
            });
        }
        countedKnowledge = u.size();
        countedStates = u.states();
    }

    /**
     * Mean absolute error over the legal outputs of the networks after the last retraining, on
     * their training sets, weighted by examples (NaN without a network).
     */
    public double mae() {
        measure();
        return lastMae;
    }

    /** Training-set agreement of the networks after the last retraining, weighted by examples (NaN without a network). */
    public double agreement() {
        measure();
        return lastAgreement;
    }

    /** After loading a model with transfer: each role's common start is its learners' (merged) data. */
    void restoreRoleBases() {
        if (!variant.transfer()) {
            return;
        }
        for (Learner l : learners) {
            // What was read from the files is the common start, not this match's experience.
            l.table.clearChanged();
            roleBase[l.role.ordinal()] = l.table.copy();
        }
    }

    void restoreMetrics(double mae, double agreement) {
        lastMae = mae;
        lastAgreement = agreement;
        metricsStale = false;
    }
}
