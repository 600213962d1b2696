package qsoccer.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/** Runs independent tasks on a fixed pool and returns their results in task order. */
public final class Parallel {
    private Parallel() {}

    /** The results of {@code tasks}, in order; a task's runtime exception is rethrown as it was. */
    public static <T> List<T> all(int threads, List<Callable<T>> tasks) {
        return start(threads, tasks).join();
    }

    /**
     * Starts {@code tasks} on a pool of their own and returns at once; {@link Running#join} waits
     * for them. The pool's threads are daemons and end with the last task, so a run that stops
     * early leaves nothing behind to keep the JVM alive.
     */
    public static <T> Running<T> start(int threads, List<Callable<T>> tasks) {
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Math.min(threads, tasks.size())), r -> {
            Thread t = new Thread(r, "qsoccer-worker");
            t.setDaemon(true);
            return t;
        });
        List<Future<T>> fs = new ArrayList<>();
        try {
            for (Callable<T> t : tasks) {
                fs.add(pool.submit(t));
            }
        } finally {
            pool.shutdown();
        }
        return new Running<>(fs);
    }

    /** Tasks started by {@link #start}, whose results {@link #join} waits for. */
    public static final class Running<T> {
        private final List<Future<T>> futures;

        private Running(List<Future<T>> futures) {
            this.futures = futures;
        }

        /** The results in task order, once all are done; a task's runtime exception is rethrown as it was. */
        public List<T> join() {
            try {
                List<T> out = new ArrayList<>();
                for (Future<T> f : futures) {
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
                for (Future<T> f : futures) {
                    f.cancel(true);
                }
            }
        }
    }
}
