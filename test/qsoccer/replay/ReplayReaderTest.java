package qsoccer.replay;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.CRC32;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.io.BadInputException;

/** A damaged, foreign or future file is refused with one line naming it, and nothing else escapes. */
class ReplayReaderTest {
    static byte[] good;

    @TempDir
    Path tmp;

    @BeforeAll
    static void record() {
        good = ReplayWriter.encode(TestMatches.recorded(2, 1, "rule", "scored"));
    }

    /** The message of the refusal, which must be one line naming the file. */
    static String refusal(byte[] bytes) {
        try {
            ReplayReader.decode(bytes, "x.qsr");
        } catch (BadInputException e) {
            String m = e.getMessage();
            assertTrue(m.startsWith("x.qsr: "), m);
            assertFalse(m.contains("\n"), m);
            return m;
        } catch (RuntimeException | Error e) {
            fail("not a user error: " + e);
        }
        return fail("accepted a damaged file");
    }

    @Test
    void goodFileLoads() {
        Replay r = ReplayReader.decode(good, "x.qsr");
        assertEquals(1 * 60 / 0.1 + 1, r.frameCount());
    }

    @Test
    void truncatedAnywhere() {
        int[] cuts = {0, 1, 3, 4, 7, 8, 12, 16, 19, 20, 21, 100, good.length / 2, good.length - 5, good.length - 1};
        for (int n : cuts) {
            String m = refusal(Arrays.copyOf(good, n));
            if (n == 0) {
                assertTrue(m.contains("empty"), m);
            } else {
                assertTrue(m.contains("truncated"), n + ": " + m);
            }
        }
    }

    @Test
    void everyFlippedByteIsCaught() {
        // Every header byte, and bytes spread over the body.
        int step = Math.max(1, good.length / 300);
        for (int i = 0; i < good.length; i += i < 24 ? 1 : step) {
            for (int mask : new int[] {0x01, 0x80, 0xFF}) {
                byte[] b = good.clone();
                b[i] ^= (byte) mask;
                refusal(b);
            }
        }
    }

    @Test
    void damageBehindAValidChecksumIsStillRefused() {
        // Re-seal damaged bodies with a fresh CRC: the structure checks must catch them without hanging.
        byte[] raw = ReplayWriter.body(ReplayReader.decode(good, "x"));
        for (int i = 0; i < raw.length; i += Math.max(1, raw.length / 60)) {
            byte[] body = raw.clone();
            body[i] ^= (byte) 0xFF;
            try {
                ReplayReader.decode(seal(body), "x.qsr");
            } catch (BadInputException e) {
                assertFalse(e.getMessage().contains("\n"));
            } catch (RuntimeException | Error e) {
                fail("byte " + i + ": not a user error: " + e);
            }
        }
        // Absurd counts are checked before anything is allocated.
        byte[] body = raw.clone();
        int framesAt = indexOfFrameCount(raw);
        ByteBuffer.wrap(body).putInt(framesAt, Integer.MAX_VALUE);
        assertTrue(refusal(seal(body)).contains("cannot fit"));
    }

    /** The offset of the frame count: just before the channel count (94) that follows it. */
    private static int indexOfFrameCount(byte[] raw) {
        Replay r = ReplayReader.decode(good, "x");
        ByteBuffer b = ByteBuffer.wrap(raw);
        for (int i = 0; i + 6 <= raw.length; i++) {
            if (b.getInt(i) == r.frameCount() && b.getShort(i + 4) == ReplayFormat.CHANNELS) {
                return i;
            }
        }
        throw new AssertionError("frame count not found");
    }

    /** A file around a raw body, with a correct header and checksum. */
    static byte[] seal(byte[] raw) {
        java.io.ByteArrayOutputStream z = new java.io.ByteArrayOutputStream();
        java.util.zip.Deflater fast = new java.util.zip.Deflater(java.util.zip.Deflater.BEST_SPEED);
        try (var out = new java.util.zip.DeflaterOutputStream(z, fast)) {
            out.write(raw);
        } catch (java.io.IOException e) {
            throw new AssertionError(e);
        } finally {
            fast.end();
        }
        byte[] body = z.toByteArray();
        CRC32 crc = new CRC32();
        crc.update(body);
        ByteBuffer b = ByteBuffer.allocate(ReplayFormat.HEADER_BYTES + body.length);
        b.put(ReplayFormat.MAGIC).putInt(ReplayFormat.VERSION).putInt(body.length).putInt(raw.length)
                .putInt((int) crc.getValue()).put(body);
        return b.array();
    }

    @Test
    void newerVersion() {
        byte[] b = good.clone();
        ByteBuffer.wrap(b).putInt(4, ReplayFormat.VERSION + 1);
        String m = refusal(b);
        assertTrue(m.contains("version 2") && m.contains("newer"), m);
    }

    @Test
    void wrongMagicAndOtherFiles() {
        byte[] b = good.clone();
        b[0] = 'P';
        assertTrue(refusal(b).contains("not a qsoccer replay"));
        assertTrue(refusal("time_s,object,x,y,z\n".getBytes()).contains("not a qsoccer replay"));
        assertTrue(refusal(new byte[] {(byte) 0x89, 'P', 'N', 'G'}).contains("not a qsoccer replay"));
    }

    @Test
    void missingEmptyAndFolder() throws Exception {
        Path missing = tmp.resolve("nope.qsr");
        BadInputException e = assertThrows(BadInputException.class, () -> ReplayReader.read(missing));
        assertEquals(missing + ": no such file", e.getMessage());
        Path empty = Files.write(tmp.resolve("empty.qsr"), new byte[0]);
        e = assertThrows(BadInputException.class, () -> ReplayReader.read(empty));
        assertEquals(empty + ": empty file, not a replay", e.getMessage());
        e = assertThrows(BadInputException.class, () -> ReplayReader.read(tmp));
        assertTrue(e.getMessage().contains("folder"), e.getMessage());
    }
}
