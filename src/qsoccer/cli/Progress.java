package qsoccer.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.LongSupplier;

/**
 * Progress of long work on stderr. In a terminal, one line redrawn in place (with the elapsed
 * time ticking); in a file or a pipe, whole lines: one for each milestone (a finished block,
 * job or match) and one at least every {@link #STEADY_SECONDS} while the work goes on. Both say
 * the share done, the time elapsed and, once enough work is done to judge by, the time left.
 * Silent under {@code --quiet}. A command may leave a line to print if the run is interrupted
 * (Ctrl-C, a kill): what was saved and how to go on.
 */
final class Progress {
    /** Where the progress goes. */
    enum Mode {
        /** Nothing ({@code --quiet}). */
        OFF,
        /** One line redrawn in place. */
        TERMINAL,
        /** Whole lines, for a log file or a pipe. */
        LINES
    }

    /** A log gets a line at least this often while work goes on, milestones or not. */
    static final double STEADY_SECONDS = 30;
    /**
     * The time left is estimated only once this share of the work is done since the first
     * report: before that, a guess from the first match or two (slower while the JVM warms up,
     * or quicker than the rest) would mislead.
     */
    static final double ESTIMATE_AFTER = 0.05;
    /** The terminal line is redrawn this often, so that its elapsed time moves between reports. */
    private static final long REDRAW_NANOS = 1_000_000_000L;

    private final PrintStream err;
    private final Mode mode;
    private final LongSupplier clock;
    private final boolean heartbeat;
    private final long start;
    private final int width;
    private String what = "starting";
    private double share;
    private boolean reported;
    private long baseNanos;
    private double baseShare;
    private long lastLineNanos;
    private int lastLength;
    private boolean finished;
    private Thread beat;
    private String interruptMessage;
    private Thread hook;

    /** Progress for a command: a terminal line or whole lines, by what stderr is; none when quiet. */
    Progress(PrintStream err, boolean quiet) {
        this(err, quiet ? Mode.OFF : err == System.err && stderrIsTerminal() ? Mode.TERMINAL : Mode.LINES,
                System::nanoTime, true, terminalWidth());
    }

    /**
     * Progress in a given mode with a given clock (in nanoseconds). Without {@code heartbeat} no
     * thread keeps the pace: a test calls {@link #tick} itself.
     */
    Progress(PrintStream err, Mode mode, LongSupplier clock, boolean heartbeat, int width) {
        this.err = err;
        this.mode = mode;
        this.clock = clock;
        this.heartbeat = heartbeat;
        this.width = Math.max(20, width);
        this.start = clock.getAsLong();
        this.lastLineNanos = start;
    }

    /**
     * Whether stderr is a terminal. Java has no test for stderr itself: on Linux its file
     * descriptor's link names the device ({@code /dev/pts/N}, {@code /dev/ttyN}); elsewhere
     * {@link System#console()} (stdin and stdout a terminal) stands in for it.
     */
    private static boolean stderrIsTerminal() {
        Path fd = Path.of("/proc/self/fd/2");
        try {
            String target = Files.readSymbolicLink(fd).toString();
            return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty");
        } catch (IOException | UnsupportedOperationException | SecurityException e) {
            return System.console() != null;
        }
    }

    /** The terminal's width as the shell exports it, else the classic 80: a longer line would wrap and not redraw. */
    private static int terminalWidth() {
        try {
            return Integer.parseInt(System.getenv().getOrDefault("COLUMNS", "80").trim());
        } catch (NumberFormatException e) {
            return 80;
        }
    }

    /** Whether anything is shown at all (so callers can skip building the text). */
    boolean on() {
        return mode != Mode.OFF;
    }

    /** Seconds since the work started. */
    double elapsed() {
        return (clock.getAsLong() - start) / 1e9;
    }

    /** Work under way: the terminal line shows it; a log gets it only when its steady line is due. */
    synchronized void show(String what, double shareDone) {
        report(what, shareDone);
        if (mode == Mode.TERMINAL) {
            draw();
        } else if (mode == Mode.LINES && secondsSince(lastLineNanos) >= STEADY_SECONDS) {
            line();
        }
    }

    /** A line of its own that stays (a resumed run's "resuming: ..."), in a terminal as in a log. */
    synchronized void note(String line) {
        if (mode == Mode.OFF) {
            return;
        }
        if (mode == Mode.TERMINAL && lastLength > 0) {
            err.print("\r" + " ".repeat(lastLength) + "\r");
            lastLength = 0;
        }
        err.println(line);
        err.flush();
    }

    /** A block, job or match finished: the terminal line shows it, and a log gets a line for it. */
    synchronized void milestone(String what, double shareDone) {
        report(what, shareDone);
        if (mode == Mode.TERMINAL) {
            draw();
        } else if (mode == Mode.LINES) {
            line();
        }
    }

    /**
     * Keeps the pace between reports: a log gets a line once {@link #STEADY_SECONDS} passed
     * without one, and the terminal line is redrawn with its elapsed time. The heartbeat thread
     * calls it every second.
     */
    synchronized void tick() {
        if (finished) {
            return;
        }
        if (mode == Mode.TERMINAL && lastLength > 0 && clock.getAsLong() - lastLineNanos >= REDRAW_NANOS) {
            draw();
        } else if (mode == Mode.LINES && secondsSince(lastLineNanos) >= STEADY_SECONDS) {
            line();
        }
    }

