package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;

import org.junit.jupiter.api.Test;

import qsoccer.match.TeamSheet;

/** The hot loop (a tick with its decisions) allocates nothing once warm. */
class AllocationTest {
    @Test
    void ticksAndDecisionsAllocateNothing() {
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        Simulation sim = new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 90, 3,
                SimulationTest.policies("rule", "random"));
        for (int i = 0; i < 20_000; i++) {
            sim.tick();
        }
        long tid = Thread.currentThread().getId();
        long before = bean.getThreadAllocatedBytes(tid);
        for (int i = 0; i < 20_000; i++) {
            sim.tick();
        }
        long bytes = bean.getThreadAllocatedBytes(tid) - before;
        // 20,000 steps (1000 s of play, about 60,000 decisions): a stray object per step would be ~320 KB.
        assertTrue(bytes < 64 * 1024, "allocated " + bytes + " bytes in 20,000 steps");
    }
}
