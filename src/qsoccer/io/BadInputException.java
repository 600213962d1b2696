package qsoccer.io;

/**
 * A problem the user caused (a bad file, option or value), reported as one line on stderr with
 * exit code 2 and never as a stack trace.
 */
public final class BadInputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /** @param message one line that names the file, option or value and what is wrong with it */
    public BadInputException(String message) {
        super(message, null, false, false);
    }
}