    /**
     * The line to print if the run is interrupted (SIGINT or SIGTERM) before {@link #done}: the
     * progress line is ended and this one printed, even under {@code --quiet}, since it says what
     * the run leaves behind. A later call replaces the message (a command that starts saving has
     * another thing to say).
     */
    synchronized void onInterrupt(String message) {
        interruptMessage = message;
        if (hook == null && !finished) {
            hook = new Thread(this::interrupted, "qsoccer-interrupted");
            Runtime.getRuntime().addShutdownHook(hook);
        }
        startHeartbeat();
    }

    /** Ends the progress (clearing the terminal line) and removes the interruption message. */
    synchronized void done() {
        if (!finished && mode == Mode.TERMINAL && lastLength > 0) {
            err.print("\r" + " ".repeat(lastLength) + "\r");
            err.flush();
        }
        finished = true;
        if (beat != null) {
            beat.interrupt();
        }
        if (hook != null) {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // The JVM is shutting down already: the hook runs, and finds the work finished.
            }
        }
    }

    /** The shutdown hook, once {@link #onInterrupt} registered it (for tests). */
    synchronized Thread hook() {
        return hook;
    }

    /** The shutdown hook's work: the run did not reach {@link #done}. */
    synchronized void interrupted() {
        if (finished) {
            return;
        }
        finished = true;
        if (mode == Mode.TERMINAL && lastLength > 0) {
            err.println();
        }
        err.println(interruptMessage);
        err.flush();
    }

    private void report(String what, double shareDone) {
        if (!reported && shareDone > 0) {
            // The estimate runs from the first work done: what came before (loading, a resumed
            // run's finished blocks, the first match as the JVM warms up) says little of the pace.
            reported = true;
            baseNanos = clock.getAsLong();
            baseShare = shareDone;
        }
        this.what = what;
        this.share = shareDone;
        startHeartbeat();
    }

    private void startHeartbeat() {
        if (!heartbeat || beat != null || finished || mode == Mode.OFF) {
            return;
        }
        beat = new Thread(() -> {
            try {
                while (!Thread.currentThread().isInterrupted()) {
                    Thread.sleep(1000);
                    tick();
                }
            } catch (InterruptedException e) {
                // done
            }
        }, "qsoccer-progress");
        beat.setDaemon(true);
        beat.start();
    }

    private double secondsSince(long nanos) {
        return (clock.getAsLong() - nanos) / 1e9;
    }

    /** Seconds left by the pace since the first report, or NaN while too little is done to tell. */
    double secondsLeft() {
        double doneSince = share - baseShare;
        if (!reported || doneSince < ESTIMATE_AFTER - 1e-9) {
            return Double.NaN;
        }
        return secondsSince(baseNanos) * (1 - share) / doneSince;
    }

    /** What the line says of the time left: an estimate, or why there is none. */
    private String left(boolean words) {
        if (share >= 1) {
            return "finishing";
        }
        double left = secondsLeft();
        if (Double.isNaN(left)) {
            return words ? "time left not known yet" : "estimating...";
        }
        return words ? "about " + duration(left) + " left" : "~" + clock(left) + " left";
    }

    private void draw() {
        if (finished) {
            return;
        }
        lastLineNanos = clock.getAsLong();
        // Short, so that the work's own words fit in 80 columns.
        String line = String.format(Locale.ROOT, "%3.0f%% | %s elapsed, %s | %s", Math.floor(share * 100),
                clock(elapsed()), left(false), what);
        if (line.length() > width - 1) {
            line = line.substring(0, width - 2) + "~";
        }
        StringBuilder sb = new StringBuilder("\r").append(line);
        for (int i = line.length(); i < lastLength; i++) {
            sb.append(' ');
        }
        lastLength = line.length();
        err.print(sb);
        err.flush();
    }

    private void line() {
        if (finished) {
            return;
        }
        lastLineNanos = clock.getAsLong();
        err.println(lineText());
        err.flush();
    }

    /** The text of a log line, e.g. {@code progress: 37% done, 2 min 10 s elapsed, about 3 min 40 s left: ...}. */
    String lineText() {
        return String.format(Locale.ROOT, "progress: %.0f%% done, %s elapsed, %s: %s", Math.floor(share * 100),
                duration(elapsed()), left(true), what);
    }

    /** A duration in words: {@code 42 s}, {@code 2 min 05 s}, {@code 1 h 03 min}. */
    static String duration(double s) {
        return qsoccer.io.Messages.duration(s);
    }

    /** A duration as a clock: {@code 0:42}, {@code 2:05}, {@code 1:03:00}. */
    static String clock(double s) {
        long t = Math.round(Math.max(0, s));
        if (t < 3600) {
            return String.format(Locale.ROOT, "%d:%02d", t / 60, t % 60);
        }
        return String.format(Locale.ROOT, "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
    }
}
