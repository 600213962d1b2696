package qsoccer.view;

import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.Arrays;

import javax.swing.JEditorPane;
import javax.swing.text.BadLocationException;
import javax.swing.text.Document;
import javax.swing.text.Element;

/**
 * Keeps a reader's place in the inspector while its page updates: the line he is reading stays
 * where it was on screen, though the lines above it change height (an action's name that wraps
 * to a second line, a ranking that grows when the player gets the ball). The line is found by
 * its place in the page's structure (the k-th row of the n-th table), which the inspector's
 * pages for one player share; where the new page lacks it, by the section heading above it.
 */
final class ReadingPlace {
    /** The inspector's section headings, in page order, by which a place is kept. */
    static final String[] HEADINGS = {"Scores behind the choice", "Inputs (", "Skills ("};

    /**
     * A place in a page: the last heading at or above the top of the view ({@code -1} for none)
     * and how far below it the view starts, plus the view's top in pixels for a page without it;
     * and the element at the top of the view as child indices from the root ({@code line}, may be
     * empty) with how far below that element's start the view begins.
     */
    record Place(int heading, double below, double top, int[] line, double belowLine) {
        /** A place by heading alone. */
        Place(int heading, double below, double top) {
            this(heading, below, top, new int[0], 0);
        }
    }

    private ReadingPlace() {}

    /** The place of a view whose top is {@code top} pixels down the pane's current page. */
    static Place of(JEditorPane pane, double top) {
        int heading = headingAt(pane, top);
        double at = heading < 0 ? 0 : headingY(pane, text(pane), heading);
        // The element at the top of the view, as child indices from the root.
        int pos = pane.viewToModel2D(new Point2D.Double(1, top));
        Element e = pane.getDocument().getDefaultRootElement();
        int depth = 0;
        int[] path = new int[16];
        while (!e.isLeaf() && depth < path.length) {
            int k = e.getElementIndex(pos);
            if (k < 0) {
                break;
            }
            path[depth++] = k;
            e = e.getElement(k);
        }
        double y = yOf(pane, e.getStartOffset());
        if (Double.isNaN(y) || depth == 0) {
            return new Place(heading, top - at, top); // not laid out: the heading alone
        }
        return new Place(heading, top - at, top, Arrays.copyOf(path, depth), top - y);
    }

    /** Where the view's top goes in the pane's new page to show the same place. */
    static double top(JEditorPane pane, Place p) {
        double byLine = lineY(pane, p.line());
        // The same path can lead elsewhere in a page built otherwise (a paragraph more above it):
        // it counts only when it is still under the same heading.
        if (!Double.isNaN(byLine) && headingAt(pane, byLine) == p.heading()) {
            return byLine + p.belowLine();
        }
        if (p.heading() < 0) {
            return p.top();
        }
        double y = headingY(pane, text(pane), p.heading());
        return Double.isNaN(y) ? p.top() : y + p.below();
    }

    // The last heading at or above y in the pane's page, -1 for none.
    private static int headingAt(JEditorPane pane, double y) {
        String text = text(pane);
        int heading = -1;
        for (int h = 0; h < HEADINGS.length; h++) {
            double hy = headingY(pane, text, h);
            if (!Double.isNaN(hy) && hy <= y) {
                heading = h;
            }
        }
        return heading;
    }

    // The top of the element at this path of child indices, or NaN when the page has no such
    // element (fewer rows, another structure) or an empty path.
    private static double lineY(JEditorPane pane, int[] path) {
        if (path.length == 0) {
            return Double.NaN;
        }
        Element e = pane.getDocument().getDefaultRootElement();
        for (int k : path) {
            if (e.isLeaf() || k >= e.getElementCount()) {
                return Double.NaN;
            }
            e = e.getElement(k);
        }
        return e.isLeaf() ? yOf(pane, e.getStartOffset()) : Double.NaN;
    }

    private static String text(JEditorPane pane) {
        Document doc = pane.getDocument();
        try {
            return doc.getText(0, doc.getLength());
        } catch (BadLocationException e) {
            throw new IllegalStateException(e);
        }
    }

    // The top of heading h's line in the pane, or NaN when the page has no such heading or is
    // not laid out yet.
    private static double headingY(JEditorPane pane, String text, int h) {
        int at = text.indexOf(HEADINGS[h]);
        return at < 0 ? Double.NaN : yOf(pane, at);
    }

    // The top of the line holding this document offset, or NaN when the pane is not laid out.
    private static double yOf(JEditorPane pane, int offset) {
        try {
            Rectangle2D r = pane.modelToView2D(offset);
            return r == null ? Double.NaN : r.getY();
        } catch (BadLocationException e) {
            return Double.NaN;
        }
    }
}
