package qsoccer.replay;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;

import org.junit.jupiter.api.Test;

/** A string too long for its 16-bit byte count is cut at a whole character, so it stays valid UTF-8. */
class ByteSinkTest {
    private static String roundTrip(String s) throws CharacterCodingException {
        ByteSink sink = new ByteSink(16);
        sink.string(s);
        ByteSource in = new ByteSource(sink.toArray());
        int n = in.u16();
        int at = in.skip(n);
        return StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .decode(ByteBuffer.wrap(in.array(), at, n)).toString();
    }

    @Test
    void shortStringsRoundTrip() throws CharacterCodingException {
        assertEquals("Hughes", roundTrip("Hughes"));
        assertEquals("Şükrü", roundTrip("Şükrü"));
        assertEquals("", roundTrip(""));
    }

    @Test
    void aLongStringIsCutAtAWholeCharacter() throws CharacterCodingException {
        // Two bytes a character: 65,535 bytes would end in half of one.
        assertEquals("é".repeat(32_767), roundTrip("é".repeat(40_000)));
        // Four bytes a character (outside the BMP): 65,535 = 4 x 16,383 + 3.
        assertEquals("\uD83D\uDE00".repeat(16_383), roundTrip("\uD83D\uDE00".repeat(20_000)));
        assertEquals("x".repeat(65_535), roundTrip("x".repeat(70_000)));
    }
}
