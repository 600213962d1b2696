package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The confidence-interval arithmetic against hand-computed values. */
class StatsTest {
    @Test
    void wilsonInterval() {
        // 5 of 10: centre (0.5 + 1.9208/10)/(1 + 3.8415/10) = 0.5; half = 1.96*sqrt(0.025 + 0.009604)/1.38415.
        Stats.Interval i = Stats.wilson(5, 10);
        assertEquals(0.5, i.mean(), 1e-12);
        assertEquals(0.236593, i.low(), 1e-5);
        assertEquals(0.763407, i.high(), 1e-5);
        // 0 of 20: low 0, high z^2/(n+z^2) = 3.8415/23.8415 = 0.16113.
        Stats.Interval z = Stats.wilson(0, 20);
        assertEquals(0.0, z.low(), 1e-12);
        assertEquals(0.161125, z.high(), 1e-5);
        // 20 of 20 mirrors it.
        Stats.Interval all = Stats.wilson(20, 20);
        assertEquals(1.0, all.high(), 1e-12);
        assertEquals(1 - 0.161125, all.low(), 1e-5);
    }

    @Test
    void tIntervalOverSeeds() {
        // 1, 2, 3: mean 2, sd 1, t(2) = 4.303, half = 4.303/sqrt(3) = 2.48434.
        Stats.Interval i = Stats.meanInterval(new double[] {1, 2, 3});
        assertEquals(2.0, i.mean(), 1e-12);
        assertEquals(2 - 2.484338, i.low(), 1e-5);
        assertEquals(2 + 2.484338, i.high(), 1e-5);
        Stats.Interval one = Stats.meanInterval(new double[] {0.4});
        assertEquals(0.4, one.low(), 0);
        assertEquals(0.4, one.high(), 0);
        assertEquals(12.706, Stats.t95(1), 0);
        assertEquals(Stats.Z95, Stats.t95(200), 0);
    }
}
