package qsoccer.io;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** One writer per folder: a second lock is refused in one line until the first is let go. */
class FolderLockTest {
    @TempDir
    Path tmp;

    @Test
    void aSecondLockIsRefusedUntilTheFirstIsLetGo() {
        Path dir = tmp.resolve("new/folder");
        try (FolderLock first = FolderLock.acquire(dir, "--model", "another train")) {
            assertTrue(Files.isDirectory(dir), "a missing folder is made");
            BadInputException e = assertThrows(BadInputException.class,
                    () -> FolderLock.acquire(dir, "--model", "another train"));
            assertTrue(e.getMessage().equals("--model: " + dir + " is in use by another train; wait for it to end"),
                    e.getMessage());
        }
        FolderLock.acquire(dir, "--model", "another train").close();
    }

    @Test
    void theLockFileIsNotAForeignFile() {
        Path dir = tmp.resolve("d");
        FolderLock.acquire(dir, "--out", "another experiment").close();
        assertTrue(Files.isRegularFile(dir.resolve(FolderLock.NAME)), "the file stays; the lock does not");
        assertFalse(Folders.holdsAnything(dir, "--out"));
        assertTrue(FolderLock.isLockFile(dir.resolve(FolderLock.NAME)));
    }
}
