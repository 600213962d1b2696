package qsoccer.io;

/** Error messages as a user sees them: one line, whatever the values quoted in them hold. */
public final class Messages {
    private Messages() {}

    /**
     * The message with every control or format character written as an escape ({@code \n},
     * {@code \t}, or a backslash, {@code u} and four hex digits), so that a value quoted from the
     * command line or a damaged file (a newline, raw bytes) cannot spread the one line of an
     * error over several or garble the terminal. A backslash itself stays as it is, since paths
     * may hold one; so {@code \n} in a message can also be a backslash and an n.
     */
    public static String oneLine(String message) {
        StringBuilder sb = new StringBuilder(message.length());
        for (int i = 0; i < message.length(); i++) {
            char c = message.charAt(i);
            if (c == '\n') {
                sb.append("\\n");
            } else if (c == '\r') {
                sb.append("\\r");
            } else if (c == '\t') {
                sb.append("\\t");
            } else if (Character.isISOControl(c) || Character.getType(c) == Character.FORMAT
                    || c == '\u2028' || c == '\u2029') {
                // Format characters too (a right-to-left override, a zero-width space): they can
                // reorder or hide the text around them on a terminal.
                sb.append(String.format("\\u%04x", (int) c));
            } else {
                sb.append(c);
            }
        }
        return sb.toString();
    }

    /** A duration in words, rounded to the second: {@code 42 s}, {@code 2 min 05 s}, {@code 1 h 03 min}. */
    public static String duration(double seconds) {
        long t = Math.round(Math.max(0, seconds));
        if (t < 60) {
            return t + " s";
        }
        if (t < 3600) {
            return String.format(java.util.Locale.ROOT, "%d min %02d s", t / 60, t % 60);
        }
        return String.format(java.util.Locale.ROOT, "%d h %02d min", t / 3600, t / 60 % 60);
    }
}
