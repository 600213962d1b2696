package qsoccer.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;

import qsoccer.io.BadInputException;
import qsoccer.io.Messages;

/** Entry point of {@code java -jar qsoccer.jar <command> [options]}. */
public final class Main {
    private static final String QUIET_NOTE = "Every command also takes --quiet: no progress on stderr (train and\n"
            + "experiment show a line redrawn in place in a terminal, and otherwise a line per\n"
            + "finished match or block and at least one every 30 s; the others have none).";

    private Main() {}

    static List<Command> commands() {
        return List.of(new ExperimentCommand(), new MatchCommand(), new TrainCommand(), new EvaluateCommand(), new ViewCommand(),
                new WatchCommand(), new RenderCommand(), new ExportCommand(), new BenchCommand(), new ServeCommand());
    }

    public static void main(String[] args) {
        int code = run(args, System.out, System.err);
        System.out.flush();
        if (code != 0) {
            System.exit(code);
        }
    }

    /** Runs a command line; returns the exit code (0 ok, 2 user error, 1 internal error). */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (args.length == 0) {
            // A user error like any other: one line on stderr (--help prints the list on stdout).
            err.println("qsoccer: no command given; commands: " + String.join(", ", names())
                    + " (see qsoccer --help)");
            return 2;
        }
        if (args[0].equals("--help") || args[0].equals("-h") || args[0].equals("help")) {
            usage(out);
            return 0;
        }
        if (args[0].equals("--version") || args[0].equals("version")) {
            if (args.length > 1) {
                err.println(Messages.oneLine("qsoccer: unexpected argument \"" + args[1] + "\" after " + args[0]));
                return 2;
            }
            out.println("qsoccer " + version());
            return 0;
        }
        Command cmd = null;
        for (Command c : commands()) {
            if (c.name().equals(args[0])) {
                cmd = c;
            }
        }
        if (cmd == null) {
            err.println(Messages.oneLine("qsoccer: unknown command \"" + args[0] + "\" (see qsoccer --help)"));
            return 2;
        }
        String[] rest = Arrays.copyOfRange(args, 1, args.length);
        if (Arrays.asList(rest).contains("--help") || Arrays.asList(rest).contains("-h")) {
            out.print(cmd.help());
            out.println();
            out.println(QUIET_NOTE);
            return 0;
        }
        try {
            int code = cmd.run(rest, out, err);
            // A full disk or a closed stdout (> /dev/full, >&-): the results are lost, and a
            // script must be able to tell. A pipe whose reader stopped reading (| head) is the
            // reader's choice, as for any Unix tool: no word of it.
            if (out.checkError() && !(out == System.out && stdoutIsAPipe())) {
                err.println("qsoccer " + cmd.name() + ": cannot write the output (standard output is closed or full)");
                return 2;
            }
            return code;
        } catch (BadInputException e) {
            err.println(Messages.oneLine("qsoccer " + cmd.name() + ": " + e.getMessage()));
            return 2;
        } catch (OutOfMemoryError e) {
            err.println("qsoccer " + cmd.name() + ": out of memory (try a larger -Xmx)");
            return 1;
        } catch (RuntimeException | Error e) {
            // A bug or a broken environment (AWT's errors are Errors), not the user's input:
            // still one line, with enough to report it.
            err.println(Messages.oneLine("qsoccer " + cmd.name() + ": internal error: " + e));
            return 1;
        }
    }

    private static boolean stdoutIsAPipe() {
        try {
            return java.nio.file.Files.readSymbolicLink(java.nio.file.Path.of("/proc/self/fd/1")).toString()
                    .startsWith("pipe:");
        } catch (java.io.IOException | UnsupportedOperationException | SecurityException e) {
            return false;
        }
    }

    /**
     * For the window commands, once the window opens: an exception that no thread catches (on
     * the Swing event thread, a bug in a painter, say) prints one line on stderr with the place
     * it was thrown, as every other error prints one line, instead of a stack trace; the window
     * stays open.
     */
    static void oneLineForWindowErrors(String command, PrintStream err) {
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
            StackTraceElement[] at = e.getStackTrace();
            err.println(Messages.oneLine("qsoccer " + command + ": internal error on " + t.getName() + ": " + e
                    + (at.length > 0 ? " at " + at[0] : "")));
        });
    }

    /**
     * The version the jar's manifest gives (Implementation-Version, from the pom), or, run from
     * compiled classes without a jar, a word that says so.
     */
    static String version() {
        String v = Main.class.getPackage().getImplementationVersion();
        return v != null && !v.isBlank() ? v : "(unknown version: not run from the jar)";
    }

    private static List<String> names() {
        return commands().stream().map(Command::name).toList();
    }

    private static void usage(PrintStream out) {
        out.println("usage: java -jar qsoccer.jar <command> [options]");
        out.println();
        out.println("commands:");
        for (Command c : commands()) {
            out.printf("  %-11s %s%n", c.name(), c.summary());
        }
        out.println();
        out.println("Each command takes --help; qsoccer --version prints the version.");
        out.println(QUIET_NOTE);
    }
}
