package qsoccer.experiment;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import qsoccer.io.PngFiles;

/**
 * Draws {@code ladder.png}: for each team, a bar per level of the rule team with its goal
 * difference per match at the last block and a whisker for its 95 % interval over seeds; the
 * levels are told apart by shade and hatching, so the chart reads in grey print too.
 */
public final class LadderChart {
    static final int WIDTH = 1200;
    static final int HEIGHT = 700;
    // Weakest level lightest: the eye reads the bars as steps up the ladder.
    private static final Color[] SHADES = {new Color(0xA6CEE3), new Color(0x1F78B4), new Color(0x08306B)};

    private LadderChart() {}

    /** Writes the chart of the cells of these teams against these levels. */
    public static void write(List<ResultRow> rows, List<String> teams, List<String> levels, Path file) {
        List<Ladder.Cell> cells = Ladder.cells(rows, teams, levels);
        double lo = 0;
        double hi = 0;
        for (Ladder.Cell c : cells) {
            Stats.Interval i = c.goalDiff();
            lo = Math.min(lo, Math.min(i.mean(), finiteOr(i.low(), i.mean())));
            hi = Math.max(hi, Math.max(i.mean(), finiteOr(i.high(), i.mean())));
        }
        double step = Math.max(0.5, Charts.niceStep((hi - lo) / 8));
        double yMin = Math.floor(lo / step) * step;
        double yMax = Math.ceil(hi / step) * step;
        if (yMax - yMin < step) {
            yMax = yMin + step;
        }
        BufferedImage img = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = Charts.canvas(img);
        int left = 110;
        int right = WIDTH - 290;
        int top = 70;
        int bottom = HEIGHT - 110;
        final double y0 = yMin;
        final double y1 = yMax;
        java.util.function.DoubleToIntFunction py = y -> (int) Math.round(bottom - (bottom - top) * (y - y0) / (y1 - y0));
        g.setColor(Color.BLACK);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 24));
        g.drawString("Goal difference per match against each level of the rule team", left, 42);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 16));
        FontMetrics fm = g.getFontMetrics();
        for (double y = yMin; y <= yMax + 1e-9; y += step) {
            int yy = py.applyAsInt(y);
            g.setColor(new Color(0xE6E6E6));
            g.drawLine(left, yy, right, yy);
            g.setColor(Color.DARK_GRAY);
            String lab = Math.abs(y) < 1e-9 ? "0" : String.format(Locale.ROOT, "%+.1f", y);
            g.drawString(lab, left - 10 - fm.stringWidth(lab), yy + 5);
        }
        Graphics2D gy = (Graphics2D) g.create();
        gy.rotate(-Math.PI / 2);
        String yLabel = "goals for minus against, per match (last block)";
        gy.drawString(yLabel, -(top + bottom) / 2 - fm.stringWidth(yLabel) / 2, 24);
        gy.dispose();
        List<String> shown = new ArrayList<>();
        for (String t : teams) {
            if (cells.stream().anyMatch(c -> c.team().equals(t))) {
                shown.add(t);
            }
        }
        double groupWidth = (right - left) / (double) Math.max(1, shown.size());
        double barWidth = Math.min(60, groupWidth * 0.8 / Math.max(1, levels.size()));
        int zero = py.applyAsInt(0);
        for (int ti = 0; ti < shown.size(); ti++) {
            String team = shown.get(ti);
            double gx = left + groupWidth * ti + (groupWidth - barWidth * levels.size()) / 2;
            for (int li = 0; li < levels.size(); li++) {
                Ladder.Cell c = Ladder.find(cells, team, levels.get(li));
                if (c == null) {
                    continue;
                }
                int x = (int) Math.round(gx + barWidth * li);
                int w = (int) Math.round(barWidth) - 4;
                int ym = py.applyAsInt(c.goalDiff().mean());
                int yTop = Math.min(ym, zero);
                int h = Math.max(1, Math.abs(ym - zero));
                g.setColor(SHADES[li % SHADES.length]);
                g.fillRect(x, yTop, w, h);
                hatch(g, li, x, yTop, w, h);
                g.setColor(Color.BLACK);
                g.setStroke(new BasicStroke(1f));
                g.drawRect(x, yTop, w, h);
                Stats.Interval i = c.goalDiff();
                if (Double.isFinite(i.low()) && i.high() > i.low()) {
                    int cx = x + w / 2;
                    g.setStroke(new BasicStroke(2f));
                    g.drawLine(cx, py.applyAsInt(i.low()), cx, py.applyAsInt(i.high()));
                    g.drawLine(cx - 6, py.applyAsInt(i.low()), cx + 6, py.applyAsInt(i.low()));
                    g.drawLine(cx - 6, py.applyAsInt(i.high()), cx + 6, py.applyAsInt(i.high()));
                }
            }
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(1f));
            int cx = (int) Math.round(left + groupWidth * (ti + 0.5));
            g.drawString(team, cx - fm.stringWidth(team) / 2, bottom + 28);
        }
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(1.5f));
        g.drawLine(left, zero, right, zero);
        g.drawLine(left, top, left, bottom);
        int ly = top + 10;
        for (int li = 0; li < levels.size(); li++) {
            g.setColor(SHADES[li % SHADES.length]);
            g.fillRect(right + 25, ly - 14, 30, 18);
            hatch(g, li, right + 25, ly - 14, 30, 18);
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(1f));
            g.drawRect(right + 25, ly - 14, 30, 18);
            g.drawString("against " + levels.get(li) + (levels.get(li).equals("rule") ? " (hard)" : ""), right + 65,
                    ly);
            ly += 30;
        }
        g.setColor(Color.DARK_GRAY);
        g.setFont(new Font(Font.SANS_SERIF, Font.ITALIC, 14));
        g.drawString("whiskers: 95 % over seeds", right + 25, ly + 6);
        g.drawString("above 0: the team outscores that level", left, bottom + 60);
        g.dispose();
        PngFiles.write(img, file);
    }

    /** Diagonal lines on every level but the first, a different slant per level, for grey print. */
    private static void hatch(Graphics2D g, int level, int x, int y, int w, int h) {
        if (level == 0) {
            return;
        }
        Graphics2D c = (Graphics2D) g.create();
        c.clipRect(x, y, w, h);
        c.setColor(level == 1 ? Color.WHITE : new Color(0x9ECAE1));
        c.setStroke(new BasicStroke(1.5f));
        int dir = level == 1 ? 1 : -1;
        for (int k = -h; k < w + h; k += 8) {
            c.drawLine(x + k, y + (dir > 0 ? h : 0), x + k + h, y + (dir > 0 ? 0 : h));
        }
        c.dispose();
    }

    private static double finiteOr(double v, double dflt) {
        return Double.isFinite(v) ? v : dflt;
    }
}
