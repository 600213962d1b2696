package qsoccer.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.io.FolderLock;
import qsoccer.io.Folders;

/**
 * Brings the shards of an experiment, run apart (a batch scheduler's job array), back into the
 * folder a one-machine run writes: the same experiment.properties and results.csv byte for byte,
 * the models and the replays. It checks first, writes after: shards of other arguments, a shard
 * missing or given twice, or one not finished are refused in one line before anything is written.
 */
public final class ShardMerge {
    /** A shard folder that passed the checks, with its rows. */
    private record Part(Path dir, Shard shard, ExperimentRunner runner, List<ResultRow> rows) {
    }

    private final ExperimentConfig config;
    private final List<Part> parts;

    private ShardMerge(ExperimentConfig config, List<Part> parts) {
        this.config = config;
        this.parts = parts;
    }

    /** The experiment the shards ran. */
    public ExperimentConfig config() {
        return config;
    }

    /**
     * Checks the shard folders: each a shard (its record names one), all of the same arguments
     * and shard count, every shard there exactly once, and each finished.
     */
    public static ShardMerge check(List<Path> dirs, boolean keepsReplays) {
        if (dirs.isEmpty()) {
            throw new BadInputException("--merge: name the shard folders to merge (experiment --merge --out DIR SHARD...)");
        }
        String firstArgs = null;
        Path first = null;
        Map<Integer, Path> byIndex = new LinkedHashMap<>();
        int count = -1;
        List<ExperimentRunner> runners = new ArrayList<>();
        List<Shard> shards = new ArrayList<>();
        ExperimentConfig config = null;
        for (Path dir : dirs) {
            Path record = dir.resolve(ExperimentRunner.ARGS_FILE);
            if (!Files.isRegularFile(record)) {
                throw new BadInputException("--merge: " + dir + " is not a shard folder (no " + ExperimentRunner.ARGS_FILE
                        + ")");
            }
            String text;
            try {
                text = RecordedArguments.normalized(Files.readString(record, StandardCharsets.UTF_8));
            } catch (IOException e) {
                throw new BadInputException("--merge: cannot read " + record + ": " + AtomicFiles.describe(e));
            }
            int at = text.indexOf("\nshard=");
            if (at < 0) {
                throw new BadInputException("--merge: " + dir + " is a whole experiment, not a shard (its "
                        + ExperimentRunner.ARGS_FILE + " names no shard)");
            }
            int end = text.indexOf('\n', at + 1);
            String shardText = text.substring(at + 7, end);
            String args = text.substring(0, at + 1) + text.substring(end + 1);
            Shard shard;
            try {
                shard = Shard.parse(shardText);
            } catch (BadInputException e) {
                throw new BadInputException("--merge: " + record + " is damaged (shard=" + shardText + ")");
            }
            if (first == null) {
                first = dir;
                firstArgs = args;
                count = shard.count();
                config = configOf(record, args);
            } else if (!args.equals(firstArgs)) {
                throw new BadInputException("--merge: " + dir + " is a shard of other arguments than " + first + " ("
                        + firstDifference(firstArgs, args) + ")");
            } else if (shard.count() != count) {
                throw new BadInputException("--merge: " + dir + " is shard " + shard + ", of " + shard.count()
                        + " shards where " + first + " is of " + count);
            }
            Path twice = byIndex.put(shard.index(), dir);
            if (twice != null) {
                throw new BadInputException("--merge: shard " + shard + " is given twice (" + twice + " and " + dir + ")");
            }
            ExperimentRunner runner = new ExperimentRunner(config, shard, dir, 1, null, keepsReplays
                    ? (sim, seed, file) -> { } : null);
            runners.add(runner);
            shards.add(shard);
        }
        for (int k = 1; k <= count; k++) {
            if (!byIndex.containsKey(k)) {
                List<String> given = new ArrayList<>();
                for (int i = 1; i <= count; i++) {
                    if (byIndex.containsKey(i)) {
                        given.add(i + "/" + count);
                    }
                }
                throw new BadInputException("--merge: shard " + k + "/" + count + " is missing (given: "
                        + String.join(", ", given) + ")");
            }
        }
        // Every shard's arguments and place are checked before any shard's files are read.
        List<Part> parts = new ArrayList<>();
        for (int i = 0; i < runners.size(); i++) {
            parts.add(new Part(dirs.get(i), shards.get(i), runners.get(i), runners.get(i).finishedRows()));
        }
        return new ShardMerge(config, parts);
    }

