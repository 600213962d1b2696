package qsoccer.learn;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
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
import qsoccer.io.FolderLock;
import qsoccer.io.Numbers;
import qsoccer.knowledge.ExperienceFile;
import qsoccer.match.TeamSheet;
import qsoccer.nn.NetworkFile;
import qsoccer.perception.Inputs;

/**
 * A trained team on disk (SPEC Files, Model): {@code manifest.properties}, one
 * {@code experience-<number>.csv} per learner and, with the network switch, one
 * {@code network-<number>.txt}. A save replaces the model as a whole through a journal inside the
 * folder, so an interrupted save leaves the old model or the new one, never old and new files
 * side by side (see {@link #save}); other files in the folder are left alone.
 */
public final class ModelFolder {
    /** The manifest's format version this qsoccer writes and reads. */
    public static final int FORMAT_VERSION = 1;
    public static final String MANIFEST = "manifest.properties";

    private ModelFolder() {}

    /** The journal of a save under way: written once all new files are in place, its commit point. */
    static final String JOURNAL = ".save-journal";
    private static final String NEW = ".new";

    /**
     * Writes the team into {@code dir}, replacing the model there (created if needed). Each new
     * file is first written beside its final name as {@code .<name>.new}; then the journal
     * {@code .save-journal} lists the files to move into place and the old model files to delete
     * (a network file the new model lacks); then the moves and deletions run and the journal
     * goes. Stopped before the journal exists, the old model is intact (the next save clears the
     * leftover {@code .new} files); stopped after, {@link #recover} (run by every load) finishes
     * the moves. One save at a time per folder.
     */
    public static void save(LearningTeam team, Path dir) {
        team.finishRetraining();
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new BadInputException("cannot create model folder " + dir + ": " + AtomicFiles.describe(e));
        }
        recover(dir);
        List<String> put;
        try {
            put = writeInto(team, dir);
        } catch (RuntimeException e) {
            // A disk that filled up: leave the folder as it was (the old model, or nothing), not
            // strewn with half a new one.
            try {
                clearUnfinished(dir);
            } catch (BadInputException ignored) {
                // The first failure is the one to report.
            }
            throw e;
        }
        List<String> delete = new ArrayList<>();
        try (Stream<Path> entries = Files.list(dir)) {
            for (Path e : (Iterable<Path>) entries::iterator) {
                String name = e.getFileName().toString();
                if (isModelFile(name) && !put.contains(name)) {
                    delete.add(name);
                }
            }
        } catch (IOException e) {
            throw new BadInputException("cannot read model folder " + dir + ": " + AtomicFiles.describe(e));
        }
        StringBuilder journal = new StringBuilder();
        for (String name : put) {
            journal.append("put ").append(name).append('\n');
        }
        for (String name : delete) {
            journal.append("delete ").append(name).append('\n');
        }
        AtomicFiles.writeText(dir.resolve(JOURNAL), w -> w.append(journal));
        recover(dir);
    }

    /** Whether a file name is one of a model's own (the manifest, an experience or network file). */
    static boolean isModelFile(String name) {
        return name.equals(MANIFEST) || name.matches("experience-\\d+\\.csv") || name.matches("network-\\d+\\.txt");
    }

    /**
     * Finishes a save whose journal was written: moves each new file into place (one already
     * moved is skipped, so a second run, or another process's, does no harm), deletes the old
     * files the journal names, then the journal. Without a journal there is nothing to finish.
     */
    public static void recover(Path dir) {
        Path journal = dir.resolve(JOURNAL);
        if (!Files.isRegularFile(journal)) {
            return;
        }
        List<String> lines;
        try {
            lines = Files.readAllLines(journal, StandardCharsets.UTF_8);
        } catch (java.nio.file.NoSuchFileException e) {
            return; // finished meanwhile by the process that saved
        } catch (IOException e) {
            throw new BadInputException("cannot read " + journal + ": " + AtomicFiles.describe(e));
        }
        // Checked whole before anything moves: a journal edited by hand must not move or delete
        // anything but this folder's own model files.
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            String name = line.startsWith("put ") ? line.substring(4)
                    : line.startsWith("delete ") ? line.substring(7) : null;
            if (name == null || !isModelFile(name)) {
                throw new BadInputException(journal + ":" + (i + 1) + ": not a save journal line (put or delete of"
                        + " a model file); delete the journal if no save is under way");
            }
        }
        try {
            for (String line : lines) {
                if (line.startsWith("put ")) {
                    String name = line.substring(4);
                    Path from = dir.resolve("." + name + NEW);
                    try {
                        Files.move(from, dir.resolve(name), StandardCopyOption.ATOMIC_MOVE,
                                StandardCopyOption.REPLACE_EXISTING);
                    } catch (java.nio.file.NoSuchFileException e) {
                        // Moved already: by an earlier run of this, or by another process's.
                    }
                } else {
                    Files.deleteIfExists(dir.resolve(line.substring(7)));
                }
            }
            Files.deleteIfExists(journal);
        } catch (IOException e) {
            throw new BadInputException("cannot finish the save recorded in " + journal + ": " + AtomicFiles.describe(e));
        }
    }

    /**
     * Whether {@code dir} holds anything but the leftover {@code .new} files of a save that
     * stopped before its journal (which the next save clears): what makes a folder without a
     * manifest no place for a new model.
     */
    public static boolean holdsOtherFiles(Path dir) {
        if (!Files.isDirectory(dir)) {
            return false;
        }
        try (Stream<Path> entries = Files.list(dir)) {
            return entries.anyMatch(e -> !isLeftover(e.getFileName().toString()) && !FolderLock.isLockFile(e));
        } catch (IOException e) {
            throw new BadInputException("cannot read model folder " + dir + ": " + AtomicFiles.describe(e));
        }
    }

    // A save's .new file, or the temporary file of a write of one killed before its rename.
    private static boolean isLeftover(String name) {
        return isNewFile(name) || isTemporaryOfNewFile(name);
    }

    private static boolean isNewFile(String name) {
        return name.startsWith(".") && name.endsWith(NEW) && isModelFile(name.substring(1, name.length() - NEW.length()));
    }

    private static boolean isTemporaryOfNewFile(String name) {
        int end = name.indexOf(NEW) + NEW.length();
        if (end <= NEW.length() + 1) {
            return false;
        }
        String target = name.substring(1, end);
        return isNewFile(target) && AtomicFiles.isTemporaryOf(name, target);
    }

    /** Removes the {@code .new} files of a save that stopped before its journal, and their temporary files. */
    private static void clearUnfinished(Path dir) {
        try (Stream<Path> entries = Files.list(dir)) {
            for (Path e : (Iterable<Path>) entries::iterator) {
                if (isLeftover(e.getFileName().toString())) {
                    Files.deleteIfExists(e);
                }
            }
        } catch (IOException e) {
            throw new BadInputException("cannot clear model folder " + dir + ": " + AtomicFiles.describe(e));
        }
    }

    /** Writes every file of the model as {@code .<name>.new} in dir; returns the final names. */
    private static List<String> writeInto(LearningTeam team, Path dir) {
        clearUnfinished(dir);
        List<String> names = new ArrayList<>();
        List<String> numbers = new ArrayList<>();
        for (Learner l : team.learners()) {
            numbers.add(Integer.toString(l.number));
            String exp = ExperienceFile.fileName(l.number);
            ExperienceFile.write(l.table, dir.resolve("." + exp + NEW));
            names.add(exp);
            if (team.variant().network() && l.network != null) {
                String net = networkFile(l.number);
                NetworkFile.write(l.network, dir.resolve("." + net + NEW));
                names.add(net);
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
        if (!v.thesisOnly()) {
            // qsoccer's extensions; a thesis variant's manifest stays as it was, and one without
            // these keys (written before them) reads them as off.
            for (String s : Variant.SWITCHES.subList(3, Variant.SWITCHES.size())) {
                m.append(s).append('=').append(v.has(s)).append('\n');
            }
        }
        m.append("seed=").append(team.seed()).append('\n');
        m.append("matches_trained=").append(team.matchesTrained()).append('\n');
        m.append("mae=").append(format(team.mae())).append('\n');
        m.append("agreement=").append(format(team.agreement())).append('\n');
        m.append("knowledge=").append(team.knowledge()).append('\n');
        m.append("training_set=").append(team.trainingSetSize()).append('\n');
        m.append("players=").append(String.join(",", numbers)).append('\n');
        AtomicFiles.writeText(dir.resolve("." + MANIFEST + NEW), w -> w.append(m));
        names.add(MANIFEST);
        return names;
    }

    static String networkFile(int number) {
        return "network-" + number + ".txt";
    }

    private static String format(double d) {
        return Double.isNaN(d) ? "" : String.format(Locale.ROOT, "%.6f", d);
    }

    /**
     * The manifest's keys and values, refused in one line if the file is empty, cut short, not
     * readable or names a key twice.
     */
    private static Properties readManifest(Path manifest) {
        // A key given twice (a hand edit appended below the old line) is refused, not read as the
        // last one: which of the two the user meant cannot be told.
        Properties p = new Properties() {
            private static final long serialVersionUID = 1L;

            @Override
            public synchronized Object put(Object key, Object value) {
                Object old = super.put(key, value);
                if (old != null) {
                    throw new BadInputException(manifest + ": " + key + " is given twice");
                }
                return null;
            }
        };
        try {
            String text = Files.readString(manifest, StandardCharsets.UTF_8);
            if (text.isEmpty()) {
                throw new BadInputException(manifest + ": empty");
            }
            if (!text.endsWith("\n")) {
                throw new BadInputException(manifest + ": truncated (its last line has no line end)");
            }
            p.load(new StringReader(text));
        } catch (IOException e) {
            throw new BadInputException(manifest + ": cannot read: " + AtomicFiles.describe(e));
        } catch (IllegalArgumentException e) {
            // Properties.load: a malformed \\uXXXX escape.
            throw new BadInputException(manifest + ": cannot read: " + e.getMessage());
        }
        return p;
    }

    /** What a saved model's manifest says of it, read without its experience or its networks. */
    public record Header(String variant, long seed, int matchesTrained) {}

    /**
     * The header of the model in {@code dir}: cheap, for a caller that only needs to know which
     * model is there (an experiment deciding whether a job is done); null when the folder holds
     * no manifest or one that does not read.
     */
    public static Header header(Path dir) {
        Path manifest = dir.resolve(MANIFEST);
        if (!Files.isRegularFile(manifest)) {
            return null;
        }
        try {
            Properties p = readManifest(manifest);
            return new Header(required(p, manifest, "variant"), longValue(p, manifest, "seed"),
                    intValue(p, manifest, "matches_trained"));
        } catch (BadInputException e) {
            return null;
        }
    }

    /**
     * Reads a model saved by {@link #save} for a team of this sheet; every problem is one line.
     * Another process may be saving into the folder meanwhile (a train beside a match that plays
     * its model): a read that saw a journal or the manifest change under it is read again, so
     * the team is one whole model, never a mix of two.
     */
    public static LearningTeam load(Path dir, TeamSheet sheet) {
        for (int attempt = 1; ; attempt++) {
            recover(dir);
            byte[] before = manifestBytes(dir);
            LearningTeam team;
            try {
                team = read(dir, sheet);
            } catch (BadInputException e) {
                if (attempt < LOAD_ATTEMPTS && changedSince(dir, before)) {
                    pause(attempt);
                    continue;
                }
                throw e;
            }
            if (!changedSince(dir, before)) {
                return team;
            }
            if (attempt == LOAD_ATTEMPTS) {
                throw new BadInputException("model folder " + dir + " kept changing while it was read (a save under"
                        + " way?); try again when it ends");
            }
            pause(attempt);
        }
    }

    // Gives a save under way time to end: 2, 4, 8 ... ms, at most 100 (about 1.5 s in all).
    private static void pause(int attempt) {
        try {
            Thread.sleep(Math.min(100, 1L << attempt));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new BadInputException("interrupted while reading a model folder");
        }
    }

    /** Reads of a folder that changed under them before a load gives up. */
    private static final int LOAD_ATTEMPTS = 20;

    private static byte[] manifestBytes(Path dir) {
        try {
            return Files.readAllBytes(dir.resolve(MANIFEST));
        } catch (IOException e) {
            return null;
        }
    }

    // A save's journal is written before its first move and deleted after its last, and a save
    // writes a manifest that differs from the one it replaces: a train or an experiment block
    // saves once its matches are added to matches_trained. Two saves during one read that put
    // back the very manifest read first would go unseen; no command saves so.
    private static boolean changedSince(Path dir, byte[] manifest) {
        return Files.exists(dir.resolve(JOURNAL)) || !java.util.Arrays.equals(manifest, manifestBytes(dir));
    }

    private static LearningTeam read(Path dir, TeamSheet sheet) {
        if (Files.isRegularFile(dir)) {
            throw new BadInputException(dir + " is a file, not a model folder");
        }
        if (!Files.isDirectory(dir)) {
            throw new BadInputException("model folder " + dir + " does not exist");
        }
        // A folder that cannot be listed hides its manifest: say so, not that it has none.
        if (!Files.isReadable(dir) || !Files.isExecutable(dir)) {
            throw new BadInputException("cannot read model folder " + dir + ": permission denied");
        }
        Path manifest = dir.resolve(MANIFEST);
        if (!Files.isRegularFile(manifest)) {
            throw new BadInputException(dir + " is not a model folder (no " + MANIFEST + ")");
        }
        Properties p = readManifest(manifest);
        int version = intValue(p, manifest, "format_version");
        if (version > FORMAT_VERSION) {
            throw new BadInputException(manifest + ": format version " + version + " is newer than this qsoccer reads ("
                    + FORMAT_VERSION + ")");
        }
        if (version < 1) {
            throw new BadInputException(manifest + ": bad format_version " + version);
        }
        Variant v = new Variant(bool(p, manifest, "decompose"), bool(p, manifest, "transfer"),
                bool(p, manifest, "network"), optionalBool(p, manifest, "observe"),
                optionalBool(p, manifest, "evidence"), optionalBool(p, manifest, "credit"),
                optionalBool(p, manifest, "explore"), optionalBool(p, manifest, "teacher"));
        String named = required(p, manifest, "variant");
        Variant byName;
        try {
            byName = Variant.parse(named);
        } catch (BadInputException e) {
            throw new BadInputException(manifest + ": " + e.getMessage());
        }
        if (!byName.equals(v)) {
            StringBuilder more = new StringBuilder();
            for (String s : Variant.SWITCHES.subList(3, Variant.SWITCHES.size())) {
                if (v.has(s) || byName.has(s)) {
                    more.append(", ").append(s).append('=').append(v.has(s));
                }
            }
            throw new BadInputException(manifest + ": variant " + named + " does not match decompose=" + v.decompose()
                    + ", transfer=" + v.transfer() + ", network=" + v.network() + more);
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
                // A learner has a network once he has experience: his training set was not empty
                // at the last retraining. A team that earned no reward yet has neither.
                if (Files.exists(net) || l.table.size() > 0) {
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
            d = Numbers.decimal(s);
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

    /** A switch that manifests written before it do not hold: absent means off. */
    private static boolean optionalBool(Properties p, Path file, String key) {
        return p.getProperty(key) != null && bool(p, file, key);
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
            return Numbers.decimal(s);
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }
}
