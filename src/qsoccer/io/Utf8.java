package qsoccer.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Finds where a text file stops being UTF-8, so that a message can name the line (and the
 * field) to mend instead of only saying that the file is not UTF-8 somewhere.
 */
public final class Utf8 {
    private Utf8() {}

    /**
     * The first byte sequence that is not UTF-8.
     *
     * @param line      its line, from 1 (line ends as {@link java.io.BufferedReader#readLine} counts them)
     * @param character its character on that line, from 1 (a byte-order mark at the start of the file not counted)
     * @param field     its field on that line, from 0: how many separators come before it
     * @param bytes     the bad sequence in hex, e.g. {@code 0xE4}
     */
    public record BadSequence(long line, long character, int field, String bytes) {}

    /**
     * The first sequence in {@code file} that is not UTF-8, counting fields split by
     * {@code separator}; null if the whole file is UTF-8.
     */
    public static BadSequence firstBad(Path file, char separator) throws IOException {
        CharsetDecoder d = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.allocate(8192);
        CharBuffer out = CharBuffer.allocate(8192);
        long line = 1;
        long character = 0;
        int field = 0;
        boolean afterCr = false;
        boolean first = true;
        try (InputStream s = Files.newInputStream(file)) {
            boolean end = false;
            while (true) {
                if (!end) {
                    int n = s.read(in.array(), in.position(), in.remaining());
                    if (n < 0) {
                        end = true;
                    } else {
                        in.position(in.position() + n);
                    }
                }
                in.flip();
                CoderResult r = d.decode(in, out, end);
                out.flip();
                while (out.hasRemaining()) {
                    char c = out.get();
                    if (first) {
                        first = false;
                        if (c == '\uFEFF') {
                            continue;
                        }
                    }
                    if (c == '\n' && afterCr) {
                        afterCr = false;
                        continue; // the second half of a CR LF
                    }
                    afterCr = c == '\r';
                    if (c == '\n' || c == '\r') {
                        line++;
                        character = 0;
                        field = 0;
                    } else if (!Character.isLowSurrogate(c)) {
                        character++;
                        if (c == separator) {
                            field++;
                        }
                    }
                }
                out.clear();
                if (r.isError()) {
                    StringBuilder hex = new StringBuilder();
                    for (int k = 0; k < r.length(); k++) {
                        hex.append(k == 0 ? "" : " ").append(String.format(Locale.ROOT, "0x%02X",
                                in.get(in.position() + k) & 0xFF));
                    }
                    return new BadSequence(line, character + 1, field, hex.toString());
                }
                in.compact();
                if (end && r.isUnderflow()) {
                    break;
                }
            }
        }
        return null;
    }
}
