package qsoccer.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.FutureTask;
import java.util.concurrent.atomic.AtomicReference;

/** Runs independent tasks on a fixed pool and returns their results in task order. */
public final class Parallel {
    private Parallel() {}

    /**
     * The results of {@code tasks}, in order, run on up to {@code threads} threads, the caller
     * being one of them; the first task to fail stops the rest, and its runtime exception is
     * rethrown as it was.
     */
    public static <T> List<T> all(int threads, List<Callable<T>> tasks) {
        return start(threads - 1, tasks).join();
    }

    /**
     * Starts {@code tasks} on a pool of {@code threads} threads of their own (none if 0) and
     * returns at once; {@link Running#join} waits for them, running itself every task no pool
     * thread has started yet, so a caller that joins early helps instead of idling. The pool's
     * threads are daemons and end with the last task, so a run that stops early leaves nothing
     * behind to keep the JVM alive.
     */
    public static <T> Running<T> start(int threads, List<Callable<T>> tasks) {
        AtomicReference<Throwable> failure = new AtomicReference<>();
        List<Task<T>> fs = new ArrayList<>();
        for (Callable<T> t : tasks) {
            fs.add(new Task<>(t, failure));
        }
        int n = Math.min(threads, fs.size());
        if (n > 0) {
            ExecutorService pool = Executors.newFixedThreadPool(n, r -> {
                Thread t = new Thread(r, "qsoccer-worker");
                t.setDaemon(true);
                return t;
            });
            try {
                for (Task<T> f : fs) {
                    pool.execute(f);
                }
            } finally {
                pool.shutdown();
            }
        }
        return new Running<>(fs, failure);
    }

    /** A task that records the first failure among its siblings, so that the rest can stop. */
    private static final class Task<T> extends FutureTask<T> {
        private final AtomicReference<Throwable> failure;

        Task(Callable<T> callable, AtomicReference<Throwable> failure) {
            super(callable);
            this.failure = failure;
        }

        // A pool thread that reaches a queued task after a sibling failed leaves it unrun.
        @Override
        public void run() {
            if (failure.get() != null) {
                cancel(false);
                return;
            }
            super.run();
        }

        @Override
        protected void setException(Throwable t) {
            failure.compareAndSet(null, t);
            super.setException(t);
        }
    }

    /** Tasks started by {@link #start}, whose results {@link #join} waits for. */
    public static final class Running<T> {
        private final List<Task<T>> tasks;
        private final AtomicReference<Throwable> failure;

        private Running(List<Task<T>> tasks, AtomicReference<Throwable> failure) {
            this.tasks = tasks;
            this.failure = failure;
        }

        /**
         * The results in task order, once all are done. The first task to fail stops the rest:
         * no task starts after it, and its runtime exception is rethrown as it was.
         */
        public List<T> join() {
            try {
                // A task already started or done makes run() return at once: each runs once.
                for (Task<T> f : tasks) {
                    f.run();
                }
                List<T> out = new ArrayList<>();
                for (Task<T> f : tasks) {
                    if (failure.get() != null) {
                        throw rethrown(failure.get());
                    }
                    out.add(f.get());
                }
                return out;
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted", e);
            } catch (ExecutionException e) {
                throw rethrown(e.getCause());
            } finally {
                // Queued tasks that are cancelled never start (a no-op once all are done).
                for (Task<T> f : tasks) {
                    f.cancel(true);
                }
            }
        }

        private static RuntimeException rethrown(Throwable c) {
            if (c instanceof RuntimeException re) {
                return re;
            }
            if (c instanceof Error err) {
                throw err;
            }
            return new IllegalStateException(c);
        }
    }
}
