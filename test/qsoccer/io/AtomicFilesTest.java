package qsoccer.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A write replaces a file whole, follows a link to its file, and writes a device straight through. */
class AtomicFilesTest {
    @TempDir
    Path tmp;

    @Test
    void replacesTheFileAndLeavesNoTemporaryBehind() throws IOException {
        Path f = tmp.resolve("sub/a.txt");
        AtomicFiles.writeText(f, w -> w.append("one\n"));
        AtomicFiles.writeText(f, w -> w.append("two\n"));
        assertEquals("two\n", Files.readString(f));
        try (var entries = Files.list(f.getParent())) {
            assertEquals(1, entries.count());
        }
    }

    @Test
    void aFailedWriteLeavesTheOldFile() throws IOException {
        Path f = tmp.resolve("a.txt");
        AtomicFiles.writeText(f, w -> w.append("old\n"));
        assertThrows(BadInputException.class, () -> AtomicFiles.writeText(f, w -> {
            w.append("half");
            throw new IOException("disk full");
        }));
        assertEquals("old\n", Files.readString(f));
        try (var entries = Files.list(tmp)) {
            assertEquals(1, entries.count());
        }
    }

    @Test
    void aLinkStaysALinkAndItsFileGetsTheText() throws IOException {
        Path real = Files.writeString(tmp.resolve("real.txt"), "old\n");
        Path link = tmp.resolve("link.txt");
        try {
            Files.createSymbolicLink(link, real.getFileName());
        } catch (UnsupportedOperationException | IOException e) {
            assumeTrue(false, "no symbolic links here");
        }
        AtomicFiles.writeText(link, w -> w.append("new\n"));
        assertTrue(Files.isSymbolicLink(link));
        assertEquals("new\n", Files.readString(real));
    }

    @Test
    void aRelativeLinkInALinkedFolderNamesTheFileTheSystemWould() throws IOException {
        // w -> a/b, and w/x.txt -> ../real.txt: the system resolves it to a/real.txt, not to
        // real.txt beside w, which a textual ".." would give.
        Path b = Files.createDirectories(tmp.resolve("a/b"));
        Path w = tmp.resolve("w");
        try {
            Files.createSymbolicLink(w, b);
            Files.createSymbolicLink(b.resolve("x.txt"), Path.of("../real.txt"));
        } catch (UnsupportedOperationException | IOException e) {
            assumeTrue(false, "no symbolic links here");
        }
        AtomicFiles.writeText(w.resolve("x.txt"), t -> t.append("via links\n"));
        assertEquals("via links\n", Files.readString(tmp.resolve("a/real.txt")));
        assertFalse(Files.exists(tmp.resolve("real.txt")));
        assertTrue(Files.isSymbolicLink(b.resolve("x.txt")));
    }

    @Test
    void aLinkToAFileNotYetThereCreatesItAndALoopIsRefused() throws IOException {
        Path dangling = tmp.resolve("d.txt");
        Path loop = tmp.resolve("la");
        try {
            Files.createSymbolicLink(dangling, Path.of("sub/new.txt"));
            Files.createSymbolicLink(loop, Path.of("lb"));
            Files.createSymbolicLink(tmp.resolve("lb"), Path.of("la"));
        } catch (UnsupportedOperationException | IOException e) {
            assumeTrue(false, "no symbolic links here");
        }
        AtomicFiles.writeText(dangling, w -> w.append("made\n"));
        assertEquals("made\n", Files.readString(tmp.resolve("sub/new.txt")));
        assertTrue(Files.isSymbolicLink(dangling));
        BadInputException e = assertThrows(BadInputException.class, () -> AtomicFiles.writeText(loop, w -> w.append("x")));
        assertEquals("cannot write " + loop + ": a loop of links", e.getMessage());
        assertTrue(Files.isSymbolicLink(loop), "still a link");
    }

    @Test
    void aFifoIsWrittenThroughNotReplaced() throws Exception {
        Path fifo = tmp.resolve("pipe");
        Process mk;
        try {
            mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        } catch (IOException e) {
            assumeTrue(false, "no mkfifo here");
            return;
        }
        assumeTrue(mk.waitFor() == 0 && Files.exists(fifo), "mkfifo failed");
        // A FIFO's writer waits for a reader: read it on another thread.
        java.util.concurrent.CompletableFuture<String> read = java.util.concurrent.CompletableFuture.supplyAsync(() -> {
            try {
                return Files.readString(fifo);
            } catch (IOException e) {
                return "failed: " + e;
            }
        });
        AtomicFiles.writeText(fifo, w -> w.append("through the pipe\n"));
        assertEquals("through the pipe\n", read.get(10, java.util.concurrent.TimeUnit.SECONDS));
        assertFalse(Files.isRegularFile(fifo), "still a FIFO");
    }

