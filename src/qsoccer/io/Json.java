package qsoccer.io;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A strict reader and a writer of JSON (RFC 8259), for the {@code serve} protocol. A text reads
 * as a {@code Map<String, Object>} (members in their order), a {@code List<Object>}, a
 * {@code String}, a {@link BigDecimal} (exact: a seed of 19 digits stays what was sent),
 * {@code Boolean.TRUE}/{@code FALSE} or {@code null}. Anything outside the grammar (a trailing
 * comma, single quotes, a leading zero, NaN, a duplicate key, a bare control character in a
 * string, content after the value) is refused with a {@link BadInputException} that says where
 * and what. Written text is ASCII: every other character is written as a backslash-u escape.
 */
public final class Json {
    /** Nesting deeper than this is refused (a request is two levels deep; this guards the stack). */
    public static final int MAX_DEPTH = 64;

    private final CharSequence s;
    private int pos;

    private Json(CharSequence s) {
        this.s = s;
    }

    /** The value of one JSON text (surrounding white space allowed). */
    public static Object parse(CharSequence text) {
        Json p = new Json(text);
        p.space();
        Object v = p.value(0);
        p.space();
        if (p.pos < text.length()) {
            throw p.error("expected the end of the text after the value, found " + p.found());
        }
        return v;
    }

    private BadInputException error(String what) {
        return new BadInputException("malformed JSON at character " + (pos + 1) + ": " + what);
    }

    /** The character at the reading position, quoted for a message, or "the end". */
    private String found() {
        if (pos >= s.length()) {
            return "the end of the text";
        }
        char c = s.charAt(pos);
        return c < 0x20 || c > 0x7e ? String.format("character U+%04X", (int) c) : "\"" + c + "\"";
    }

