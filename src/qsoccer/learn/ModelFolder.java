package qsoccer.learn;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Properties;
import java.util.stream.Stream;

import qsoccer.action.Action;
import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.knowledge.ExperienceFile;
import qsoccer.match.TeamSheet;
import qsoccer.nn.NetworkFile;
import qsoccer.perception.Inputs;

/**
 * A trained team on disk (SPEC Files, Model): {@code manifest.properties}, one
 * {@code experience-<number>.csv} per learner and, with the network switch, one
 * {@code network-<number>.txt}. A save writes the whole model into a hidden sibling folder and
 * then swaps it in by renaming, so an interrupted save leaves the old model or the new one, never
 * old and new files side by side (see {@link #save}).
 */
public final class ModelFolder {
    /** The manifest's format version this qsoccer writes and reads. */
    public static final int FORMAT_VERSION = 1;
    public static final String MANIFEST = "manifest.properties";

    private ModelFolder() {}

    /**
     * Writes the team into {@code dir}, replacing the model there (created if needed). The files
     * go into the hidden sibling {@code .<name>.saving}; then an existing {@code dir} is renamed
     * to {@code .<name>.old}, the new folder renamed to {@code dir}, and the old one deleted. A
     * run stopped between the two renames leaves a complete model in {@code .<name>.saving},
     * which {@link #recover} (called by {@link #load}) moves into place.
     */
    public static void save(LearningTeam team, Path dir) {
        Path abs = dir.toAbsolutePath().normalize();
        Path saving = sibling(abs, "saving");
        Path old = sibling(abs, "old");
        try {
            deleteTree(saving);
            Files.createDirectories(saving);
        } catch (IOException e) {
            throw new BadInputException("cannot create model folder " + saving + ": " + AtomicFiles.describe(e));
        }
        writeInto(team, saving);
        try {
            if (Files.exists(abs)) {
                deleteTree(old);
                Files.move(abs, old, StandardCopyOption.ATOMIC_MOVE);
            }
            Files.move(saving, abs, StandardCopyOption.ATOMIC_MOVE);
            deleteTree(old);
        } catch (IOException e) {
            throw new BadInputException("cannot save model folder " + dir + ": " + AtomicFiles.describe(e));
        }
    }

    /**
     * Finishes a save that stopped between its two renames: when {@code dir} is missing and its
     * {@code .<name>.saving} sibling holds a complete model (a manifest), moves it into place.
     */
    public static void recover(Path dir) {
        Path abs = dir.toAbsolutePath().normalize();
        Path saving = sibling(abs, "saving");
        if (Files.exists(abs) || !Files.isRegularFile(saving.resolve(MANIFEST))) {
            return;
        }
        try {
            Files.move(saving, abs, StandardCopyOption.ATOMIC_MOVE);
            deleteTree(sibling(abs, "old"));
        } catch (IOException e) {
            throw new BadInputException("cannot finish the interrupted save of model folder " + dir + ": "
                    + AtomicFiles.describe(e));
        }
    }

    private static Path sibling(Path abs, String what) {
        Path parent = abs.getParent();
        String name = "." + abs.getFileName() + "." + what;
        return parent == null ? Path.of(name) : parent.resolve(name);
    }

