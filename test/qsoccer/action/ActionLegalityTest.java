package qsoccer.action;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** Table 4-3's "with ball" column is the legality rule of every action. */
class ActionLegalityTest {
    /** The column as printed in the thesis, for IDs 1-28. */
    private static final String[] TABLE_4_3 = {
        "No", "No", "No", "No", "No", "No", "No", "No",
        "Yes/No", "Yes/No", "Yes/No", "Yes/No", "Yes/No",
        "Yes", "Yes", "Yes", "Yes", "Yes", "Yes/No",
        "Yes", "Yes", "Yes", "Yes/No", "Yes/No", "Yes/No",
        "No", "No", "Yes/No",
    };

    @ParameterizedTest
    @EnumSource(Action.class)
    void legalExactlyWhenTableSays(Action a) {
        String col = TABLE_4_3[a.id() - 1];
        assertEquals(col.startsWith("Yes"), a.legal(true), a + " with ball");
        assertEquals(col.endsWith("No"), a.legal(false), a + " without ball");
        assertEquals(a.legal(true), Action.inMask(Action.legalMask(true), a.id()));
        assertEquals(a.legal(false), Action.inMask(Action.legalMask(false), a.id()));
    }

    @Test
    void idsAreOneToTwentyEightInOrder() {
        assertEquals(28, Action.values().length);
        for (int id = 1; id <= 28; id++) {
            assertEquals(id, Action.of(id).id());
        }
        assertThrows(IllegalArgumentException.class, () -> Action.of(0));
        assertThrows(IllegalArgumentException.class, () -> Action.of(29));
    }

    @Test
    void perClassLegality() {
        // Defensive moves and interceptions need the ball to be elsewhere.
        for (int id : new int[] {1, 2, 3, 4, 5, 6, 7, 8, 26, 27}) {
            assertFalse(Action.of(id).legal(true), "id " + id);
            assertTrue(Action.of(id).legal(false), "id " + id);
        }
        // Dribbling, passes from the feet and shots from the feet need the ball.
        for (int id : new int[] {14, 15, 16, 17, 18, 20, 21, 22}) {
            assertTrue(Action.of(id).legal(true), "id " + id);
            assertFalse(Action.of(id).legal(false), "id " + id);
        }
        // Attacking moves, headers, volleys, overhead kicks and turning go either way.
        for (int id : new int[] {9, 10, 11, 12, 13, 19, 23, 24, 25, 28}) {
            assertTrue(Action.of(id).legal(true), "id " + id);
            assertTrue(Action.of(id).legal(false), "id " + id);
        }
        assertEquals(18, Integer.bitCount(Action.legalMask(true)));
        assertEquals(20, Integer.bitCount(Action.legalMask(false)));
    }

    @Test
    void passAndShotClassesForTheStatistics() {
        for (Action a : Action.values()) {
            assertEquals(a.id() >= 15 && a.id() <= 19, a.isPass(), a.toString());
            assertEquals(a.id() >= 20 && a.id() <= 25, a.isShot(), a.toString());
        }
    }

    @Test
    void everyActionHasADistinctDisplayName() {
        java.util.Set<String> names = new java.util.HashSet<>();
        for (Action a : Action.values()) {
            assertTrue(names.add(a.displayName()), "shown twice: " + a.displayName());
        }
        assertEquals("Heading (pass)", Action.of(19).displayName());
        assertEquals("Heading (shot)", Action.of(24).displayName());
    }
}
