package qsoccer.experiment;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.DoubleFunction;
import java.util.function.ToDoubleFunction;

import qsoccer.io.PngFiles;

/**
 * Draws the experiment's charts with Java2D: the learning curve (win rate against training
 * matches, a line per variant with its 95 % band over seeds, and the rule and random teams as
 * reference lines; thesis Figure 5-4), the same for the goal difference per match (which shows
 * learning while no variant wins yet), and the knowledge curve (thesis Figure 5-5).
 */
public final class Charts {
    public static final int WIDTH = 1200;
    public static final int HEIGHT = 800;
    private static final Color[] COLOURS = {
        new Color(0xD62728), new Color(0x1F77B4), new Color(0x2CA02C), new Color(0x9467BD),
        new Color(0xFF7F0E), new Color(0x8C564B), new Color(0xE377C2), new Color(0x17BECF),
    };

    private Charts() {}

    /** One variant's curve: x values with a mean and a band per point. */
    record Series(String name, double[] x, Stats.Interval[] y) {
    }

    /** Mean and band over seeds of a figure, per block, for each variant (reference rows left out). */
    static List<Series> series(List<ResultRow> rows, List<String> variants, ToDoubleFunction<ResultRow> f) {
        List<Series> out = new ArrayList<>();
        for (String v : variants) {
            Map<Integer, List<ResultRow>> byBlock = new LinkedHashMap<>();
            for (ResultRow r : rows) {
                if (r.variant().equals(v) && r.block() > 0) {
                    byBlock.computeIfAbsent(r.block(), k -> new ArrayList<>()).add(r);
                }
            }
            double[] x = new double[byBlock.size() + 1];
            Stats.Interval[] y = new Stats.Interval[byBlock.size() + 1];
            int i = 1;
            for (List<ResultRow> rs : byBlock.values()) {
                double[] vals = rs.stream().mapToDouble(f).toArray();
                x[i] = rs.get(0).trainingMatches();
                y[i] = Stats.meanInterval(vals);
                i++;
            }
            x[0] = 0;
            y[0] = null;
            out.add(new Series(v, x, y));
        }
        return out;
    }

