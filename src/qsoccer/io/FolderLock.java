package qsoccer.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Keeps a second command from writing into a folder that one is writing into: an operating-system
 * lock on a file {@link #NAME} in the folder, held until {@link #close()} or the process ends
 * (a crash leaves the file but not the lock, so nothing is to be cleaned up).
 */
public final class FolderLock implements AutoCloseable {
    /** The lock file's name; commands that look for foreign files in a folder skip it. */
    public static final String NAME = ".qsoccer-lock";

    private final FileChannel channel;
    private final FileLock lock;

    private FolderLock(FileChannel channel, FileLock lock) {
        this.channel = channel;
        this.lock = lock;
    }

    /**
     * Locks {@code dir}, making it if missing, or refuses with a user error naming it.
     *
     * @param what how the command names the folder, e.g. {@code "--model"}
     * @param who  what holds it, for the message, e.g. {@code "another train"}
     */
    public static FolderLock acquire(Path dir, String what, String who) {
        FileChannel ch = null;
        try {
            Files.createDirectories(dir);
            ch = FileChannel.open(dir.resolve(NAME), StandardOpenOption.CREATE, StandardOpenOption.WRITE);
            FileLock l;
            try {
                l = ch.tryLock();
            } catch (OverlappingFileLockException e) {
                l = null; // held by this same process
            }
            if (l == null) {
                closeQuietly(ch);
                throw new BadInputException(what + ": " + dir + " is in use by " + who + "; wait for it to end");
            }
            return new FolderLock(ch, l);
        } catch (IOException e) {
            closeQuietly(ch);
            throw new BadInputException(what + ": cannot lock " + dir + ": " + AtomicFiles.describe(e));
        }
    }

    /** Whether a folder entry is this lock's file. */
    public static boolean isLockFile(Path entry) {
        return NAME.equals(entry.getFileName().toString());
    }

    @Override
    public void close() {
        try {
            lock.release();
        } catch (IOException e) {
            // The channel's close below releases it as well.
        }
        closeQuietly(channel);
    }

    private static void closeQuietly(FileChannel ch) {
        if (ch != null) {
            try {
                ch.close();
            } catch (IOException e) {
                // Nothing was written through it.
            }
        }
    }
}
