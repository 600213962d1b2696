package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** Results in task order, each task run once, the joining thread helping, exceptions as thrown. */
class ParallelTest {
    @Test
    void resultsComeInTaskOrderAndEachTaskRunsOnce() {
        AtomicInteger runs = new AtomicInteger();
        List<Callable<Integer>> tasks = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            int k = i;
            tasks.add(() -> {
                runs.incrementAndGet();
                return k * k;
            });
        }
        for (int threads = 1; threads <= 3; threads++) {
            runs.set(0);
            List<Integer> out = Parallel.all(threads, tasks);
            assertEquals(50, runs.get());
            for (int i = 0; i < 50; i++) {
                assertEquals(i * i, out.get(i));
            }
        }
    }

    @Test
    void withoutPoolThreadsTheJoiningThreadRunsEverything() {
        Thread me = Thread.currentThread();
        List<Callable<Thread>> tasks = List.of(Thread::currentThread, Thread::currentThread);
        Parallel.Running<Thread> r = Parallel.start(0, tasks);
        for (Thread t : r.join()) {
            assertSame(me, t);
        }
    }

    @Test
    @Timeout(20)
    void aStartedTaskRunsWhileTheCallerGoesOnAndTheCallerTakesWhatIsLeft() throws Exception {
        CountDownLatch firstStarted = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        Thread me = Thread.currentThread();
        List<Callable<Thread>> tasks = new ArrayList<>();
        tasks.add(() -> {
            firstStarted.countDown();
            release.await();
            return Thread.currentThread();
        });
        // Only the caller can run this one: the one pool thread waits in the first task for it.
        tasks.add(() -> {
            release.countDown();
            return Thread.currentThread();
        });
        Parallel.Running<Thread> r = Parallel.start(1, tasks);
        firstStarted.await();
        List<Thread> ran = r.join();
        assertTrue(ran.get(0) != me && ran.get(0).isDaemon(), "a daemon pool thread ran the first");
        assertSame(me, ran.get(1));
    }

    @Test
    void theFirstFailureStopsTheTasksNotYetStarted() {
        AtomicInteger ran = new AtomicInteger();
        IllegalStateException boom = new IllegalStateException("first");
        List<Callable<Integer>> tasks = new ArrayList<>();
        tasks.add(() -> {
            throw boom;
        });
        for (int i = 0; i < 5; i++) {
            tasks.add(ran::incrementAndGet);
        }
        // No pool thread: the caller runs them in order, and stops at the failure.
        assertSame(boom, assertThrows(IllegalStateException.class, () -> Parallel.start(0, tasks).join()));
        assertEquals(0, ran.get());
    }

    @Test
    void aCheckedExceptionComesWrapped() {
        Exception checked = new java.io.IOException("disk");
        List<Callable<Integer>> tasks = List.of(() -> {
            throw checked;
        });
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> Parallel.all(1, tasks));
        assertSame(checked, e.getCause());
    }

    @Test
    void aTasksRuntimeExceptionIsRethrownAsItWas() {
        IllegalArgumentException boom = new IllegalArgumentException("boom");
        List<Callable<Integer>> tasks = List.of(() -> 1, () -> {
            throw boom;
        });
        assertSame(boom, assertThrows(IllegalArgumentException.class, () -> Parallel.all(2, tasks)));
    }
}
