package qsoccer.learn;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Properties;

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
 * {@code network-<number>.txt}. The manifest is written last, so a folder without one is not a
 * model (an interrupted save leaves no half model).
 */
public final class ModelFolder {
    /** The manifest's format version this qsoccer writes and reads. */
    public static final int FORMAT_VERSION = 1;
    public static final String MANIFEST = "manifest.properties";

    private ModelFolder() {}

    /** Writes the team into {@code dir} (created if needed). */
    public static void save(LearningTeam team, Path dir) {
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new BadInputException("cannot create model folder " + dir + ": " + AtomicFiles.describe(e));
        }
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
