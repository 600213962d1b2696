package qsoccer.experiment;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;
import qsoccer.policy.Lineups;

/**
 * The arguments an output folder records ({@code experiment.properties}) set against this run's:
 * a resumed run must be the same experiment.
 */
final class RecordedArguments {
    private RecordedArguments() {}

    /**
     * Refuses a folder whose recorded arguments differ from this run's, naming the first that
     * differs, or whose record is damaged; accepts one that differs only in how a number is
     * written (a hand-edited {@code minutes=1} for {@code 1.0}).
     */
    static void requireSame(Path out, Path args, String text, String want) {
        String have = normalized(text);
        if (have.equals(want)) {
            return;
        }
        Map<String, String> wanted = keyValues(want);
        Map<String, String> had = keyValues(have);
        if (had != null) {
            // Folders written before these arguments existed ran with their defaults.
            had.putIfAbsent("opponent", ExperimentConfig.DEFAULT_OPPONENT);
            had.putIfAbsent("ladder", "false");
            // A whole experiment records no shard.
            had.putIfAbsent("shard", "none");
        }
        wanted.putIfAbsent("shard", "none");
        String damaged = !have.startsWith("# qsoccer experiment\n") ? "its first line is not \"# qsoccer experiment\""
                : had == null ? "a line is not key=value"
                : !had.keySet().equals(wanted.keySet()) ? "it has the keys " + had.keySet() + ", expected " + wanted.keySet()
                : null;
        if (damaged == null) {
            for (Map.Entry<String, String> e : wanted.entrySet()) {
                String key = e.getKey();
                String there = had.get(key);
                Object a = argumentValue(key, there);
                if (a == null) {
                    damaged = key + "=" + there + " is not a valid value";
                    break;
                }
                if (!a.equals(argumentValue(key, e.getValue()))) {
                    throw new BadInputException("--out: " + out + " holds results of other arguments (" + key + "="
                            + there + " there, " + e.getValue() + " here; see " + args
                            + "); use another --out, or delete the folder to start again");
                }
            }
        }
        if (damaged != null) {
            throw new BadInputException("--out: " + args + " is damaged (" + damaged
                    + "); delete the folder to start again");
        }
    }

    /**
     * The text as an editor may have left it, put back as written: without a byte-order mark,
     * with Unix line ends, and without blank lines at the end.
     */
    static String normalized(String text) {
        String t = text.startsWith("\uFEFF") ? text.substring(1) : text;
        t = t.replace("\r\n", "\n");
        int end = t.length();
        while (end > 0 && Character.isWhitespace(t.charAt(end - 1))) {
            end--;
        }
        return t.substring(0, end) + "\n";
    }

    /** The {@code key=value} lines after the first (blank and {@code #} lines skipped), or null if a line is neither. */
    private static Map<String, String> keyValues(String text) {
        Map<String, String> m = new LinkedHashMap<>();
        String[] lines = text.split("\n", -1);
        for (int i = 1; i < lines.length; i++) {
            String line = lines[i];
            if (line.isBlank() || line.startsWith("#")) {
                continue;
            }
            int eq = line.indexOf('=');
            if (eq <= 0 || m.put(line.substring(0, eq), line.substring(eq + 1)) != null) {
                return null;
            }
        }
        return m;
    }

    /** A recorded opponent in canonical form ({@code rule:hard} is {@code rule}); null if it is none. */
    private static String opponent(String v) {
        try {
            return Lineups.canonical(v.strip());
        } catch (BadInputException e) {
            return null;
        }
    }

    /** A recorded argument as a comparable value: a number for the numeric keys; null if malformed. */
    private static Object argumentValue(String key, String v) {
        try {
            return switch (key) {
                case "variants", "shard" -> v;
                case "opponent" -> opponent(v);
                case "ladder" -> v.equals("true") || v.equals("false") ? v : null;
                case "minutes" -> Double.valueOf(Numbers.decimal(v.strip()) + 0.0);
                default -> Long.valueOf(Long.parseLong(v.strip()));
            };
        } catch (NumberFormatException e) {
            return null;
        }
    }
}
