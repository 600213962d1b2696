package qsoccer.experiment;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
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
 * matches, a line per variant with its band over seeds, and the rule and random teams as
 * reference lines; thesis Figure 5-4), the same for the goal difference per match (which shows
 * learning while no variant wins yet), and the knowledge curve (thesis Figure 5-5). Each axis
 * spans the data, bands and reference lines with a little room; each variant has its own colour
 * and marker shape, so that the lines can be told apart in grey print too.
 */
public final class Charts {
    public static final int WIDTH = 1200;
    public static final int HEIGHT = 800;
    // The plot area.
    static final int LEFT = 125;
    static final int RIGHT = WIDTH - 260;
    static final int TOP = 70;
    static final int BOTTOM = HEIGHT - 90;
    /** The data keep this far inside the plot's frame, so that a marker at a limit is whole and off the axes. */
    static final int INSET = 28;
    private static final Color[] COLOURS = {
        new Color(0xD62728), new Color(0x1F77B4), new Color(0x2CA02C), new Color(0x9467BD),
        new Color(0xFF7F0E), new Color(0x8C564B), new Color(0xE377C2), new Color(0x17BECF),
    };
    /** The marker of the k-th variant (with its colour, k modulo the count). */
    enum Marker { CIRCLE, SQUARE, TRIANGLE, DIAMOND, TRIANGLE_DOWN, PENTAGON, PLUS, STAR }
    /**
     * Markers of neighbouring variants are this many pixels apart (fewer when there are many,
     * all within the inset), so that equal values stay visible.
     */
    static final int DODGE = 11;
    /** Fewer seeds than this give no 95 % band worth drawing (with 2, the t interval is 12.7 standard errors wide). */
    static final int MIN_SEEDS_FOR_INTERVAL = 3;

    private Charts() {}

    /**
     * One variant's curve: x values with a mean and a band per point. {@code fromRandom} marks a
     * first point at 0 training matches taken from the random team's rows (the variant has no
     * row of its own there).
     */
    record Series(String name, double[] x, Stats.Interval[] y, boolean fromRandom) {
    }

    /**
     * Mean and band over seeds of a figure, per block, for each variant. The point at 0 training
     * matches is the variant's own block-0 row if it has one, else the random team's (an
     * untrained learner plays uniformly random legal actions, which is what the random team
     * does), else none.
     */
    static List<Series> series(List<ResultRow> rows, List<String> variants, ToDoubleFunction<ResultRow> f) {
        double[] random = rows.stream().filter(r -> r.variant().equals("random")).mapToDouble(f).toArray();
        List<Series> out = new ArrayList<>();
        for (String v : variants) {
            Map<Integer, List<ResultRow>> byBlock = new LinkedHashMap<>();
            for (ResultRow r : rows) {
                if (r.variant().equals(v)) {
                    byBlock.computeIfAbsent(r.block(), k -> new ArrayList<>()).add(r);
                }
            }
            boolean fromRandom = !byBlock.containsKey(0) && random.length > 0;
            List<Double> xs = new ArrayList<>();
            List<Stats.Interval> ys = new ArrayList<>();
            if (fromRandom) {
                xs.add(0.0);
                ys.add(band(random));
            }
            byBlock.entrySet().stream().sorted(Map.Entry.comparingByKey()).forEach(e -> {
                xs.add((double) e.getValue().get(0).trainingMatches());
                ys.add(band(e.getValue().stream().mapToDouble(f).toArray()));
            });
            out.add(new Series(v, xs.stream().mapToDouble(Double::doubleValue).toArray(),
                    ys.toArray(new Stats.Interval[0]), fromRandom));
        }
        return out;
    }

    /**
     * The mean of a figure over seeds with its band: the 95 % t interval from
     * {@link #MIN_SEEDS_FOR_INTERVAL} seeds on, the range of the seeds below that.
     */
    static Stats.Interval band(double[] values) {
        if (values.length >= MIN_SEEDS_FOR_INTERVAL) {
            return Stats.meanInterval(values);
        }
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double v : values) {
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        return new Stats.Interval(Stats.meanInterval(values).mean(), lo, hi);
    }

    /** The opponent the rows were played against, for a title: the rule-based team, or its level. */
    static String opponentName(List<ResultRow> rows) {
        String o = rows.isEmpty() ? "rule" : rows.get(0).opponent();
        return o.equals("rule") ? "the rule-based team" : o;
    }

