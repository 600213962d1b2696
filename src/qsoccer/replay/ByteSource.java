package qsoccer.replay;

import java.nio.BufferUnderflowException;

/**
 * A cursor over a byte array that reads what {@link ByteSink} writes, big-endian. Reading past
 * the end throws {@link BufferUnderflowException}, which the reader reports as a damaged body;
 * plain array access keeps the load fast even before the JIT has warmed up.
 */
final class ByteSource {
    private final byte[] buf;
    private int pos;

    ByteSource(byte[] buf) {
        this.buf = buf;
    }

    int remaining() {
        return buf.length - pos;
    }

    int position() {
        return pos;
    }

    private void need(int n) {
        if (n > buf.length - pos) {
            throw new BufferUnderflowException();
        }
    }

    /** A signed byte. */
    int s8() {
        need(1);
        return buf[pos++];
    }

    /** An unsigned byte. */
    int u8() {
        need(1);
        return buf[pos++] & 0xFF;
    }

    /** An unsigned 16-bit number. */
    int u16() {
        need(2);
        int v = (buf[pos] & 0xFF) << 8 | buf[pos + 1] & 0xFF;
        pos += 2;
        return v;
    }

    int i32() {
        need(4);
        int v = buf[pos] << 24 | (buf[pos + 1] & 0xFF) << 16 | (buf[pos + 2] & 0xFF) << 8 | buf[pos + 3] & 0xFF;
        pos += 4;
        return v;
    }

    long i64() {
        long hi = i32();
        return hi << 32 | i32() & 0xFFFFFFFFL;
    }

    float f32() {
        return Float.intBitsToFloat(i32());
    }

    double f64() {
        return Double.longBitsToDouble(i64());
    }

    /** Fills {@code out} with the next bytes. */
    void bytes(byte[] out) {
        need(out.length);
        System.arraycopy(buf, pos, out, 0, out.length);
        pos += out.length;
    }

    /** An unsigned big-endian number of {@code n} bytes (at most 7). */
    long unsigned(int n) {
        need(n);
        long v = 0;
        for (int k = 0; k < n; k++) {
            v = v << 8 | buf[pos++] & 0xFF;
        }
        return v;
    }

    /** A zigzag varint of at most five bytes; a longer one is refused as damage. */
    int varint() {
        int z = 0;
        for (int shift = 0; shift < 35; shift += 7) {
            if (pos >= buf.length) {
                throw new BufferUnderflowException();
            }
            int b = buf[pos++];
            z |= (b & 0x7F) << shift;
            if (b >= 0) {
                return (z >>> 1) ^ -(z & 1);
            }
        }
        throw new IllegalArgumentException("a number runs past five bytes");
    }

    /** The next {@code n} bytes' offset, skipping them. */
    int skip(int n) {
        need(n);
        int at = pos;
        pos += n;
        return at;
    }

    byte[] array() {
        return buf;
    }
}