    private static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p, LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        if (Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
            try (Stream<Path> children = Files.list(p)) {
                for (Path c : (Iterable<Path>) children::iterator) {
                    deleteTree(c);
                }
            }
        }
        Files.delete(p);
    }

    private static void writeInto(LearningTeam team, Path dir) {
        List<String> numbers = new ArrayList<>();
        for (Learner l : team.learners()) {
            numbers.add(Integer.toString(l.number));
            ExperienceFile.write(l.table, dir.resolve(ExperienceFile.fileName(l.number)));
            Path net = dir.resolve(networkFile(l.number));
            if (team.variant().network() && l.network != null) {
                NetworkFile.write(l.network, net);
            }
        }
        Variant v = team.variant();
        StringBuilder m = new StringBuilder();
        m.append("# qsoccer model\n");
        m.append("format_version=").append(FORMAT_VERSION).append('\n');
        m.append("variant=").append(v.name()).append('\n');
        m.append("decompose=").append(v.decompose()).append('\n');
        m.append("transfer=").append(v.transfer()).append('\n');
        m.append("network=").append(v.network()).append('\n');
        m.append("seed=").append(team.seed()).append('\n');
        m.append("matches_trained=").append(team.matchesTrained()).append('\n');
        m.append("mae=").append(format(team.mae())).append('\n');
        m.append("agreement=").append(format(team.agreement())).append('\n');
        m.append("knowledge=").append(team.knowledge()).append('\n');
        m.append("training_set=").append(team.trainingSetSize()).append('\n');
        m.append("players=").append(String.join(",", numbers)).append('\n');
        AtomicFiles.writeText(dir.resolve(MANIFEST), w -> w.append(m));
    }

    static String networkFile(int number) {
        return "network-" + number + ".txt";
    }

    private static String format(double d) {
        return Double.isNaN(d) ? "" : String.format(Locale.ROOT, "%.6f", d);
    }

    /** Reads a model saved by {@link #save} for a team of this sheet; every problem is one line. */
    public static LearningTeam load(Path dir, TeamSheet sheet) {
        recover(dir);
        if (Files.isRegularFile(dir)) {
            throw new BadInputException(dir + " is a file, not a model folder");
        }
        if (!Files.isDirectory(dir)) {
            throw new BadInputException("model folder " + dir + " does not exist");
        }
        Path manifest = dir.resolve(MANIFEST);
        if (!Files.isRegularFile(manifest)) {
            throw new BadInputException(dir + " is not a model folder (no " + MANIFEST + ")");
        }
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(manifest, StandardCharsets.UTF_8)) {
            p.load(r);
        } catch (IOException | IllegalArgumentException e) {
            throw new BadInputException(manifest + ": cannot read: " + e.getMessage());
        }
        int version = intValue(p, manifest, "format_version");
        if (version > FORMAT_VERSION) {
            throw new BadInputException(manifest + ": format version " + version + " is newer than this qsoccer reads ("
                    + FORMAT_VERSION + ")");
        }
        if (version < 1) {
            throw new BadInputException(manifest + ": bad format_version " + version);
        }
        Variant v = new Variant(bool(p, manifest, "decompose"), bool(p, manifest, "transfer"),
                bool(p, manifest, "network"));
        String named = required(p, manifest, "variant");
        Variant byName;
        try {
            byName = Variant.parse(named);
        } catch (BadInputException e) {
            throw new BadInputException(manifest + ": " + e.getMessage());
        }
        if (!byName.equals(v)) {
            throw new BadInputException(manifest + ": variant " + named + " does not match decompose=" + v.decompose()
                    + ", transfer=" + v.transfer() + ", network=" + v.network());
        }
        nonNegative(p, manifest, "knowledge");
        nonNegative(p, manifest, "training_set");
        share(p, manifest, "mae");
        share(p, manifest, "agreement");
        long seed = longValue(p, manifest, "seed");
        int matches = intValue(p, manifest, "matches_trained");
        if (matches < 0) {
            throw new BadInputException(manifest + ": matches_trained must not be negative, got " + matches);
        }
        LearningTeam team = new LearningTeam(v, sheet, seed);
        team.setMatchesTrained(matches);
        String players = required(p, manifest, "players");
        List<String> expected = new ArrayList<>();
        for (Learner l : team.learners()) {
            expected.add(Integer.toString(l.number));
        }
        if (!String.join(",", expected).equals(players.trim())) {
            throw new BadInputException(manifest + ": players " + players + " do not match the team sheet's outfield "
                    + String.join(",", expected));
        }
        for (Learner l : team.learners()) {
            Path exp = dir.resolve(ExperienceFile.fileName(l.number));
            l.table = ExperienceFile.read(exp);
            checkLegal(l.table, exp);
            if (v.network()) {
                Path net = dir.resolve(networkFile(l.number));
                if (Files.exists(net) || matches > 0) {
                    l.network = NetworkFile.read(net, Inputs.COUNT, LearningTeam.HIDDEN, Action.COUNT);
                }
            }
        }
        team.restoreRoleBases();
        team.restoreMetrics(doubleValue(p, "mae"), doubleValue(p, "agreement"));
        return team;
    }

    /** Play only ever records legal actions: a row with an illegal one was edited by hand. */
    private static void checkLegal(qsoccer.knowledge.QTable table, Path file) {
        table.forEach((in, a, f, q) -> {
            if (!Action.of(a).legal(Inputs.get(in, Inputs.I_HAVE_BALL))) {
                throw new BadInputException(file + ": action " + a + " is not legal for inputs "
                        + Inputs.toString(in) + " (input 3, I have ball, is " + (Inputs.get(in, 3) ? 1 : 0) + ")");
            }
        });
    }

    /** An optional count (the manifest's knowledge and training-set size): a whole number, not negative. */
    private static void nonNegative(Properties p, Path file, String key) {
        if (p.getProperty(key) != null && longValue(p, file, key) < 0) {
            throw new BadInputException(file + ": " + key + " must not be negative, got " + p.getProperty(key).trim());
        }
    }

    /** An optional share (MAE, agreement): empty, or a number from 0 to 1. */
    private static void share(Properties p, Path file, String key) {
        String s = p.getProperty(key, "").trim();
        if (s.isEmpty()) {
            return;
        }
        double d;
        try {
            d = Double.parseDouble(s);
        } catch (NumberFormatException e) {
            throw new BadInputException(file + ": " + key + " must be a number from 0 to 1, got \"" + s + "\"");
        }
        if (!(d >= 0 && d <= 1)) {
            throw new BadInputException(file + ": " + key + " must be a number from 0 to 1, got " + s);
        }
    }

    private static String required(Properties p, Path file, String key) {
        String s = p.getProperty(key);
        if (s == null) {
            throw new BadInputException(file + ": missing " + key);
        }
        return s.trim();
    }

    private static int intValue(Properties p, Path file, String key) {
        long v = longValue(p, file, key);
        if (v < Integer.MIN_VALUE || v > Integer.MAX_VALUE) {
            throw new BadInputException(file + ": " + key + " is out of range: " + v);
        }
        return (int) v;
    }

    private static long longValue(Properties p, Path file, String key) {
        String s = required(p, file, key);
        try {
            return Long.parseLong(s);
        } catch (NumberFormatException e) {
            throw new BadInputException(file + ": " + key + " must be a whole number, got \"" + s + "\"");
        }
    }

    private static boolean bool(Properties p, Path file, String key) {
        String s = required(p, file, key);
        if (s.equals("true")) {
            return true;
        }
        if (s.equals("false")) {
            return false;
        }
        throw new BadInputException(file + ": " + key + " must be true or false, got \"" + s + "\"");
    }

    private static double doubleValue(Properties p, String key) {
        String s = p.getProperty(key, "").trim();
        if (s.isEmpty()) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }
}
