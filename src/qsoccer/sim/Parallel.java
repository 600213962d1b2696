package qsoccer.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.FutureTask;

/** Runs independent tasks on a fixed pool and returns their results in task order. */
public final class Parallel {
    private Parallel() {}

    /**
     * The results of {@code tasks}, in order, run on up to {@code threads} threads, the caller
     * being one of them; a task's runtime exception is rethrown as it was.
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
        List<FutureTask<T>> fs = new ArrayList<>();
        for (Callable<T> t : tasks) {
            fs.add(new FutureTask<>(t));
        }
        int n = Math.min(threads, fs.size());
        if (n > 0) {
            ExecutorService pool = Executors.newFixedThreadPool(n, r -> {
                Thread t = new Thread(r, "qsoccer-worker");
                t.setDaemon(true);
                return t;
            });
            try {
                for (FutureTask<T> f : fs) {
                    pool.execute(f);
                }
            } finally {
                pool.shutdown();
            }
        }
        return new Running<>(fs);
    }

    /** Tasks started by {@link #start}, whose results {@link #join} waits for. */
    public static final class Running<T> {
        private final List<FutureTask<T>> tasks;

        private Running(List<FutureTask<T>> tasks) {
            this.tasks = tasks;
        }

        /** The results in task order, once all are done; a task's runtime exception is rethrown as it was. */
        public List<T> join() {
            try {
                // A task already started or done makes run() return at once: each runs once.
                for (FutureTask<T> f : tasks) {
                    f.run();
                }
                List<T> out = new ArrayList<>();
                for (FutureTask<T> f : tasks) {
                    out.add(f.get());
                }
                return out;
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted", e);
            } catch (ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof RuntimeException re) {
                    throw re;
                }
                if (c instanceof Error err) {
                    throw err;
                }
                throw new IllegalStateException(c);
            } finally {
                for (FutureTask<T> f : tasks) {
                    f.cancel(true);
                }
            }
        }
    }
}
