package qsoccer.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A progress line on stderr for long work, redrawn in place; silent under {@code --quiet} or when
 * stderr is not a terminal (a log file gets only the final summary the command prints itself).
 */
final class Progress {
    private final PrintStream err;
    private final boolean on;
    private final long start = System.nanoTime();
    private int lastLength;

    Progress(PrintStream err, boolean quiet) {
        this.err = err;
        this.on = !quiet && err == System.err && stderrIsTerminal();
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

    /** Whether the line is shown at all (so callers can skip building it). */
    boolean on() {
        return on;
    }

    /** Seconds since the work started. */
    double elapsed() {
        return (System.nanoTime() - start) / 1e9;
    }

    /** Shows a line, with the time left estimated from the share done. */
    void show(String what, double shareDone) {
        if (!on) {
            return;
        }
        String eta = "";
        if (shareDone > 0.001 && shareDone < 1) {
            double left = elapsed() * (1 - shareDone) / shareDone;
            eta = String.format(" - about %s left", duration(left));
        }
        String line = what + eta;
        StringBuilder sb = new StringBuilder("\r").append(line);
        for (int i = line.length(); i < lastLength; i++) {
            sb.append(' ');
        }
        lastLength = line.length();
        err.print(sb);
        err.flush();
    }

    /** Clears the line. */
    void done() {
        if (on && lastLength > 0) {
            err.print("\r" + " ".repeat(lastLength) + "\r");
            err.flush();
        }
    }

    static String duration(double s) {
        if (s < 60) {
            return String.format("%.0f s", s);
        }
        return String.format("%d min %02d s", (long) (s / 60), (long) (s % 60));
    }
}