    /** The learning curve. */
    public static void learningCurve(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::winRate);
        draw(s, references(rows, ResultRow::winRate), "Win rate against the rule-based team", "training matches",
                new YAxis("win rate", 0, 1, 10, PERCENT, PERCENT), file);
    }

    /**
     * The goal difference per match against the rule team, as the learning curve draws the win
     * rate. The axis spans every mean and reference line, and always 0, with half a goal to
     * spare; a band wider than that is cut at the axis (with two seeds a 95 % band is 12.7
     * standard errors wide each way and would squash the curves).
     */
    public static void goalDifference(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::goalDifferencePerMatch);
        Map<String, Double> refs = references(rows, ResultRow::goalDifferencePerMatch);
        double lo = 0;
        double hi = 0;
        for (Series x : s) {
            for (Stats.Interval i : x.y()) {
                if (i != null && Double.isFinite(i.mean())) {
                    lo = Math.min(lo, i.mean());
                    hi = Math.max(hi, i.mean());
                }
            }
        }
        for (double r : refs.values()) {
            if (Double.isFinite(r)) {
                lo = Math.min(lo, r);
                hi = Math.max(hi, r);
            }
        }
        // Grid lines on whole goals, one per 1, 2, 5 ... goals so that there are at most ten,
        // with both ends on one, so that 0 is always on a line.
        double step = Math.max(1, niceStep((Math.ceil(hi + 0.5) - Math.floor(lo - 0.5)) / 10));
        double yMin = Math.min(-step, Math.floor((lo - 0.5) / step) * step);
        double yMax = Math.max(step, Math.ceil((hi + 0.5) / step) * step);
        int lines = (int) Math.round((yMax - yMin) / step);
        draw(s, refs, "Goal difference per match against the rule-based team", "training matches",
                new YAxis("goals for minus against, per match", yMin, yMax, lines,
                        v -> Math.abs(v) < 1e-9 ? "0" : String.format(Locale.ROOT, "%+.0f", v), Charts::signed),
                file);
    }

    /** A goal difference to two decimals with its sign, and 0.00 for one that rounds to zero. */
    static String signed(double v) {
        String t = String.format(Locale.ROOT, "%+.2f", v);
        return t.equals("-0.00") || t.equals("+0.00") ? "0.00" : t;
    }

    /** The rule and random teams' mean of a figure, for dashed reference lines. */
    private static Map<String, Double> references(List<ResultRow> rows, ToDoubleFunction<ResultRow> f) {
        Map<String, Double> refs = new LinkedHashMap<>();
        for (String ref : List.of("rule", "random")) {
            double[] w = rows.stream().filter(r -> r.variant().equals(ref)).mapToDouble(f).toArray();
            if (w.length > 0) {
                refs.put(ref + " team", Stats.meanInterval(w).mean());
            }
        }
        return refs;
    }

    private static final DoubleFunction<String> PERCENT = v -> String.format(Locale.ROOT, "%.0f %%", v * 100);

    /** The knowledge curve. */
    public static void knowledge(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::knowledge);
        double max = 1;
        for (Series x : s) {
            for (Stats.Interval i : x.y()) {
                if (i != null) {
                    max = Math.max(max, i.high());
                }
            }
        }
        draw(s, Map.of(), "Knowledge: distinct training data gathered by Q-learning", "training matches",
                new YAxis("knowledge (distinct data)", 0, niceCeil(max), 10,
                        v -> String.format(Locale.ROOT, "%,.0f", v), null), file);
    }

    static double niceCeil(double v) {
        double p = Math.pow(10, Math.floor(Math.log10(v)));
        for (double m : new double[] {1, 2, 2.5, 5, 10}) {
            if (m * p >= v) {
                return m * p;
            }
        }
        return 10 * p;
    }

    /**
     * The vertical axis: its label and range, the grid's intervals, how a grid line's value and a
     * reference line's value in the legend are written (a null legend format: a chart of counts,
     * without reference lines or the bands' note).
     */
    private record YAxis(String label, double min, double max, int lines, DoubleFunction<String> tick,
                         DoubleFunction<String> legend) {}

    /** The least of 1, 2, 5, 10, 20, 50, ... that is at least {@code v}: a step for axis ticks. */
    static double niceStep(double v) {
        double p = Math.pow(10, Math.floor(Math.log10(Math.max(v, 1e-9))));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * p >= v - 1e-9) {
                return m * p;
            }
        }
        return 10 * p;
    }

    private static void draw(List<Series> series, Map<String, Double> refs, String title, String xLabel, YAxis axis,
                             Path file) {
        final double yMin = axis.min();
        final double yMax = axis.max();
        BufferedImage img = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, WIDTH, HEIGHT);
        int left = 125;
        int right = WIDTH - 260;
        int top = 70;
        int bottom = HEIGHT - 90;
        double xMax = 1;
        for (Series s : series) {
            for (double x : s.x()) {
                xMax = Math.max(xMax, x);
            }
        }
        final double xm = xMax;
        java.util.function.DoubleUnaryOperator px = x -> left + (right - left) * x / xm;
        java.util.function.DoubleUnaryOperator py = y -> bottom - (bottom - top) * (y - yMin) / (yMax - yMin);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 24));
        g.setColor(Color.BLACK);
        g.drawString(title, left, 45);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 16));
        FontMetrics fm = g.getFontMetrics();
        // Grid and axes.
        for (int k = 0; k <= axis.lines(); k++) {
            double y = yMin + (yMax - yMin) * k / axis.lines();
            int yy = (int) py.applyAsDouble(y);
            g.setColor(new Color(0xE6E6E6));
            g.drawLine(left, yy, right, yy);
            g.setColor(Color.DARK_GRAY);
            String lab = axis.tick().apply(y);
            g.drawString(lab, left - 12 - fm.stringWidth(lab), yy + 5);
        }
        // Ticks at round numbers of training matches (0, 10, 20 ...), at most about ten.
        double step = Math.max(1, niceStep(xMax / 10));
        for (int k = 0; k * step <= xMax + 1e-9; k++) {
            double x = k * step;
            int xx = (int) px.applyAsDouble(x);
            g.setColor(new Color(0xE6E6E6));
            g.drawLine(xx, top, xx, bottom);
            g.setColor(Color.DARK_GRAY);
            String lab = String.format(Locale.ROOT, "%.0f", x);
            g.drawString(lab, xx - fm.stringWidth(lab) / 2, bottom + 24);
        }
        if (yMin < 0 && yMax > 0) {
            // The line between winning and losing.
            g.setColor(Color.GRAY);
            int y0 = (int) py.applyAsDouble(0);
            g.drawLine(left, y0, right, y0);
        }
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(1.5f));
        g.drawLine(left, bottom, right, bottom);
        g.drawLine(left, top, left, bottom);
        g.drawString(xLabel, (left + right) / 2 - fm.stringWidth(xLabel) / 2, bottom + 55);
        Graphics2D gy = (Graphics2D) g.create();
        gy.rotate(-Math.PI / 2);
        gy.drawString(axis.label(), -(top + bottom) / 2 - fm.stringWidth(axis.label()) / 2, 22);
        gy.dispose();
        // Bands, then lines.
        int legendY = top + 10;
        int c = 0;
        for (Series s : series) {
            Color col = COLOURS[c++ % COLOURS.length];
            Polygon band = new Polygon();
            List<int[]> pts = new ArrayList<>();
            for (int i = 0; i < s.x().length; i++) {
                Stats.Interval iv = s.y()[i];
                if (iv == null) {
                    continue;
                }
                pts.add(new int[] {(int) px.applyAsDouble(s.x()[i]), (int) py.applyAsDouble(clamp(iv.high(), yMin, yMax)),
                    (int) py.applyAsDouble(clamp(iv.low(), yMin, yMax)), (int) py.applyAsDouble(iv.mean())});
            }
            for (int[] p : pts) {
                band.addPoint(p[0], p[1]);
            }
            for (int i = pts.size() - 1; i >= 0; i--) {
                band.addPoint(pts.get(i)[0], pts.get(i)[2]);
            }
            g.setColor(new Color(col.getRed(), col.getGreen(), col.getBlue(), 50));
            g.fillPolygon(band);
            g.setColor(col);
            g.setStroke(new BasicStroke(3f));
            for (int i = 1; i < pts.size(); i++) {
                g.drawLine(pts.get(i - 1)[0], pts.get(i - 1)[3], pts.get(i)[0], pts.get(i)[3]);
            }
            for (int[] p : pts) {
                g.fillOval(p[0] - 5, p[3] - 5, 10, 10);
            }
            g.fillRect(right + 25, legendY - 10, 30, 6);
            g.setColor(Color.BLACK);
            g.drawString(s.name(), right + 65, legendY);
            legendY += 28;
        }
        float[] dash = {10f, 8f};
        for (Map.Entry<String, Double> ref : refs.entrySet()) {
            Color col = ref.getKey().startsWith("rule") ? Color.BLACK : Color.GRAY;
            g.setColor(col);
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, dash, 0f));
            int yy = (int) py.applyAsDouble(ref.getValue());
            g.drawLine(left, yy, right, yy);
            g.drawLine(right + 25, legendY - 7, right + 55, legendY - 7);
            g.setColor(Color.BLACK);
            g.drawString(ref.getKey() + " (" + axis.legend().apply(ref.getValue()) + ")", right + 65, legendY);
            legendY += 28;
        }
        boolean bands = series.stream().anyMatch(x -> java.util.Arrays.stream(x.y())
                .anyMatch(i -> i != null && i.high() > i.low()));
        if (axis.legend() != null && bands) {
            g.setColor(Color.DARK_GRAY);
            g.setFont(new Font(Font.SANS_SERIF, Font.ITALIC, 14));
            g.drawString("bands: 95 % over seeds", right + 25, legendY + 10);
        }
        g.dispose();
        PngFiles.write(img, file);
    }

    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }
}
