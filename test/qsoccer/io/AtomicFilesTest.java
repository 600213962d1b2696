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
    void aDeviceIsWrittenThroughNotReplaced() {
        Path nul = Path.of("/dev/null");
        assumeTrue(Files.exists(nul) && !Files.isRegularFile(nul));
        AtomicFiles.writeText(nul, w -> w.append("gone\n"));
        assertFalse(Files.isRegularFile(nul), "/dev/null is still a device");
        Path full = Path.of("/dev/full");
        if (Files.isWritable(full) && !Files.isRegularFile(full)) {
            BadInputException e = assertThrows(BadInputException.class,
                    () -> AtomicFiles.writeBytes(full, out -> out.write(new byte[1 << 17])));
            assertTrue(e.getMessage().startsWith("cannot write /dev/full: "), e.getMessage());
            assertFalse(Files.isRegularFile(full));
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