    @Test
    void nothingNewIsMadeUnderDevOrProc() {
        assumeTrue(Files.isDirectory(Path.of("/proc/self")), "no /proc here");
        BadInputException e = assertThrows(BadInputException.class,
                () -> AtomicFiles.writeText(Path.of("/proc/self/qsoccer-nothing.png"), w -> w.append("x")));
        assertEquals("cannot write /proc/self/qsoccer-nothing.png: no such device or file (nothing new is made"
                + " under /dev or /proc)", e.getMessage());
        // Refused by the check before any work, too.
        e = assertThrows(BadInputException.class, () -> AtomicFiles.checkWritable(Path.of("/dev/qsoccer-nothing.csv")));
        assertTrue(e.getMessage().endsWith("no such device or file (nothing new is made under /dev or /proc)"),
                e.getMessage());
    }

    @Test
    void aPlainFileInAFolderBelowDevIsReplacedNotAppendedTo() throws IOException {
        Path shm = Path.of("/dev/shm");
        assumeTrue(Files.isDirectory(shm) && Files.isWritable(shm), "no writable /dev/shm here");
        Path f = shm.resolve("qsoccer-test-" + ProcessHandle.current().pid() + "/a.txt");
        try {
            AtomicFiles.checkWritable(f);
            AtomicFiles.writeText(f, w -> w.append("one\n"));
            AtomicFiles.writeText(f, w -> w.append("two\n"));
            assertEquals("two\n", Files.readString(f));
            // A link there to that file: the file is replaced, the link stays.
            Path link = Files.createSymbolicLink(f.resolveSibling("link.txt"), Path.of("a.txt"));
            AtomicFiles.writeText(link, w -> w.append("three\n"));
            assertEquals("three\n", Files.readString(f));
            assertTrue(Files.isSymbolicLink(link));
            Files.delete(link);
        } finally {
            Files.deleteIfExists(f);
            Files.deleteIfExists(f.getParent());
        }
    }

    @Test
    void aWritesTemporaryFileIsKnownByItsName() throws IOException {
        Path f = tmp.resolve("a.txt");
        Path[] seen = new Path[1];
        AtomicFiles.writeText(f, w -> {
            try (var entries = Files.list(tmp)) {
                seen[0] = entries.filter(e -> !e.equals(f)).findFirst().orElseThrow();
            }
            w.append("x\n");
        });
        assertTrue(AtomicFiles.isTemporaryOf(seen[0].getFileName().toString(), "a.txt"), seen[0].toString());
        assertFalse(AtomicFiles.isTemporaryOf(".a.txt.tmp", "a.txt"));
        assertFalse(AtomicFiles.isTemporaryOf(".a.txtx12.tmp", "a.txt"));
        assertFalse(AtomicFiles.isTemporaryOf(".b.txt12.tmp", "a.txt"));
    }

    @Test
    void aNameNearTheSystemsLimitStillGetsATemporaryFile() throws IOException {
        Path f = tmp.resolve("n".repeat(250) + ".csv");
        AtomicFiles.writeText(f, w -> w.append("long\n"));
        assertEquals("long\n", Files.readString(f));
        try (var entries = Files.list(tmp)) {
            assertEquals(1, entries.count(), "no temporary file left");
        }
    }

    @Test
    void aTargetIsCheckedForWritingBeforeAnyWork() throws IOException {
        Path file = Files.writeString(tmp.resolve("plain.txt"), "x\n");
        // Missing folders are fine (they are made when written), and nothing is made by the check.
        AtomicFiles.checkWritable(tmp.resolve("a/b/c.txt"));
        assertFalse(Files.exists(tmp.resolve("a")));
        AtomicFiles.checkWritable(file);
        BadInputException inTheWay = assertThrows(BadInputException.class,
                () -> AtomicFiles.checkWritable(file.resolve("sub/c.txt")));
        assertTrue(inTheWay.getMessage().contains("is a file, not a folder"), inTheWay.getMessage());
        Path locked = Files.createDirectory(tmp.resolve("locked"));
        Files.setPosixFilePermissions(locked, java.nio.file.attribute.PosixFilePermissions.fromString("r-xr-xr-x"));
        try {
            // Root may write anywhere: the refusal can only be seen as another user.
            assumeTrue(!Files.isWritable(locked), "running as a user who may write in a read-only folder");
            BadInputException denied = assertThrows(BadInputException.class,
                    () -> AtomicFiles.checkWritable(locked.resolve("m/manifest.properties")));
            assertEquals("cannot write " + locked.resolve("m/manifest.properties") + ": permission denied",
                    denied.getMessage());
        } finally {
            Files.setPosixFilePermissions(locked, java.nio.file.attribute.PosixFilePermissions.fromString("rwxr-xr-x"));
        }
    }

    @Test
    void describesCommonFailuresInWords() {
        assertEquals("no such file or folder", AtomicFiles.describe(new java.nio.file.NoSuchFileException("x")));
        assertEquals("not UTF-8 text", AtomicFiles.describe(new java.nio.charset.MalformedInputException(1)));
        assertEquals("it is a folder", AtomicFiles.describe(new IOException("Is a directory")));
        assertEquals("a/b is in the way (a file where a folder should be)",
                AtomicFiles.describe(new java.nio.file.FileAlreadyExistsException("a/b")));
    }
}