    /** The learning curve. */
    public static void learningCurve(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::winRate);
        Map<String, Double> refs = references(rows, ResultRow::winRate);
        double[] range = dataRange(s, refs);
        // A share: from 0, at most 100 %.
        double[] a = axis(0, Math.min(1, Math.max(range[1], 0.01)), 0, 1);
        draw(s, refs, "Win rate against " + opponentName(rows), "training matches",
                new YAxis("win rate", a[0], a[1], a[2], v -> percent(v, a[2]), v -> percent(v, 0.001)), seeds(rows, variants),
                file);
    }

    /**
     * The goal difference per match against the rule team, as the learning curve draws the win
     * rate. The axis spans every mean, band and reference line, and always 0.
     */
    public static void goalDifference(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::goalDifferencePerMatch);
        Map<String, Double> refs = references(rows, ResultRow::goalDifferencePerMatch);
        double[] range = dataRange(s, refs);
        double[] a = axis(Math.min(0, range[0]), Math.max(0, range[1]), Double.NEGATIVE_INFINITY,
                Double.POSITIVE_INFINITY);
        draw(s, refs, "Goal difference per match against " + opponentName(rows), "training matches",
                new YAxis("goals for minus against, per match", a[0], a[1], a[2], v -> goals(v, a[2]), Charts::signed),
                seeds(rows, variants), file);
    }

    /** The knowledge curve. */
    public static void knowledge(List<ResultRow> rows, List<String> variants, Path file) {
        List<Series> s = series(rows, variants, ResultRow::knowledge);
        double[] range = dataRange(s, Map.of());
        double[] a = axis(0, Math.max(1, range[1]), 0, Double.POSITIVE_INFINITY);
        draw(s, Map.of(), "Knowledge: distinct training data gathered by Q-learning", "training matches",
                new YAxis("knowledge (distinct data)", a[0], a[1], a[2], v -> String.format(Locale.ROOT, "%,.0f", v),
                        null), seeds(rows, variants), file);
    }

    /** The fewest seeds behind any variant's point: what the bands' note says they are over. */
    private static int seeds(List<ResultRow> rows, List<String> variants) {
        int fewest = Integer.MAX_VALUE;
        for (String v : variants) {
            Map<Integer, Integer> perBlock = new LinkedHashMap<>();
            for (ResultRow r : rows) {
                if (r.variant().equals(v)) {
                    perBlock.merge(r.block(), 1, Integer::sum);
                }
            }
            for (int n : perBlock.values()) {
                fewest = Math.min(fewest, n);
            }
        }
        return fewest == Integer.MAX_VALUE ? 0 : fewest;
    }

    /** The least and greatest of every finite mean, band end and reference value; {0, 0} for none. */
    static double[] dataRange(List<Series> series, Map<String, Double> refs) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (Series x : series) {
            for (Stats.Interval i : x.y()) {
                for (double v : new double[] {i.mean(), i.low(), i.high()}) {
                    if (Double.isFinite(v)) {
                        lo = Math.min(lo, v);
                        hi = Math.max(hi, v);
                    }
                }
            }
        }
        for (double r : refs.values()) {
            if (Double.isFinite(r)) {
                lo = Math.min(lo, r);
                hi = Math.max(hi, r);
            }
        }
        return lo > hi ? new double[] {0, 0} : new double[] {lo, hi};
    }

    /**
     * An axis over [lo, hi] with a tenth of the span to spare at a free end (one at a limit of
     * the figure's own range, as 0 % for a win rate, stays there), on round grid steps (1, 2,
     * 5 times a power of ten, at most about eight of them) with both ends on a step, so that 0
     * is on a grid line whenever it is in view: {min, max, step}.
     */
    static double[] axis(double lo, double hi, double floor, double ceiling) {
        double span = hi - lo;
        double pad = span > 0 ? span / 10 : Math.max(Math.abs(hi) / 10, 0.5);
        double a = lo <= floor ? floor : Math.max(floor, lo - pad);
        double b = hi >= ceiling ? ceiling : Math.min(ceiling, hi + pad);
        double step = niceStep((b - a) / 8);
        double min = Math.floor(a / step + 1e-9) * step;
        double max = Math.ceil(b / step - 1e-9) * step;
        return new double[] {Math.max(floor, min), Math.min(ceiling, max), step};
    }

    /** A win rate as a percentage, with as many decimals as the grid step needs. */
    private static String percent(double v, double step) {
        int decimals = step >= 0.01 - 1e-12 ? 0 : step >= 0.001 - 1e-12 ? 1 : 2;
        return String.format(Locale.ROOT, "%." + decimals + "f %%", v * 100);
    }

    /** A grid line's goal difference: 0, or signed with the decimals the step needs. */
    private static String goals(double v, double step) {
        if (Math.abs(v) < step / 1000) {
            return "0";
        }
        int decimals = step >= 1 - 1e-12 ? 0 : step >= 0.1 - 1e-12 ? 1 : 2;
        return String.format(Locale.ROOT, "%+." + decimals + "f", v);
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
     * The vertical axis: its label and range, the grid's step, how a grid line's value and a
     * reference line's value in the legend are written (a null legend format: a chart of counts,
     * without reference lines).
     */
    private record YAxis(String label, double min, double max, double step, DoubleFunction<String> tick,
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

    /** The marker of the variant drawn k-th. */
    static Marker marker(int k) {
        return Marker.values()[k % Marker.values().length];
    }

    /** A marker's outline centred on (x, y), about {@code r} pixels in radius. */
    static Shape markerShape(Marker m, double x, double y, double r) {
        return switch (m) {
            case CIRCLE -> new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r);
            case SQUARE -> new Rectangle2D.Double(x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
            case TRIANGLE -> polygon(x, y, r * 1.2, 3, -Math.PI / 2);
            case TRIANGLE_DOWN -> polygon(x, y, r * 1.2, 3, Math.PI / 2);
            case DIAMOND -> polygon(x, y, r * 1.25, 4, -Math.PI / 2);
            case PENTAGON -> polygon(x, y, r * 1.1, 5, -Math.PI / 2);
            case PLUS -> plus(x, y, r * 1.2);
            case STAR -> star(x, y, r * 1.35);
        };
    }

    private static Shape polygon(double x, double y, double r, int corners, double first) {
        Path2D.Double p = new Path2D.Double();
        for (int k = 0; k < corners; k++) {
            double a = first + 2 * Math.PI * k / corners;
            if (k == 0) {
                p.moveTo(x + r * Math.cos(a), y + r * Math.sin(a));
            } else {
                p.lineTo(x + r * Math.cos(a), y + r * Math.sin(a));
            }
        }
        p.closePath();
        return p;
    }

    private static Shape plus(double x, double y, double r) {
        double t = r * 0.38;
        Path2D.Double p = new Path2D.Double();
        double[][] corners = {{-t, -r}, {t, -r}, {t, -t}, {r, -t}, {r, t}, {t, t}, {t, r}, {-t, r}, {-t, t}, {-r, t},
            {-r, -t}, {-t, -t}};
        p.moveTo(x + corners[0][0], y + corners[0][1]);
        for (int k = 1; k < corners.length; k++) {
            p.lineTo(x + corners[k][0], y + corners[k][1]);
        }
        p.closePath();
        return p;
    }

    private static Shape star(double x, double y, double r) {
        Path2D.Double p = new Path2D.Double();
        for (int k = 0; k < 10; k++) {
            double a = -Math.PI / 2 + Math.PI * k / 5;
            double rr = k % 2 == 0 ? r : r * 0.45;
            if (k == 0) {
                p.moveTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
            } else {
                p.lineTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
            }
        }
        p.closePath();
        return p;
    }

    /** A chart's drawing surface: anti-aliased, on white. */
    static Graphics2D canvas(BufferedImage img) {
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        return g;
    }

    /** The horizontal offset of the k-th of n variants' markers, centred on the true x. */
    static int dodge(int k, int n) {
        double step = n <= 1 ? 0 : Math.min(DODGE, (2.0 * INSET - 12) / (n - 1));
        return (int) Math.round((k - (n - 1) / 2.0) * step);
    }

    private static void draw(List<Series> series, Map<String, Double> refs, String title, String xLabel, YAxis axis,
                             int seeds, Path file) {
        final double yMin = axis.min();
        final double yMax = axis.max();
        BufferedImage img = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = canvas(img);
        double xMax = 1;
        for (Series s : series) {
            for (double x : s.x()) {
                xMax = Math.max(xMax, x);
            }
        }
        final double xm = xMax;
        java.util.function.DoubleUnaryOperator px = x -> px(x, xm);
        java.util.function.DoubleUnaryOperator py = y -> py(clamp(y, yMin, yMax), yMin, yMax);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 24));
        g.setColor(Color.BLACK);
        g.drawString(title, LEFT, 45);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 16));
        FontMetrics fm = g.getFontMetrics();
        // Grid and axes.
        int lines = (int) Math.round((yMax - yMin) / axis.step());
        for (int k = 0; k <= lines; k++) {
            double y = yMin + axis.step() * k;
            int yy = (int) py.applyAsDouble(y);
            g.setColor(new Color(0xE6E6E6));
            g.drawLine(LEFT, yy, RIGHT, yy);
            g.setColor(Color.DARK_GRAY);
            String lab = axis.tick().apply(y);
            g.drawString(lab, LEFT - 12 - fm.stringWidth(lab), yy + 5);
        }
        // Ticks at round numbers of training matches (0, 10, 20 ...), at most about ten.
        double step = Math.max(1, niceStep(xMax / 10));
        for (int k = 0; k * step <= xMax + 1e-9; k++) {
            double x = k * step;
            int xx = (int) px.applyAsDouble(x);
            g.setColor(new Color(0xE6E6E6));
            g.drawLine(xx, TOP, xx, BOTTOM);
            g.setColor(Color.DARK_GRAY);
            String lab = String.format(Locale.ROOT, "%.0f", x);
            g.drawString(lab, xx - fm.stringWidth(lab) / 2, BOTTOM + 24);
        }
        if (yMin < 0 && yMax > 0) {
            // The line between winning and losing.
            g.setColor(Color.GRAY);
            int y0 = (int) py.applyAsDouble(0);
            g.drawLine(LEFT, y0, RIGHT, y0);
        }
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(1.5f));
        g.drawLine(LEFT, BOTTOM, RIGHT, BOTTOM);
        g.drawLine(LEFT, TOP, LEFT, BOTTOM);
        g.drawString(xLabel, (LEFT + RIGHT) / 2 - fm.stringWidth(xLabel) / 2, BOTTOM + 55);
        Graphics2D gy = (Graphics2D) g.create();
        gy.rotate(-Math.PI / 2);
        gy.drawString(axis.label(), -(TOP + BOTTOM) / 2 - fm.stringWidth(axis.label()) / 2, 22);
        gy.dispose();

        // Reference lines under the curves, so that a curve on one stays visible.
        float[] dash = {10f, 8f};
        for (Map.Entry<String, Double> ref : refs.entrySet()) {
            g.setColor(ref.getKey().startsWith("rule") ? Color.BLACK : Color.GRAY);
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, dash, 0f));
            int yy = (int) py.applyAsDouble(ref.getValue());
            g.drawLine(LEFT, yy, RIGHT, yy);
        }

        // Each band lightly filled and outlined in its colour (translucent fills of several
        // variants over each other blend into grey otherwise), then every line over the bands.
        int n = series.size();
        List<List<double[]>> points = new ArrayList<>();
        for (int c = 0; c < n; c++) {
            Series s = series.get(c);
            List<double[]> pts = new ArrayList<>();
            for (int i = 0; i < s.x().length; i++) {
                Stats.Interval iv = s.y()[i];
                if (iv == null || !Double.isFinite(iv.mean())) {
                    continue;
                }
                pts.add(new double[] {px.applyAsDouble(s.x()[i]) + dodge(c, n), py.applyAsDouble(iv.high()),
                    py.applyAsDouble(iv.low()), py.applyAsDouble(iv.mean()), i});
            }
            points.add(pts);
            Color col = COLOURS[c % COLOURS.length];
            Polygon band = new Polygon();
            for (double[] p : pts) {
                band.addPoint((int) Math.round(p[0]), (int) Math.round(p[1]));
            }
            for (int i = pts.size() - 1; i >= 0; i--) {
                band.addPoint((int) Math.round(pts.get(i)[0]), (int) Math.round(pts.get(i)[2]));
            }
            // Fainter the more bands there are, so that where they cross the colours still show.
            g.setColor(new Color(col.getRed(), col.getGreen(), col.getBlue(), Math.max(12, 56 / Math.max(1, n))));
            g.fillPolygon(band);
            g.setColor(new Color(col.getRed(), col.getGreen(), col.getBlue(), 110));
            g.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 10f, new float[] {4f, 3f},
                    0f));
            for (int i = 1; i < pts.size(); i++) {
                for (int edge = 1; edge <= 2; edge++) {
                    g.drawLine((int) Math.round(pts.get(i - 1)[0]), (int) Math.round(pts.get(i - 1)[edge]),
                            (int) Math.round(pts.get(i)[0]), (int) Math.round(pts.get(i)[edge]));
                }
            }
            // A band at a single point (one block) is a bar.
            if (pts.size() == 1) {
                double[] p = pts.get(0);
                g.drawLine((int) Math.round(p[0]), (int) Math.round(p[1]), (int) Math.round(p[0]), (int) Math.round(p[2]));
            }
        }
        for (int c = 0; c < n; c++) {
            Series s = series.get(c);
            List<double[]> pts = points.get(c);
            Color col = COLOURS[c % COLOURS.length];
            g.setColor(col);
            g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            for (int i = 1; i < pts.size(); i++) {
                g.drawLine((int) Math.round(pts.get(i - 1)[0]), (int) Math.round(pts.get(i - 1)[3]),
                        (int) Math.round(pts.get(i)[0]), (int) Math.round(pts.get(i)[3]));
            }
            for (double[] p : pts) {
                boolean borrowed = s.fromRandom() && p[4] == 0;
                drawMarker(g, marker(c), col, p[0], p[3], borrowed);
            }
        }

        // The legend: each variant's line and marker, the reference lines, then the notes.
        int legendX = RIGHT + 25;
        int legendY = TOP + 10;
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 16));
        for (int c = 0; c < n; c++) {
            Color col = COLOURS[c % COLOURS.length];
            g.setColor(col);
            g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.drawLine(legendX, legendY - 5, legendX + 30, legendY - 5);
            drawMarker(g, marker(c), col, legendX + 15, legendY - 5, false);
            g.setColor(Color.BLACK);
            g.drawString(series.get(c).name(), legendX + 40, legendY);
            legendY += 28;
        }
        for (Map.Entry<String, Double> ref : refs.entrySet()) {
            g.setColor(ref.getKey().startsWith("rule") ? Color.BLACK : Color.GRAY);
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, dash, 0f));
            g.drawLine(legendX, legendY - 5, legendX + 30, legendY - 5);
            g.setColor(Color.BLACK);
            g.drawString(ref.getKey() + " (" + axis.legend().apply(ref.getValue()) + ")", legendX + 40, legendY);
            legendY += 28;
        }
        g.setColor(Color.DARK_GRAY);
        g.setFont(new Font(Font.SANS_SERIF, Font.ITALIC, 14));
        legendY += 6;
        boolean bands = series.stream().anyMatch(x -> java.util.Arrays.stream(x.y())
                .anyMatch(i -> i != null && i.high() > i.low()));
        if (bands) {
            String note = seeds >= MIN_SEEDS_FOR_INTERVAL ? "bands: 95 % interval over " + seeds + " seeds"
                    : "bands: the range of the " + seeds + " seeds (too few for a 95 % interval)";
            legendY = note(g, note, legendX, legendY, WIDTH - legendX - 12);
        }
        if (series.stream().anyMatch(Series::fromRandom)) {
            legendY = note(g, "hollow markers at 0 training matches: the random team's value, which is the"
                    + " untrained learners' (they play uniformly random legal actions)", legendX, legendY + 6,
                    WIDTH - legendX - 12);
        }
        g.dispose();
        PngFiles.write(img, file);
    }

    /** The pixel column of {@code x} training matches on an axis that ends at {@code xMax}. */
    static double px(double x, double xMax) {
        return LEFT + INSET + (RIGHT - LEFT - 2.0 * INSET) * x / xMax;
    }

    /** The pixel row of {@code y} on an axis from {@code min} to {@code max}. */
    static double py(double y, double min, double max) {
        return BOTTOM - INSET - (BOTTOM - TOP - 2.0 * INSET) * (y - min) / (max - min);
    }

    // Only a win rate's or a count's band reaches past its axis (below 0, above 100 %): it stops there.
    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    private static void drawMarker(Graphics2D g, Marker m, Color col, double x, double y, boolean hollow) {
        Shape s = markerShape(m, x, y, 6);
        g.setStroke(new BasicStroke(1.5f));
        g.setColor(hollow ? Color.WHITE : col);
        g.fill(s);
        g.setColor(hollow ? col : Color.WHITE);
        g.draw(s);
        if (hollow) {
            // A white fill with a coloured edge: the point is borrowed, not measured for this variant.
            g.setStroke(new BasicStroke(2f));
            g.draw(s);
        }
    }

    /** Writes a note in lines no wider than {@code width}; returns the baseline after it. */
    private static int note(Graphics2D g, String text, int x, int y, int width) {
        FontMetrics fm = g.getFontMetrics();
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            if (line.length() > 0 && fm.stringWidth(line + " " + word) > width) {
                g.drawString(line.toString(), x, y);
                y += fm.getHeight();
                line.setLength(0);
            }
            line.append(line.length() > 0 ? " " : "").append(word);
        }
        if (line.length() > 0) {
            g.drawString(line.toString(), x, y);
            y += fm.getHeight();
        }
        return y;
    }
}
