package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import javax.swing.JEditorPane;

import org.junit.jupiter.api.Test;

import qsoccer.replay.DecisionRecord;
import qsoccer.replay.Frame;

/** The inspector keeps the reader's section in place when the lines above it change height. */
class ReadingPlaceTest {
    private static JEditorPane pane(String html) {
        JEditorPane p = new JEditorPane("text/html", "");
        p.setSize(240, 4000);
        p.setText(html);
        return p;
    }

    private static String page(String doing) {
        return "<html><body style='font-family:sans-serif;font-size:10px'><p><b>Doing:</b> " + doing
                + "</p><p><b>Inputs (</b>set)</p>" + "<p>a line</p>".repeat(30)
                + "<p><b>Skills (</b>1-20)</p>" + "<p>a line</p>".repeat(30) + "</body></html>";
    }

    @Test
    void theSectionBeingReadStaysPutWhenALineAboveWraps() {
        JEditorPane p = pane(page("Positioning"));
        double inputs = ReadingPlace.top(p, new ReadingPlace.Place(1, 0, 0));
        double skills = ReadingPlace.top(p, new ReadingPlace.Place(2, 0, 0));
        assertTrue(inputs > 0 && skills > inputs, inputs + " " + skills);
        ReadingPlace.Place place = ReadingPlace.of(p, skills + 17);
        assertEquals(2, place.heading());
        assertEquals(17, place.below(), 1e-9);

        p.setText(page("a long name of an action that wraps over two or three lines in this narrow pane"));
        double skillsNow = ReadingPlace.top(p, new ReadingPlace.Place(2, 0, 0));
        assertTrue(skillsNow > skills, "the wrapped line pushes the section down: " + skillsNow + " vs " + skills);
        assertEquals(skillsNow + 17, ReadingPlace.top(p, place), 1e-9);
    }

    private static String ranking(String second) {
        StringBuilder b = new StringBuilder("<html><body style='font-family:sans-serif;font-size:10px'>"
                + "<p><b>Scores behind the choice</b></p><table cellspacing=0 cellpadding=1>");
        for (int r = 1; r <= 20; r++) {
            b.append("<tr><td align=right>").append(r).append(".</td><td>")
                    .append(r == 2 ? second : "Chase ball").append("</td><td>0.0100</td></tr>");
        }
        return b.append("</table><p><b>Inputs (</b>set)</p></body></html>").toString();
    }

    private static double rowY(JEditorPane p, int row) throws Exception {
        String text = p.getDocument().getText(0, p.getDocument().getLength());
        return p.modelToView2D(text.indexOf("\n" + row + ".") + 1).getY();
    }

    @Test
    void theRowBeingReadStaysPutWhenARowAboveItWraps() throws Exception {
        JEditorPane p = pane(ranking("Chase ball"));
        double row9 = rowY(p, 9);
        ReadingPlace.Place place = ReadingPlace.of(p, row9 + 4);
        p.setText(ranking("Play man to man defense, a name long enough to wrap in this narrow pane"));
        double row9Now = rowY(p, 9);
        assertTrue(row9Now > row9, "the wrapped row pushes the rows below down: " + row9Now + " vs " + row9);
        assertEquals(row9Now + 4, ReadingPlace.top(p, place), 1e-9);
    }

    @Test
    void aPathThatLeadsIntoAnotherSectionIsNotFollowed() throws Exception {
        JEditorPane p = pane(ranking("Chase ball"));
        double row9 = rowY(p, 9);
        ReadingPlace.Place place = ReadingPlace.of(p, row9 + 4);
        // A paragraph more above the ranking: the same child indices now lead one element
        // earlier, so the heading decides.
        p.setText(ranking("Chase ball").replace("<body style='font-family:sans-serif;font-size:10px'>",
                "<body style='font-family:sans-serif;font-size:10px'><p>Doing: Turning</p>"));
        double heading = ReadingPlace.top(p, new ReadingPlace.Place(0, 0, -1));
        double top = ReadingPlace.top(p, place);
        assertTrue(top >= heading, "still under the ranking's heading: " + top + " vs " + heading);
        assertEquals(0, ReadingPlace.of(p, top).heading());
    }

    @Test
    void aboveTheFirstHeadingOrWithoutItThePixelsStay() {
        JEditorPane p = pane(page("Positioning"));
        ReadingPlace.Place top = ReadingPlace.of(p, 3);
        assertEquals(-1, top.heading());
        p.setText(page("a long name of an action that wraps over two or three lines in this narrow pane"));
        assertEquals(3, ReadingPlace.top(p, top), 1e-9);
        ReadingPlace.Place gone = new ReadingPlace.Place(0, 5, 123);
        assertEquals(123, ReadingPlace.top(p, gone), 1e-9, "no ranking on this page: the old position");
    }

    @Test
    void theInspectorsPagesHaveTheHeadings() {
        int i = 6;
        Frame f = new Frame();
        InspectorTextTest.REPLAY.sample(20, f);
        DecisionRecord d = InspectorTextTest.REPLAY.decisionAt(i, 20);
        JEditorPane p = pane(InspectorText.html(InspectorTextTest.REPLAY.info(), f, i, d));
        double last = -1;
        for (int h = 0; h < ReadingPlace.HEADINGS.length; h++) {
            double y = ReadingPlace.top(p, new ReadingPlace.Place(h, 0, -1));
            assertTrue(y > last, ReadingPlace.HEADINGS[h] + " at " + y + " after " + last);
            last = y;
        }
    }
}