    private void space() {
        while (pos < s.length()) {
            char c = s.charAt(pos);
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
                return;
            }
            pos++;
        }
    }

    private Object value(int depth) {
        if (pos >= s.length()) {
            throw error("expected a value, found the end of the text");
        }
        char c = s.charAt(pos);
        switch (c) {
            case '{':
                return object(depth + 1);
            case '[':
                return array(depth + 1);
            case '"':
                return string();
            case 't':
                word("true");
                return Boolean.TRUE;
            case 'f':
                word("false");
                return Boolean.FALSE;
            case 'n':
                word("null");
                return null;
            default:
                if (c == '-' || (c >= '0' && c <= '9')) {
                    return number();
                }
                throw error("expected a value (object, array, string, number, true, false or null), found " + found());
        }
    }

    private void word(String w) {
        if (pos + w.length() > s.length() || !s.subSequence(pos, pos + w.length()).toString().equals(w)) {
            throw error("expected a value (object, array, string, number, true, false or null), found " + found());
        }
        pos += w.length();
    }

    private Map<String, Object> object(int depth) {
        if (depth > MAX_DEPTH) {
            throw error("nested deeper than " + MAX_DEPTH + " levels");
        }
        pos++;
        Map<String, Object> m = new LinkedHashMap<>();
        space();
        if (pos < s.length() && s.charAt(pos) == '}') {
            pos++;
            return m;
        }
        while (true) {
            space();
            if (pos >= s.length() || s.charAt(pos) != '"') {
                throw error("expected a member name in double quotes, found " + found());
            }
            int at = pos;
            String key = string();
            if (m.containsKey(key)) {
                pos = at;
                throw error("the name \"" + key + "\" appears twice in one object");
            }
            space();
            if (pos >= s.length() || s.charAt(pos) != ':') {
                throw error("expected \":\" after the member name, found " + found());
            }
            pos++;
            space();
            m.put(key, value(depth));
            space();
            if (pos < s.length() && s.charAt(pos) == ',') {
                pos++;
                continue;
            }
            if (pos < s.length() && s.charAt(pos) == '}') {
                pos++;
                return m;
            }
            throw error("expected \",\" or \"}\" after a member, found " + found());
        }
    }

    private List<Object> array(int depth) {
        if (depth > MAX_DEPTH) {
            throw error("nested deeper than " + MAX_DEPTH + " levels");
        }
        pos++;
        List<Object> a = new ArrayList<>();
        space();
        if (pos < s.length() && s.charAt(pos) == ']') {
            pos++;
            return a;
        }
        while (true) {
            space();
            a.add(value(depth));
            space();
            if (pos < s.length() && s.charAt(pos) == ',') {
                pos++;
                continue;
            }
            if (pos < s.length() && s.charAt(pos) == ']') {
                pos++;
                return a;
            }
            throw error("expected \",\" or \"]\" after an element, found " + found());
        }
    }

    private String string() {
        pos++;
        StringBuilder b = null;
        int start = pos;
        while (true) {
            if (pos >= s.length()) {
                throw error("a string is not closed by a double quote");
            }
            char c = s.charAt(pos);
            if (c == '"') {
                String out = b == null ? s.subSequence(start, pos).toString() : b.append(s, start, pos).toString();
                pos++;
                return out;
            }
            if (c < 0x20) {
                throw error(String.format("a control character (U+%04X) inside a string must be escaped", (int) c));
            }
            if (c == '\\') {
                if (b == null) {
                    b = new StringBuilder();
                }
                b.append(s, start, pos);
                pos++;
                escape(b);
                start = pos;
                continue;
            }
            pos++;
        }
    }

    /** Appends the character(s) of the escape after a backslash (pos at its letter); leaves pos after it. */
    private void escape(StringBuilder b) {
        if (pos >= s.length()) {
            throw error("a string is not closed by a double quote");
        }
        char e = s.charAt(pos++);
        switch (e) {
            case '"' -> b.append('"');
            case '\\' -> b.append('\\');
            case '/' -> b.append('/');
            case 'b' -> b.append('\b');
            case 'f' -> b.append('\f');
            case 'n' -> b.append('\n');
            case 'r' -> b.append('\r');
            case 't' -> b.append('\t');
            case 'u' -> unicode(b);
            default -> {
                pos--;
                throw error("unknown escape \"\\" + e + "\" in a string");
            }
        }
    }

    /** A backslash-u escape, or a pair of them for a character beyond U+FFFF; a lone surrogate is refused. */
    private void unicode(StringBuilder b) {
        char c = hex4();
        if (Character.isLowSurrogate(c)) {
            pos -= 6;
            throw error("a \\u escape of a low surrogate without a high one before it");
        }
        if (Character.isHighSurrogate(c)) {
            if (pos + 1 < s.length() && s.charAt(pos) == '\\' && s.charAt(pos + 1) == 'u') {
                pos += 2;
                char low = hex4();
                if (Character.isLowSurrogate(low)) {
                    b.append(c).append(low);
                    return;
                }
                pos -= 6;
            }
            throw error("a \\u escape of a high surrogate must be followed by one of a low surrogate");
        }
        b.append(c);
    }

    private char hex4() {
        if (pos + 4 > s.length()) {
            throw error("a \\u escape needs four hex digits");
        }
        int v = 0;
        for (int k = 0; k < 4; k++) {
            int d = Character.digit(s.charAt(pos + k), 16);
            if (d < 0 || s.charAt(pos + k) > 0x7f) {
                throw error("a \\u escape needs four hex digits");
            }
            v = v * 16 + d;
        }
        pos += 4;
        return (char) v;
    }

    private BigDecimal number() {
        int start = pos;
        if (s.charAt(pos) == '-') {
            pos++;
        }
        if (pos < s.length() && s.charAt(pos) == '0') {
            pos++;
            if (pos < s.length() && isDigit(s.charAt(pos))) {
                throw error("a number may not start with 0 followed by digits");
            }
        } else if (!digits()) {
            throw error("expected digits in a number, found " + found());
        }
        boolean notInteger = false;
        if (pos < s.length() && s.charAt(pos) == '.') {
            notInteger = true;
            pos++;
            if (!digits()) {
                throw error("expected digits after the decimal point, found " + found());
            }
        }
        if (pos < s.length() && (s.charAt(pos) == 'e' || s.charAt(pos) == 'E')) {
            notInteger = true;
            pos++;
            if (pos < s.length() && (s.charAt(pos) == '+' || s.charAt(pos) == '-')) {
                pos++;
            }
            if (!digits()) {
                throw error("expected digits in the exponent, found " + found());
            }
        }
        int n = pos - start;
        if (n <= 18 && !notInteger) {
            // A plain integer, as most are (ids, shirt numbers): no text to cut out and convert.
            long v = 0;
            for (int k = s.charAt(start) == '-' ? start + 1 : start; k < pos; k++) {
                v = v * 10 + (s.charAt(k) - '0');
            }
            return BigDecimal.valueOf(s.charAt(start) == '-' ? -v : v);
        }
        String text = s.subSequence(start, pos).toString();
        try {
            return new BigDecimal(text);
        } catch (NumberFormatException | ArithmeticException e) {
            pos = start;
            throw error("the number " + text + " is out of range");
        }
    }

    private boolean digits() {
        int start = pos;
        while (pos < s.length() && isDigit(s.charAt(pos))) {
            pos++;
        }
        return pos > start;
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }

    /** The JSON text of a value: a Map with String keys, a List, a String, a Number, a Boolean or null. */
    public static String write(Object value) {
        StringBuilder b = new StringBuilder();
        write(b, value);
        return b.toString();
    }

    /** Appends the JSON text of a value (see {@link #write(Object)}). */
    public static void write(StringBuilder b, Object value) {
        write(b, value, true);
    }

    /**
     * The JSON text of a value with the characters beyond ASCII as they are, for quoting a
     * value inside a message (which is escaped as a whole when it is written).
     */
    public static String writeReadable(Object value) {
        StringBuilder b = new StringBuilder();
        write(b, value, false);
        return b.toString();
    }

    private static void write(StringBuilder b, Object value, boolean ascii) {
        if (value == null) {
            b.append("null");
        } else if (value instanceof String str) {
            string(b, str, ascii);
        } else if (value instanceof Boolean bool) {
            b.append(bool.booleanValue());
        } else if (value instanceof BigDecimal d) {
            b.append(d.toString());
        } else if (value instanceof Double || value instanceof Float) {
            double d = ((Number) value).doubleValue();
            if (!Double.isFinite(d)) {
                throw new IllegalArgumentException("JSON has no " + d);
            }
            b.append(d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d));
        } else if (value instanceof Number n) {
            b.append(n.longValue());
        } else if (value instanceof Map<?, ?> m) {
            b.append('{');
            boolean first = true;
            for (Map.Entry<?, ?> e : m.entrySet()) {
                if (!first) {
                    b.append(',');
                }
                first = false;
                string(b, (String) e.getKey(), ascii);
                b.append(':');
                write(b, e.getValue(), ascii);
            }
            b.append('}');
        } else if (value instanceof List<?> l) {
            b.append('[');
            for (int i = 0; i < l.size(); i++) {
                if (i > 0) {
                    b.append(',');
                }
                write(b, l.get(i), ascii);
            }
            b.append(']');
        } else {
            throw new IllegalArgumentException("not a JSON value: " + value.getClass().getName());
        }
    }

    /** Appends a string as a JSON string literal, in ASCII. */
    public static void string(StringBuilder b, String str) {
        string(b, str, true);
    }

    private static void string(StringBuilder b, String str, boolean ascii) {
        b.append('"');
        for (int i = 0; i < str.length(); i++) {
            char c = str.charAt(i);
            switch (c) {
                case '"' -> b.append("\\\"");
                case '\\' -> b.append("\\\\");
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                case '\b' -> b.append("\\b");
                case '\f' -> b.append("\\f");
                default -> {
                    if (c < 0x20 || c == 0x7f || (ascii && c > 0x7e)) {
                        b.append("\\u");
                        String h = Integer.toHexString(c);
                        for (int k = h.length(); k < 4; k++) {
                            b.append('0');
                        }
                        b.append(h);
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        b.append('"');
    }
}
