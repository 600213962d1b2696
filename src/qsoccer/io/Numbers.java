package qsoccer.io;

import java.math.BigInteger;
import java.util.regex.Pattern;

/** Reads decimal numbers as a user writes them, and as qsoccer's files hold them. */
public final class Numbers {
    // Digits with an optional point and exponent: what Double.toString writes for a finite value
    // and what a person types. Double.parseDouble alone would also take "1d", "1f", "0x1p3",
    // "NaN" and "Infinity", none of which a user means as a number here.
    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");

    // ASCII digits with an optional sign: Long.parseLong alone would also take any script's
    // digits (a full-width 5), which a number typed here is not.
    private static final Pattern WHOLE = Pattern.compile("[+-]?[0-9]+");

    private Numbers() {}

    /**
     * The value of a whole number of any size ({@code 7}, {@code -12}, {@code +3},
     * {@code 12345678901234567890}; no surrounding spaces), or a {@link NumberFormatException} for
     * anything else. Of any size, so that a caller can tell a number out of its range from text
     * that is no number at all.
     */
    public static BigInteger whole(String s) {
        if (!WHOLE.matcher(s).matches()) {
            throw new NumberFormatException("not a whole number: \"" + s + "\"");
        }
        return new BigInteger(s);
    }

    /**
     * The value of a decimal number ({@code 10}, {@code -0.5}, {@code 1.0E-5}; no surrounding
     * spaces), or a {@link NumberFormatException} for anything else.
     */
    public static double decimal(String s) {
        if (!DECIMAL.matcher(s).matches()) {
            throw new NumberFormatException("not a decimal number: \"" + s + "\"");
        }
        return Double.parseDouble(s);
    }
}
