package qsoccer.io;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;

import javax.imageio.ImageIO;

/** Writes pictures as PNG files, atomically. */
public final class PngFiles {
    private PngFiles() {}

    /**
     * Encodes {@code img} as PNG in memory, then writes the bytes with
     * {@link AtomicFiles#writeBytes}. Encoding straight into the file would leave ImageIO a
     * disk-cached stream that, when the write fails (a full disk, {@code /dev/full}), its closer
     * thread trips over at exit with a stack trace; in memory nothing can fail but the write.
     */
    public static void write(BufferedImage img, Path file) {
        ByteArrayOutputStream png = new ByteArrayOutputStream(64 * 1024);
        try {
            if (!ImageIO.write(img, "png", png)) {
                throw new IllegalStateException("this Java has no PNG writer");
            }
        } catch (IOException e) {
            throw new UncheckedIOException("encoding a PNG in memory", e);
        }
        AtomicFiles.writeBytes(file, out -> png.writeTo(out));
    }
}