    private static ExperimentConfig configOf(Path record, String args) {
        Map<String, String> kv = new LinkedHashMap<>();
        for (String line : args.split("\n")) {
            int eq = line.indexOf('=');
            if (!line.startsWith("#") && eq > 0) {
                kv.put(line.substring(0, eq), line.substring(eq + 1));
            }
        }
        try {
            return ExperimentConfig.fromRecord(kv);
        } catch (IllegalArgumentException e) {
            throw new BadInputException("--merge: " + record + " is damaged (" + e.getMessage() + ")");
        }
    }

    /** The first recorded argument in which two records differ, as "key=a there, b in the first". */
    private static String firstDifference(String a, String b) {
        String[] la = a.split("\n");
        String[] lb = b.split("\n");
        for (int i = 0; i < Math.max(la.length, lb.length); i++) {
            String x = i < la.length ? la[i] : "";
            String y = i < lb.length ? lb[i] : "";
            if (!x.equals(y)) {
                String value = x.contains("=") ? x.substring(x.indexOf('=') + 1) : x;
                return y + " there, " + value + " in the first";
            }
        }
        return "the same arguments";
    }

    /**
     * Writes the merged folder: {@code out} must not exist yet or be empty, and lie outside the
     * shards. Returns the rows in the order a one-machine run writes them.
     */
    public List<ResultRow> write(Path out) {
        for (Part p : parts) {
            Path abs = p.dir().toAbsolutePath().normalize();
            Path o = out.toAbsolutePath().normalize();
            if (o.startsWith(abs) || abs.startsWith(o)) {
                throw new BadInputException("--out: " + out + " is a shard folder or holds one (" + p.dir() + ")");
            }
        }
        if (Files.exists(out) && (!Files.isDirectory(out) || Folders.holdsAnything(out, "--out"))) {
            throw new BadInputException("--out: " + out + " must be a new or empty folder for the merged experiment");
        }
        List<ResultRow> all = new ArrayList<>();
        for (Part p : parts) {
            all.addAll(p.rows());
        }
        List<ResultRow> sorted = ExperimentRunner.sorted(all, config);
        try {
            Files.createDirectories(out);
        } catch (IOException e) {
            throw new BadInputException("--out: cannot make " + out + ": " + AtomicFiles.describe(e));
        }
        try (FolderLock lock = FolderLock.acquire(out, "--out", "another experiment")) {
            // The folder a whole run of this experiment writes: its record, paths and file names.
            ExperimentRunner whole = new ExperimentRunner(config, out, 1, null);
            AtomicFiles.writeText(out.resolve(ExperimentRunner.ARGS_FILE), w -> w.append(whole.record()));
            for (Part p : parts) {
                for (Shard.Job j : Shard.jobs(config, p.shard().count())) {
                    if (!p.shard().holds(j) || !j.learns()) {
                        continue;
                    }
                    if (Files.isDirectory(p.runner().modelDir(j))) {
                        copyTree(p.runner().modelDir(j), whole.modelDir(j));
                    }
                    Path replay = p.runner().replayFile(j.team());
                    if (j.seed() == 0 && Files.isRegularFile(replay)) {
                        copyFile(replay, whole.replayFile(j.team()));
                    }
                }
            }
            // Last: a merge stopped half way leaves no results.csv to be taken for a finished one.
            AtomicFiles.writeText(out.resolve(ExperimentRunner.RESULTS), w -> {
                w.append(ResultRow.HEADER).append('\n');
                for (ResultRow r : sorted) {
                    w.append(r.csv()).append('\n');
                }
            });
        }
        return sorted;
    }

    private static void copyTree(Path from, Path to) {
        try (var files = Files.list(from)) {
            Files.createDirectories(to);
            for (Path f : (Iterable<Path>) files::iterator) {
                if (Files.isRegularFile(f) && !f.getFileName().toString().startsWith(".")) {
                    copyFile(f, to.resolve(f.getFileName().toString()));
                }
            }
        } catch (IOException e) {
            throw new BadInputException("--merge: cannot copy " + from + ": " + AtomicFiles.describe(e));
        }
    }

    private static void copyFile(Path from, Path to) {
        try {
            Files.createDirectories(to.getParent());
            Path tmp = to.resolveSibling(to.getFileName() + ".merge");
            Files.copy(from, tmp, StandardCopyOption.REPLACE_EXISTING);
            Files.move(tmp, to, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            throw new BadInputException("--merge: cannot copy " + from + " to " + to + ": " + AtomicFiles.describe(e));
        }
    }
}
