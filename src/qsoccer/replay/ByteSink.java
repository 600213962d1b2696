package qsoccer.replay;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/** A growable big-endian byte buffer with the few encodings the replay body uses. */
final class ByteSink {
    private byte[] buf;
    private int size;

    ByteSink(int capacity) {
        buf = new byte[Math.max(64, capacity)];
    }

    private void room(int n) {
        if (size + n > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(size + n, buf.length + (buf.length >> 1)));
        }
    }

    void u8(int v) {
        room(1);
        buf[size++] = (byte) v;
    }

    void u16(int v) {
        room(2);
        buf[size++] = (byte) (v >>> 8);
        buf[size++] = (byte) v;
    }

    void i32(int v) {
        room(4);
        buf[size++] = (byte) (v >>> 24);
        buf[size++] = (byte) (v >>> 16);
        buf[size++] = (byte) (v >>> 8);
        buf[size++] = (byte) v;
    }

    void i64(long v) {
        i32((int) (v >>> 32));
        i32((int) v);
    }

    void f64(double v) {
        i64(Double.doubleToLongBits(v));
    }

    void f32(float v) {
        i32(Float.floatToIntBits(v));
    }

    /** A signed number as a zigzag varint: 7 bits a byte, so small magnitudes take one byte. */
    void varint(int v) {
        int z = (v << 1) ^ (v >> 31);
        room(5);
        while ((z & ~0x7F) != 0) {
            buf[size++] = (byte) ((z & 0x7F) | 0x80);
            z >>>= 7;
        }
        buf[size++] = (byte) z;
    }

    /**
     * A string as an unsigned 16-bit byte count and UTF-8 bytes (names are short; a longer one is
     * cut at the last whole character that fits, so the reader, which refuses malformed UTF-8,
     * can read it).
     */
    void string(String s) {
        byte[] b = s.getBytes(StandardCharsets.UTF_8);
        int n = Math.min(b.length, 0xFFFF);
        // Byte n starts the part cut off: while it continues a character (10xxxxxx), that
        // character's start lies before the cut and is left out too.
        while (n < b.length && n > 0 && (b[n] & 0xC0) == 0x80) {
            n--;
        }
        u16(n);
        room(n);
        System.arraycopy(b, 0, buf, size, n);
        size += n;
    }

    byte[] toArray() {
        return Arrays.copyOf(buf, size);
    }

    int size() {
        return size;
    }
}
