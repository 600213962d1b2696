package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.action.Action;
import qsoccer.knowledge.QTable;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.nn.Network;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;

/** The between-match work of a learning team, and its model folder. */
class LearningTeamTest {
    @TempDir
    Path tmp;

    @Test
    void transferMergesOnlyWhatEachLearnerAddedAndEveryoneContinuesFromIt() {
        LearningTeam t = new LearningTeam(Variant.TRANSFER, TeamSheet.defaultHome(), 1);
        Learner[] defs = t.learners().stream().filter(l -> l.role == Role.DEF).toArray(Learner[]::new);
        assertEquals(4, defs.length);
        // Match 1: two defenders learn about the same state and action, one about another.
        defs[0].table.update(5L, 3, 10);
        defs[0].table.update(5L, 3, 10);
        defs[1].table.update(5L, 3, 20);
        defs[1].table.update(5L, 3, 20);
        defs[1].table.update(5L, 3, 20);
        defs[2].table.update(9L, 4, 50);
        t.afterMatch();
        for (Learner d : defs) {
            assertEquals(5, d.table.visits(5L, 3));
            assertEquals(16.0, d.table.q(5L, 3), 1e-12);
            assertEquals(1, d.table.visits(9L, 4));
        }
        // Match 2: one defender adds one visit; the shared base must not be counted four times.
        defs[3].table.update(5L, 3, 100);
        t.afterMatch();
        for (Learner d : defs) {
            assertEquals(6, d.table.visits(5L, 3));
            assertEquals((5 * 16.0 + 100) / 6, d.table.q(5L, 3), 1e-9);
        }
        // Other roles are untouched.
        Learner mid = t.learners().stream().filter(l -> l.role == Role.MID).findFirst().orElseThrow();
        assertEquals(0, mid.table.size());
    }

    @Test
    void transferOfTheChangedPairsEqualsMergingTheWholeTables() {
        LearningTeam t = new LearningTeam(Variant.TRANSFER, TeamSheet.defaultHome(), 1);
        Learner[] defs = t.learners().stream().filter(l -> l.role == Role.DEF).toArray(Learner[]::new);
        SplittableRandom rng = new SplittableRandom(7);
        QTable base = new QTable();
        for (int match = 0; match < 4; match++) {
            for (Learner d : defs) {
                for (int i = 0; i < 200; i++) {
                    d.table.update(rng.nextLong(60), 1 + rng.nextInt(5), rng.nextInt(10) * 10.0);
                }
            }
            // The reference: every learner's whole table against the base, as thesis 5.2 reads.
            QTable merged = base.copy();
            for (Learner d : defs) {
                final QTable b = base;
                d.table.forEach((in, a, f, q) -> {
                    int vb = b.visits(in, a);
                    int dv = f - vb;
                    if (dv > 0) {
                        double sumNew = f * q - vb * (vb == 0 ? 0 : b.q(in, a));
                        int vm = merged.visits(in, a);
                        double qm = vm == 0 ? 0 : merged.q(in, a);
                        merged.put(in, a, vm + dv, (vm * qm + sumNew) / (vm + dv));
                    }
                });
            }
            base = merged;
            t.afterMatch();
            for (Learner d : defs) {
                assertEquals(base.data(), d.table.data(), "match " + match);
            }
        }
    }

    @Test
    void withoutTransferEachKeepsHisOwn() {
        LearningTeam t = new LearningTeam(Variant.PLAIN, TeamSheet.defaultHome(), 1);
        Learner a = t.learners().get(0);
        Learner b = t.learners().get(1);
        a.table.update(1L, 2, 30);
        t.afterMatch();
        assertEquals(1, a.table.size());
        assertEquals(0, b.table.size());
    }

