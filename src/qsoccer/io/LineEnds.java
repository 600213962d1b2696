package qsoccer.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The truncation check of qsoccer's text files: every file qsoccer writes ends with a line end,
 * so one that stops in the middle of a line was cut short (or finished by hand without one), and
 * its last value cannot be trusted, however well it parses.
 */
public final class LineEnds {
    private LineEnds() {}

    /**
     * Refuses a non-empty {@code file} whose last byte is not a line end, with one line naming it.
     * A missing or unreadable file is left to the reader, which reports it in its own words.
     */
    public static void requireFinalLineEnd(Path file) {
        try (SeekableByteChannel ch = Files.newByteChannel(file)) {
            long size = ch.size();
            if (size == 0) {
                return;
            }
            ByteBuffer last = ByteBuffer.allocate(1);
            ch.position(size - 1);
            if (ch.read(last) == 1 && last.get(0) != '\n') {
                throw new BadInputException(file + ": the last line has no line end, so the file looks truncated"
                        + " (if the last line is complete, end it with a line break)");
            }
        } catch (IOException e) {
            // The reader opens the file next and says what is wrong with it.
        }
    }
}
