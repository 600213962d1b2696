package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.HashSet;

import org.junit.jupiter.api.Test;

import qsoccer.io.BadInputException;

/** Variant presets, switch parsing and the 8 combinations. */
class VariantTest {
    @Test
    void presets() {
        assertEquals(new Variant(true, true, true), Variant.parse("proposed"));
        assertEquals(new Variant(true, false, false), Variant.parse("decomposition"));
        assertEquals(new Variant(false, true, false), Variant.parse("transfer"));
        assertEquals(new Variant(false, false, false), Variant.parse("plain"));
        assertEquals(new Variant(true, false, true), Variant.parse("network+decompose"));
        assertEquals("decompose+network", new Variant(true, false, true).name());
    }

    @Test
    void allIsEightDistinctCombinationsPresetsFirst() {
        assertEquals(8, Variant.all().size());
        assertEquals(8, new HashSet<>(Variant.all()).size());
        assertEquals(Variant.PROPOSED, Variant.all().get(0));
        for (Variant v : Variant.all()) {
            assertEquals(v, Variant.parse(v.name()));
        }
    }

    @Test
    void unknownIsAUserError() {
        assertThrows(BadInputException.class, () -> Variant.parse("best"));
        assertThrows(BadInputException.class, () -> Variant.parse("decompose+magic"));
    }

    @Test
    void qsoccersSwitchesComposeWithTheThesisOnes() {
        Variant v = Variant.parse("decompose+transfer+network+observe");
        assertEquals(new Variant(true, true, true, true, false, false, false, false), v);
        assertEquals("decompose+transfer+network+observe", v.name());
        assertEquals(v, Variant.parse("observe+proposed"));
        assertEquals(new Variant(false, false, false, false, true, true, false, false), Variant.parse("credit+evidence"));
        assertEquals("evidence+credit", Variant.parse("credit+evidence").name());
        assertEquals(Variant.ENHANCED, Variant.parse("enhanced"));
        assertEquals("enhanced", Variant.parse(Variant.ENHANCED.name()).name());
        for (String s : Variant.SWITCHES) {
            assertEquals(s.equals("decompose") ? "decomposition" : s, Variant.parse(s).name());
        }
        assertThrows(BadInputException.class, () -> Variant.parse("observe+observe"));
        assertThrows(BadInputException.class, () -> Variant.parse("proposed+network"));
        // The thesis's 8 combinations are unchanged: none has an extension.
        for (Variant x : Variant.all()) {
            assertEquals(true, x.thesisOnly());
        }
    }
}
