package qsoccer.cli;

import java.math.BigDecimal;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import qsoccer.io.BadInputException;
import qsoccer.io.Json;

/** Reads the fields of a {@code serve} request, each refused in words that name the field. */
final class ServeRequests {
    private ServeRequests() {}

    /** Refuses a field the command does not know (a misspelt one would otherwise be silently ignored). */
    static void onlyFields(Map<String, Object> request, Set<String> known) {
        for (String f : request.keySet()) {
            if (!known.contains(f)) {
                throw new BadInputException("unknown field \"" + f + "\" (known: " + String.join(", ", new TreeSet<>(known)) + ")");
            }
        }
    }

    /** An int when {@code v} is a whole JSON number in int's range, else {@code bad}. */
    static int wholeNumber(Object v, int bad) {
        if (!(v instanceof BigDecimal d)) {
            return bad;
        }
        try {
            return d.stripTrailingZeros().intValueExact();
        } catch (ArithmeticException e) {
            return bad;
        }
    }

    /** A whole number in [min, max], or {@code dflt} when the field is absent. */
    static long integer(Map<String, Object> request, String field, long dflt, long min, long max) {
        if (!request.containsKey(field)) {
            return dflt;
        }
        Object v = request.get(field);
        long n;
        try {
            if (!(v instanceof BigDecimal d)) {
                throw new ArithmeticException();
            }
            n = d.stripTrailingZeros().longValueExact();
        } catch (ArithmeticException e) {
            throw new BadInputException("\"" + field + "\" must be a whole number from " + min + " to " + max + ", got "
                    + shown(v));
        }
        if (n < min || n > max) {
            throw new BadInputException("\"" + field + "\" must be a whole number from " + min + " to " + max + ", got " + n);
        }
        return n;
    }

    /** A number above {@code above} and at most {@code max}, or {@code dflt} when the field is absent. */
    static double number(Map<String, Object> request, String field, double dflt, double above, double max) {
        if (!request.containsKey(field)) {
            return dflt;
        }
        Object v = request.get(field);
        double d = v instanceof BigDecimal b ? b.doubleValue() : Double.NaN;
        if (!(d > above) || d > max) {
            throw new BadInputException("\"" + field + "\" must be a number above " + plain(above) + " and at most "
                    + plain(max) + ", got " + shown(v));
        }
        return d;
    }

    /** A string, or {@code dflt} when the field is absent. */
    static String text(Map<String, Object> request, String field, String dflt) {
        if (!request.containsKey(field)) {
            return dflt;
        }
        Object v = request.get(field);
        if (!(v instanceof String s)) {
            throw new BadInputException("\"" + field + "\" must be a string, got " + shown(v));
        }
        return s;
    }

    /** An object, or null when the field is absent. */
    @SuppressWarnings("unchecked")
    static Map<String, Object> object(Map<String, Object> request, String field, String example) {
        if (!request.containsKey(field)) {
            return null;
        }
        Object v = request.get(field);
        if (!(v instanceof Map)) {
            throw new BadInputException("\"" + field + "\" must be an object such as " + example + ", got " + shown(v));
        }
        return (Map<String, Object>) v;
    }

    /** An array, or null when the field is absent. */
    @SuppressWarnings("unchecked")
    static List<Object> array(Map<String, Object> request, String field, String example) {
        if (!request.containsKey(field)) {
            return null;
        }
        Object v = request.get(field);
        if (!(v instanceof List)) {
            throw new BadInputException("\"" + field + "\" must be an array such as " + example + ", got " + shown(v));
        }
        return (List<Object>) v;
    }

    /** A value as JSON for a message, cut to 60 characters. */
    static String shown(Object v) {
        String t = Json.writeReadable(v);
        if (t.length() <= 60) {
            return t;
        }
        // Not between the two halves of a character beyond U+FFFF.
        int cut = Character.isHighSurrogate(t.charAt(56)) ? 56 : 57;
        return t.substring(0, cut) + "...";
    }

    private static String plain(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }
}
