package qsoccer.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;

/** The results CSV writer and reader. */
class ResultRowTest {
    @Test
    void roundTrip() {
        ResultRow r = new ResultRow("proposed", "rule:easy", 2, 3, 30, 4, 5, 11, 17, 29, 61, 48, 12345, 6789, 0.0471,
                0.5102);
        assertEquals("proposed,rule:easy,2,3,30,4,5,11,17,29,61,48,12345,6789,0.0471,0.5102", r.csv());
        assertEquals(r, ResultRow.parse(r.csv()));
        ResultRow ref = new ResultRow("rule", "rule", 1, 0, 0, 10, 5, 5, 30, 20, 40, 35, 0, 0, Double.NaN, Double.NaN);
        assertEquals("rule,rule,1,0,0,10,5,5,30,20,40,35,0,0,,", ref.csv());
        ResultRow back = ResultRow.parse(ref.csv());
        assertEquals(ref.csv(), back.csv());
        assertEquals(0.5, back.winRate(), 0);
        assertEquals(16, ResultRow.HEADER.split(",").length);
    }

    @Test
    void refusesWhatIsNotARow() {
        assertNull(ResultRow.parse("proposed,1,2"));
        assertNull(ResultRow.parse("proposed,rule,x,1,1,1,1,1,1,1,1,1,1,1,,"));
        assertNull(ResultRow.parse("proposed,1,1,1,1,1,1,1,1,1,1,,"), "a row of the format before the opponent column");
    }
}
