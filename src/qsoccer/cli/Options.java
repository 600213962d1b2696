package qsoccer.cli;

import java.io.IOException;
import java.math.BigInteger;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;
import qsoccer.match.Match;

/**
 * A command's parsed options: {@code --name value} pairs, {@code --flag}s and positional words.
 * Unknown options and bad values become one-line {@link BadInputException}s naming the option.
 */
final class Options {
    private final String command;
    private final Map<String, String> values = new HashMap<>();
    private final List<String> positional = new ArrayList<>();

    private Options(String command) {
        this.command = command;
    }

    /**
     * Parses arguments.
     *
     * @param valued option names (without dashes) that take a value
     * @param flags  option names that take none
     */
    static Options parse(String command, String[] args, Set<String> valued, Set<String> flags) {
        Options o = new Options(command);
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if (a.startsWith("--")) {
                String name = a.substring(2);
                String inline = null;
                int eq = name.indexOf('=');
                if (eq >= 0) {
                    inline = name.substring(eq + 1);
                    name = name.substring(0, eq);
                }
                if (flags.contains(name)) {
                    if (inline != null) {
                        throw new BadInputException("--" + name + " takes no value");
                    }
                    if (o.values.containsKey(name)) {
                        throw new BadInputException("--" + name + " is given twice");
                    }
                    o.values.put(name, "true");
                } else if (valued.contains(name)) {
                    String v = inline;
                    if (v == null) {
                        // A next word that is an option means this one's value was left out
                        // (no file, folder or number of ours starts with two dashes).
                        if (i + 1 >= args.length) {
                            throw new BadInputException("--" + name + " needs a value");
                        }
                        if (args[i + 1].startsWith("--")) {
                            throw new BadInputException("--" + name + " needs a value (got the option " + args[i + 1]
                                    + "; a value that starts with -- is written --" + name + "=VALUE)");
                        }
                        v = args[++i];
                    }
                    if (o.values.containsKey(name)) {
                        throw new BadInputException("--" + name + " is given twice");
                    }
                    o.values.put(name, v);
                } else {
                    throw new BadInputException("unknown option " + a.split("=", 2)[0]
                            + " (see " + command + " --help)");
                }
            } else {
                o.positional.add(a);
            }
        }
        return o;
    }

    boolean has(String name) {
        return values.containsKey(name);
    }

    String string(String name, String dflt) {
        return values.getOrDefault(name, dflt);
    }

    boolean flag(String name) {
        return values.containsKey(name);
    }

    List<String> positional() {
        return positional;
    }

    /**
     * A whole number in [min, max]. One too large for any range (a 20-digit seed) is still a
     * whole number, and is refused as out of range, not as no number.
     */
    long integer(String name, long dflt, long min, long max) {
        String v = values.get(name);
        if (v == null) {
            return dflt;
        }
        String t = v.trim();
        BigInteger n;
        try {
            n = Numbers.whole(t);
        } catch (NumberFormatException e) {
            throw new BadInputException("--" + name + ": expected a whole number, got \"" + v + "\"");
        }
        if (n.compareTo(BigInteger.valueOf(min)) < 0 || n.compareTo(BigInteger.valueOf(max)) > 0) {
            throw new BadInputException("--" + name + ": " + t + " is out of range (" + min + " to " + max + ")");
        }
        return n.longValueExact();
    }

    /** A finite number in (0, max]. */
    double positive(String name, double dflt, double max) {
        String v = values.get(name);
        if (v == null) {
            return dflt;
        }
        double d;
        try {
            d = Numbers.decimal(v.trim());
        } catch (NumberFormatException e) {
            throw new BadInputException("--" + name + ": expected a number, got \"" + v + "\"");
        }
        if (!(d > 0) || d > max || Double.isNaN(d)) {
            throw new BadInputException("--" + name + ": must be above 0 and at most " + max + ", got " + v);
        }
        return d;
    }

    /**
     * A path the user typed, for the option or argument {@code what} (say {@code "--out"}): text
     * this system cannot name a file by (a NUL, or characters outside its file-name encoding, such
     * as an accented letter under {@code LC_ALL=C}) is the user's error, not an internal one.
     */
    static Path path(String what, String text) {
        try {
            return Path.of(text);
        } catch (java.nio.file.InvalidPathException e) {
            throw new BadInputException(what + ": not a usable file name here: \"" + text + "\" (" + e.getReason() + ")");
        }
    }

    /** A folder path (it need not exist yet); an empty one is refused rather than taken for the current folder. */
    Path folder(String name, String dflt) {
        String v = values.getOrDefault(name, dflt);
        if (v.isBlank()) {
            throw new BadInputException("--" + name + ": empty folder name");
        }
        return path("--" + name, v);
    }

    /**
     * Simulated minutes, in (0, 1000], and at least one time step of the match: a shorter match
     * would end before anyone moved.
     */
    double minutes(double dflt) {
        double m = positive("minutes", dflt, 1000);
        if (m * 60 < Match.DT) {
            throw new BadInputException("--minutes: must be at least one time step of the match ("
                    + Match.DT + " s), got " + values.get("minutes"));
        }
        return m;
    }

    /**
     * An output file path which is not a folder and can be written (checked now, so that a long
     * command does not find out at its end); missing folders on the way are made when it is written.
     */
    Path outputFile(String name) {
        String v = values.get(name);
        if (v == null) {
            return null;
        }
        if (v.isBlank()) {
            throw new BadInputException("--" + name + ": empty file name");
        }
        Path p = path("--" + name, v);
        try {
            AtomicFiles.checkWritable(p);
        } catch (BadInputException e) {
            throw new BadInputException("--" + name + ": " + e.getMessage());
        }
        return p;
    }

    /**
     * Runs the write of the output file of option {@code name}, naming the option in the one
     * line a failed write gives (the early check in {@link #outputFile} cannot foresee every
     * failure, for instance a file in {@code /proc}).
     */
    static void writing(String name, Runnable write) {
        try {
            write.run();
        } catch (BadInputException e) {
            throw new BadInputException("--" + name + ": " + e.getMessage());
        }
    }

    /**
     * Refuses an output file that is also another file of the command ({@code otherName} says
     * which), since writing it would destroy the other.
     */
    static void notSameFile(String option, Path out, String otherName, Path other) {
        if (out == null || other == null) {
            return;
        }
        boolean same = writtenFile(out).equals(writtenFile(other));
        if (!same && Files.exists(out) && Files.exists(other)) {
            try {
                same = Files.isSameFile(out, other);
            } catch (IOException e) {
                // Not comparable here: the writer reports any real problem.
            }
        }
        if (same) {
            throw new BadInputException("--" + option + ": " + out + " is also " + otherName);
        }
    }

    /**
     * The file a write to {@code p} replaces or creates, as the system resolves it: links
     * followed, even one to a file not there yet, and the folder's real path.
     */
    static Path writtenFile(Path p) {
        Path abs = p.toAbsolutePath();
        try {
            Path linked = AtomicFiles.followLinks(abs);
            abs = linked == null ? abs : linked;
            Path parent = abs.getParent();
            if (parent != null && Files.isDirectory(parent)) {
                abs = parent.toRealPath().resolve(abs.getFileName());
            }
        } catch (IOException e) {
            // Not resolvable now: compared as written; the writer reports any real problem.
        }
        return abs.normalize();
    }

    /**
     * Refuses an output file inside a folder the command reads ({@code what} says which, e.g. a
     * model folder): writing there could replace one of its files, and a model folder holds
     * nothing but its own.
     */
    static void notInside(String option, Path out, String what, Path folder) {
        if (out == null || folder == null) {
            return;
        }
        Path f = folder.toAbsolutePath().normalize();
        Path o = out.toAbsolutePath().normalize();
        boolean inside = o.startsWith(f);
        if (!inside && Files.isDirectory(folder) && o.getParent() != null && Files.isDirectory(o.getParent())) {
            try {
                inside = o.getParent().toRealPath().startsWith(folder.toRealPath());
            } catch (IOException e) {
                // Not comparable here: the writer reports any real problem.
            }
        }
        if (inside) {
            throw new BadInputException("--" + option + ": " + out + " is inside " + what + " " + folder);
        }
    }

    /** Refuses positional words where a command takes none. */
    void noPositional() {
        if (!positional.isEmpty()) {
            throw new BadInputException("unexpected argument \"" + positional.get(0)
                    + "\" (see " + command + " --help)");
        }
    }
}