    @Test
    void modelFolderRoundTripGivesIdenticalDecisions() {
        LearningTeam t = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 3);
        Teams.fillRandomly(t, new SplittableRandom(4), 200);
        t.afterMatch();
        Path dir = tmp.resolve("model");
        ModelFolder.save(t, dir);
        LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
        assertEquals(t.variant(), back.variant());
        assertEquals(1, back.matchesTrained());
        assertEquals(t.knowledge(), back.knowledge());
        Policy[] a = t.policies(0, true);
        Policy[] b = back.policies(0, true);
        SplittableRandom inputs = new SplittableRandom(8);
        for (int k = 0; k < 11; k++) {
            Decision da = new Decision(new SplittableRandom(1));
            Decision db = new Decision(new SplittableRandom(1));
            for (int i = 0; i < 500; i++) {
                long in = inputs.nextLong() & ((1L << 35) - 1);
                boolean has = (in & 4L) != 0;
                da.inputs = in;
                db.inputs = in;
                da.legalMask = Action.legalMask(has);
                db.legalMask = Action.legalMask(has);
                da.role = t.sheet().players().get(k).role();
                db.role = da.role;
                assertEquals(a[k].choose(da), b[k].choose(db), "slot " + k);
            }
        }
        for (Learner l : t.learners()) {
            QTable q = back.learner(l.slot).table();
            assertEquals(l.table.data(), q.data());
            assertTrue(l.network().sameWeights(back.learner(l.slot).network()));
        }
    }

    @Test
    void overlappedTheNextMatchPlaysTheNetworksOfTheRetrainingBefore() {
        // With transfer three networks (one per role, copied to twins); without, ten.
        for (Variant v : new Variant[] {Variant.PROPOSED, Variant.parse("decompose+network")}) {
            // The same experience for both teams; the reference retrains in lockstep, so its
            // networks are the new ones as soon as afterMatch returns.
            LearningTeam t = new LearningTeam(v, TeamSheet.defaultHome(), 3);
            t.overlapRetraining(true);
            LearningTeam ref = new LearningTeam(v, TeamSheet.defaultHome(), 3);
            Network[] before = new Network[t.learners().size()];
            for (int match = 1; match <= 3; match++) {
                Teams.fillRandomly(t, new SplittableRandom(match), 200);
                Teams.fillRandomly(ref, new SplittableRandom(match), 200);
                t.afterMatch();
                ref.afterMatch();
                for (int i = 0; i < t.learners().size(); i++) {
                    Network playing = t.learners().get(i).network();
                    if (match == 1) {
                        // The first retraining is still under way: the next match plays untrained.
                        assertEquals(null, playing, v.name() + ", match 1");
                        assertTrue(t.playingPolicies(0, false)[t.learners().get(i).slot] instanceof RandomPolicy);
                    } else {
                        // The networks of the match before, exactly as the reference had them then.
                        assertTrue(playing.sameWeights(before[i]), v.name() + ", match " + match + ", learner " + i);
                    }
                    before[i] = ref.learners().get(i).network().copy();
                }
            }
            // Waiting for the retraining gives the newest networks: the chain of weights is the
            // reference's, only the match that plays each of them comes one later.
            t.finishRetraining();
            for (int i = 0; i < t.learners().size(); i++) {
                assertTrue(t.learners().get(i).network().sameWeights(ref.learners().get(i).network()), v.name());
            }
            assertEquals(ref.mae(), t.mae(), v.name());
            assertEquals(ref.agreement(), t.agreement(), v.name());
        }
    }

    @Test
    void savingWaitsForTheRetrainingUnderWay() throws Exception {
        LearningTeam t = new LearningTeam(Variant.PROPOSED, TeamSheet.defaultHome(), 3);
        t.overlapRetraining(true);
        Teams.fillRandomly(t, new SplittableRandom(4), 200);
        t.afterMatch();
        Path dir = tmp.resolve("saved-at-once");
        ModelFolder.save(t, dir);
        LearningTeam back = ModelFolder.load(dir, TeamSheet.defaultHome());
        for (Learner l : t.learners()) {
            assertTrue(back.learner(l.slot).network().sameWeights(l.network()), "slot " + l.slot);
        }
    }

    @Test
    void retrainingOnTwoThreadsGivesTheSameModelAsOnOne() throws Exception {
        // Without transfer every learner has his own network: ten retrain at once on two threads.
        for (Variant v : new Variant[] {Variant.PROPOSED, Variant.parse("decompose+network")}) {
            Path[] dirs = new Path[2];
            for (int threads = 1; threads <= 2; threads++) {
                LearningTeam team = new LearningTeam(v, TeamSheet.defaultHome(), 3);
                team.retrainThreads(threads);
                for (int m = 0; m < 2; m++) {
                    TrainingRun.trainOne(team, TeamSheet.defaultAway(), 40 + m, 1.5);
                }
                dirs[threads - 1] = tmp.resolve(v.name() + "-" + threads);
                ModelFolder.save(team, dirs[threads - 1]);
            }
            try (java.util.stream.Stream<Path> files = java.nio.file.Files.list(dirs[0])) {
                int networks = 0;
                for (Path f : (Iterable<Path>) files::iterator) {
                    String name = f.getFileName().toString();
                    networks += name.startsWith("network-") ? 1 : 0;
                    assertTrue(java.util.Arrays.equals(java.nio.file.Files.readAllBytes(f),
                            java.nio.file.Files.readAllBytes(dirs[1].resolve(name))), v.name() + ": " + name + " differs");
                }
                assertEquals(10, networks, v.name() + ": every learner has a trained network");
            }
        }
    }

    @Test
    void sameRoleLearnersShareOneNetworkPolicyAndPlayTheSameMatch() {
        for (Variant v : new Variant[] {Variant.PROPOSED, Variant.parse("decompose+network")}) {
            LearningTeam t = new LearningTeam(v, TeamSheet.defaultHome(), 3);
            Teams.fillRandomly(t, new SplittableRandom(4), 200);
            t.afterMatch();
            Policy[] shared = t.policies(0, false);
            java.util.Set<Policy> brains = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
            for (Policy p : shared) {
                if (p instanceof NetworkPolicy) {
                    brains.add(p);
                }
            }
            // With transfer one network per role (defenders, midfielders, attackers); without, ten.
            assertEquals(v.transfer() ? 3 : 10, brains.size(), v.name());
            // A network policy of his own for every player gives the very same match.
            Policy[] own = new Policy[shared.length];
            for (int k = 0; k < own.length; k++) {
                Learner l = t.learner(k);
                own[k] = l == null ? shared[k] : new NetworkPolicy(l.network().copy(), false);
            }
            assertEquals(trace(own), trace(shared), v.name());
        }
    }

    private static String trace(Policy[] home) {
        Policy[] all = new Policy[qsoccer.match.Match.PLAYERS];
        System.arraycopy(home, 0, all, 0, home.length);
        for (int k = home.length; k < all.length; k++) {
            all[k] = new qsoccer.policy.RulePolicy();
        }
        qsoccer.sim.Simulation sim = new qsoccer.sim.Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(),
                1, 21, all);
        qsoccer.sim.TraceWriter w = new qsoccer.sim.TraceWriter();
        sim.addDecisionListener(w);
        sim.run();
        return w.text();
    }
}
