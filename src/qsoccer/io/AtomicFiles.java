package qsoccer.io;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;

/**
 * Writes files through a temporary sibling and a rename, so a reader never sees half a file and a
 * run that is stopped (Ctrl-C, a kill, a crash of the JVM) leaves the old file or the new one.
 * The data is not forced to the disk before the rename: an experiment writes thousands of files,
 * and a sync each would cost more than the protection against a power cut is worth here.
 */
public final class AtomicFiles {
    private AtomicFiles() {}

    /** Something that writes a file's bytes. */
    @FunctionalInterface
    public interface StreamBody {
        void write(OutputStream out) throws IOException;
    }

    /** Something that writes a file's text. */
    @FunctionalInterface
    public interface TextBody {
        void write(Writer out) throws IOException;
    }

    /** Writes text (UTF-8) to {@code target} atomically. */
    public static void writeText(Path target, TextBody body) {
        writeBytes(target, out -> {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8), 1 << 16);
            body.write(w);
            w.flush();
        });
    }

    /** Writes bytes to {@code target} atomically: temp file in the same folder, then rename. */
    public static void writeBytes(Path target, StreamBody body) {
        Path abs = target.toAbsolutePath();
        Path tmp = null;
        try {
            // A device, a pipe or a process's stream (/dev/stdout, /dev/fd/N, a FIFO, a shell's
            // >(...)): written straight through, as the system resolves it; a rename would put a
            // plain file in its place, or replace the file a shell's >> appends to.
            if (straightThrough(abs)) {
                // Appending, never truncating or creating: /dev/stdout opened again must not
                // cut a file the shell opened for >>, and nothing is made under /dev.
                if (!Files.exists(abs)) {
                    throw new BadInputException("cannot write " + target + ": " + NO_DEVICE);
                }
                try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(abs,
                        java.nio.file.StandardOpenOption.WRITE, java.nio.file.StandardOpenOption.APPEND), 1 << 16)) {
                    body.write(out);
                }
                return;
            }
            // A link is followed, so the file it names gets the new content and the link stays.
            abs = followLinks(abs);
            if (abs == null) {
                throw new BadInputException("cannot write " + target + ": a loop of links");
            }
            Path dir = abs.getParent();
            if (dir != null) {
                Files.createDirectories(dir);
            }
            tmp = Files.createTempFile(dir, tempPrefix(abs), TEMP_SUFFIX);
            // Temp files are owner-only; the finished file should read like any other (rw-r--r--).
            try {
                Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rw-r--r--"));
            } catch (UnsupportedOperationException e) {
                // Not a POSIX file system: its defaults stand.
            }
            try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                body.write(out);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            tmp = null;
        } catch (IOException e) {
            throw new BadInputException("cannot write " + target + ": " + describe(e));
        } catch (UncheckedIOException e) {
            throw new BadInputException("cannot write " + target + ": " + describe(e.getCause()));
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // The temp file is hidden and harmless; the write error already went to the user.
                }
            }
        }
    }

    /**
     * The file that {@code abs} (an absolute path) names after its links, even one to a file not
     * there yet, or null for a loop of links. Each hop resolves the link's text against its
     * folder's real path, as the system does (a ".." in it is then resolved by the system too,
     * never as text).
     */
    public static Path followLinks(Path abs) throws IOException {
        Path p = abs;
        for (int hops = 0; Files.isSymbolicLink(p); hops++) {
            if (hops == 40) {
                return null;
            }
            p = p.getParent().toRealPath().resolve(Files.readSymbolicLink(p));
        }
        return p;
    }

    /**
     * Whether a target is written in place: a device, a pipe or a process's stream. That is
     * anything under /proc; an existing path that is neither a plain file nor a folder;
     * /dev/stdin, /dev/stdout, /dev/stderr and /dev/fd/N (whose file may be one a shell opened
     * for >>); a name straight in /dev; and under /dev a path whose links, or a folder's on the
     * way, lead into /proc. A plain file elsewhere below /dev (a memory file system such as
     * /dev/shm, itself perhaps a link to /run/shm), or a link to one, is written like any other.
     */
    private static boolean straightThrough(Path abs) {
        if (abs.startsWith("/proc")) {
            return true;
        }
        if (Files.exists(abs) && !Files.isRegularFile(abs) && !Files.isDirectory(abs)) {
            return true;
        }
        if (!abs.startsWith("/dev")) {
            return false;
        }
        Path dev = Path.of("/dev");
        // By name, for systems where these are not links (macOS's /dev/fd/N is the file itself).
        if (abs.startsWith("/dev/fd") || abs.equals(Path.of("/dev/stdin")) || abs.equals(Path.of("/dev/stdout"))
                || abs.equals(Path.of("/dev/stderr"))) {
            return true;
        }
        if (abs.equals(dev) || (abs.getParent().equals(dev) && !Files.isSymbolicLink(abs))) {
            return true;
        }
        return leadsIntoProc(abs);
    }

    // Follows a path's links, each hop against its folder's real path, as the system does.
    private static boolean leadsIntoProc(Path abs) {
        Path p = abs;
        try {
            for (int hops = 0; hops < 40; hops++) {
                if (p.startsWith("/proc")) {
                    return true;
                }
                Path parent = p.getParent();
                if (parent == null || !Files.exists(parent)) {
                    return false;
                }
                Path real = parent.toRealPath();
                if (real.startsWith("/proc")) {
                    return true;
                }
                if (!Files.isSymbolicLink(p)) {
                    return false;
                }
                p = real.resolve(Files.readSymbolicLink(p)).normalize();
            }
        } catch (IOException e) {
            return false;
        }
        return false;
    }

    /**
     * The temporary file's prefix: hidden, and named after the target so a user who finds one
     * left by a crash knows what it was, but cut to 40 characters, so that a target whose name
     * is near the system's 255-byte limit still gets a temporary name within it.
     */
    private static String tempPrefix(Path abs) {
        return tempPrefix(abs.getFileName().toString());
    }

    private static String tempPrefix(String name) {
        int cut = name.offsetByCodePoints(0, Math.min(40, name.codePointCount(0, name.length())));
        return "." + name.substring(0, cut);
    }

    /**
     * Whether a folder entry named {@code entry} is a temporary file of a write of {@code target}
     * (a file name in the same folder): what a write killed before its rename (kill -9, a power
     * cut) leaves behind, for a command that owns the folder to clear.
     */
    public static boolean isTemporaryOf(String entry, String target) {
        String prefix = tempPrefix(target);
        if (!entry.startsWith(prefix) || !entry.endsWith(TEMP_SUFFIX) || entry.length() == prefix.length() + TEMP_SUFFIX.length()) {
            return false;
        }
        String middle = entry.substring(prefix.length(), entry.length() - TEMP_SUFFIX.length());
        return middle.chars().allMatch(c -> c >= '0' && c <= '9' || c == '-');
    }

    private static final String TEMP_SUFFIX = ".tmp";
    private static final String NO_DEVICE = "no such device or file (nothing new is made under /dev or /proc)";

    /**
     * Refuses at once, before any long work, a target that {@link #writeBytes} would only fail on
     * at the end: the nearest folder of it that exists must be a folder this process may write
     * in (the missing folders below it are made when the file is written), and the target must
     * not be a folder itself. Devices and pipes, written straight through, must exist.
     */
    public static void checkWritable(Path target) {
        if (Files.isDirectory(target)) {
            throw new BadInputException(target + " is a folder, expected a file");
        }
        Path abs = target.toAbsolutePath();
        boolean exists = Files.exists(abs);
        if (straightThrough(abs)) {
            if (!exists) {
                throw new BadInputException("cannot write " + target + ": " + NO_DEVICE);
            }
            return;
        }
        if (exists) {
            try {
                // The file a link names is the one replaced, in its own folder.
                abs = abs.toRealPath();
            } catch (IOException e) {
                return;
            }
        }
        Path dir = abs.getParent();
        while (dir != null && !Files.exists(dir)) {
            dir = dir.getParent();
        }
        if (dir == null) {
            return;
        }
        if (!Files.isDirectory(dir)) {
            throw new BadInputException("cannot write " + target + ": " + dir + " is a file, not a folder");
        }
        if (!Files.isWritable(dir)) {
            throw new BadInputException("cannot write " + target + ": permission denied");
        }
    }

    // The system's words for the two cases every message here calls by the names "folder" and "file".
    private static String inOurWords(String reason) {
        return switch (reason) {
            case "Is a directory" -> "it is a folder";
            case "Not a directory" -> "a file where a folder should be";
            default -> reason;
        };
    }

    /** A short human description of an I/O failure. */
    public static String describe(IOException e) {
        if (e instanceof java.nio.file.NoSuchFileException) {
            return "no such file or folder";
        }
        if (e instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof java.nio.file.FileAlreadyExistsException f) {
            return (f.getFile() == null ? "a file" : f.getFile()) + " is in the way (a file where a folder should be)";
        }
        if (e instanceof java.nio.charset.CharacterCodingException) {
            return "not UTF-8 text";
        }
        if (e instanceof java.nio.file.FileSystemException fs && fs.getReason() != null) {
            return inOurWords(fs.getReason());
        }
        String m = e.getMessage();
        if (e.getClass() == IOException.class && m != null) {
            return inOurWords(m);
        }
        String kind = e.getClass().getSimpleName().replace("Exception", "");
        return m == null ? kind : kind + " " + m;
    }
}
