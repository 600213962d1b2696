package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/** Recording decisions, rewarding them and looking Q values up allocate nothing once warm. */
class AllocationTest {
    @Test
    void hotPathsAllocateNothingInSteadyState() {
        java.lang.management.ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        Assumptions.assumeTrue(bean instanceof com.sun.management.ThreadMXBean);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) bean;
        Assumptions.assumeTrue(mx.isThreadAllocatedMemorySupported());
        mx.setThreadAllocatedMemoryEnabled(true);

        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        double sink = 0;
        for (int round = 0; round < 3; round++) {
            long before = mx.getCurrentThreadAllocatedBytes();
            for (int i = 0; i < 200_000; i++) {
                long s = (i * 2654435761L) & 1023; // 1024 states, all seen in the first round
                int a = 1 + i % 28;
                log.record(s, a, i * 0.2);
                if (i % 10 == 9) {
                    log.reward(i % 3 == 0 ? 100 : 0, t, 0.9);
                }
                sink += t.q(s, a) + t.maxQ(s) + t.best(s, QTable.ALL_ACTIONS) + t.visits(s, a);
            }
            long allocated = mx.getCurrentThreadAllocatedBytes() - before;
            if (round > 0) {
                // A little slack for the measurement itself; 200k calls allocating would be megabytes.
                assertTrue(allocated < 4096, "round " + round + " allocated " + allocated + " bytes");
            }
        }
        assertTrue(sink != 0);
    }
}
