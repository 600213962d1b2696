package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

import qsoccer.match.TeamSheet;
import qsoccer.nn.Network;

/**
 * The thesis's four presets learn exactly what they learned before qsoccer's extensions were
 * added: the same experience data and the same network weights after two short training matches,
 * pinned as fingerprints recorded from the code before the extensions.
 */
class ThesisPresetsUnchangedTest {
    /** A fingerprint of every learner's data (inputs, action, frequency, exact average reward) and network weights. */
    static long fingerprint(LearningTeam team) {
        team.finishRetraining();
        long[] h = {1125899906842597L};
        for (Learner l : team.learners()) {
            mix(h, l.number);
            l.table().forEach((in, a, f, q) -> {
                mix(h, in);
                mix(h, a);
                mix(h, f);
                mix(h, Double.doubleToLongBits(q));
            });
            Network n = l.network();
            if (n != null) {
                for (double[][] rows : new double[][][] {n.hiddenRows(), n.outputRows()}) {
                    for (double[] row : rows) {
                        for (double w : row) {
                            mix(h, Double.doubleToLongBits(w));
                        }
                    }
                }
            }
        }
        return h[0];
    }

    private static void mix(long[] h, long v) {
        h[0] = 31 * h[0] + v;
        h[0] ^= h[0] >>> 29;
    }

    static long trained(Variant v) {
        LearningTeam team = new LearningTeam(v, TeamSheet.defaultHome(), 5);
        for (int m = 0; m < 2; m++) {
            TrainingRun.trainOne(team, TeamSheet.defaultAway(), 70 + m, 3.0);
        }
        return fingerprint(team);
    }

    @Test
    void theFourPresetsLearnWhatTheyLearnedBefore() {
        assertEquals(-6491765001866448103L, trained(Variant.PROPOSED));
        assertEquals(1869773735201227817L, trained(Variant.DECOMPOSITION));
        assertEquals(-5717970956799784629L, trained(Variant.TRANSFER));
        assertEquals(-6616097448833145430L, trained(Variant.PLAIN));
    }
}
