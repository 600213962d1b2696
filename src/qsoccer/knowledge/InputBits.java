package qsoccer.knowledge;

/**
 * The 35 binary inputs packed in a long (input n at bit n-1) and their 35-character 0/1 text,
 * input 1 first; a local copy of the perception package's convention so that this package stands
 * alone.
 */
public final class InputBits {
    private InputBits() {}

    /** Number of inputs. */
    public static final int COUNT = 35;

    /** The bits that inputs may use. */
    public static final long MASK = (1L << COUNT) - 1;

    /** Whether {@code inputs} uses only the 35 input bits. */
    public static boolean valid(long inputs) {
        return (inputs & ~MASK) == 0;
    }

    /** The 35-character 0/1 string, input 1 first. */
    public static String toString(long inputs) {
        StringBuilder sb = new StringBuilder(COUNT);
        append(sb, inputs);
        return sb.toString();
    }

    /** Appends the 35-character string. */
    public static void append(StringBuilder sb, long inputs) {
        for (int i = 0; i < COUNT; i++) {
            sb.append((inputs >>> i & 1L) != 0 ? '1' : '0');
        }
    }

    /** Parses a 35-character 0/1 string, or returns -1 if it is not one. */
    public static long parse(CharSequence s) {
        if (s.length() != COUNT) {
            return -1;
        }
        long bits = 0;
        for (int i = 0; i < COUNT; i++) {
            char ch = s.charAt(i);
            if (ch == '1') {
                bits |= 1L << i;
            } else if (ch != '0') {
                return -1;
            }
        }
        return bits;
    }

    /**
     * A number whose natural order is the order of the 35-character strings (input 1 is the most
     * significant character), so that sorting numbers sorts the file's rows as text.
     */
    static long textOrder(long inputs) {
        return Long.reverse(inputs) >>> (Long.SIZE - COUNT);
    }

    /** The inverse of {@link #textOrder}. */
    static long fromTextOrder(long order) {
        return Long.reverse(order << (Long.SIZE - COUNT));
    }
}
