package qsoccer.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/** Questions about folders that commands ask before they write into one. */
public final class Folders {
    private Folders() {}

    /**
     * Whether {@code dir} is a folder with at least one entry in it besides a {@link FolderLock}'s
     * file; a missing path is not.
     *
     * @param what how the command names the folder in an error, e.g. {@code "--out"}
     */
    public static boolean holdsAnything(Path dir, String what) {
        if (!Files.isDirectory(dir)) {
            return false;
        }
        try (Stream<Path> entries = Files.list(dir)) {
            return entries.anyMatch(e -> !FolderLock.isLockFile(e));
        } catch (IOException e) {
            throw new BadInputException(what + ": cannot read " + dir + ": " + AtomicFiles.describe(e));
        }
    }
}
