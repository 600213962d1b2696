package qsoccer.cli;

import java.io.PrintStream;

/** One command of the command line. */
interface Command {
    /** The word that selects it. */
    String name();

    /** One line saying what it does. */
    String summary();

    /** The full --help text. */
    String help();

    /** Runs it; returns the exit code. User errors are thrown as BadInputException. */
    int run(String[] args, PrintStream out, PrintStream err);
}
