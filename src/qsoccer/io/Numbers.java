package qsoccer.io;

import java.util.regex.Pattern;

/** Reads decimal numbers as a user writes them, and as qsoccer's files hold them. */
public final class Numbers {
    // Digits with an optional point and exponent: what Double.toString writes for a finite value
    // and what a person types. Double.parseDouble alone would also take "1d", "1f", "0x1p3",
    // "NaN" and "Infinity", none of which a user means as a number here.
    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");

    private Numbers() {}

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
