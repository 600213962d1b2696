package qsoccer.view;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Stroke;
import java.awt.geom.Arc2D;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.util.List;

import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Side;
import qsoccer.perception.Sensors;
import qsoccer.physics.Pitch;
import qsoccer.replay.Frame;
import qsoccer.replay.MatchInfo;

/**
 * Draws one moment of a match into any {@link Graphics2D} at any size: the pitch, the selected
 * player's view sectors, the players as numbered discs in team colours with a heading mark, the
 * ball with a shadow and a size that show its height, the ball-height strip, the scoreboard, and
 * the optional banner and help overlay. The viewer and the headless {@code render} share it.
 */
public final class FramePainter {
    private FramePainter() {}

    /** Shown radius of a player's disc in metres: larger than the 0.35 m body, to be readable. */
    static final double DISC_RADIUS = 1.1;
    /** Smallest disc radius in pixels. */
    static final double MIN_DISC_PIXELS = 5.5;
    /** Shown radius of the ball on the grass, in metres. */
    static final double BALL_RADIUS = 0.5;
    /** The height strip's scale runs to this height. */
    static final double STRIP_TOP = 6.0;

    /**
     * What to draw besides the frame.
     *
     * @param zones    draw the encoder's zones
     * @param selected the player whose view sectors to draw, or -1
     * @param status   text for the right of the scoreboard (speed, playing), or empty
     * @param banner   a large line over the pitch (a goal), or null
     * @param help     lines of the help overlay, or null for none
     */
    public record Overlay(boolean zones, int selected, String status, String banner, List<String> help) {
        /** Nothing but the frame. */
        public static final Overlay NONE = new Overlay(false, -1, "", null, null);
    }

    /** Paints the frame into a {@code width x height} canvas whose top-left is (0, 0). */
    public static Viewport paint(Graphics2D g, int width, int height, MatchInfo info, Frame f, Overlay o) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        Viewport v = Viewport.fit(width, height);
        g.setColor(Palette.BACKGROUND);
        g.fillRect(0, 0, width, height);
        boolean selected = o.selected() >= 0 && o.selected() < Match.PLAYERS;
        // With a player inspected, his own frame's zones: the encoder's view of the pitch for him.
        int attackSign = selected ? MatchInfo.side(o.selected()).attackSign() : 0;
        PitchPainter.paint(g, v, o.zones(), attackSign);
        if (selected) {
            sensors(g, v, info, f, o.selected(), false);
        }
        shadow(g, v, f);
        for (int i = 0; i < Match.PLAYERS; i++) {
            player(g, v, info, f, i, i == o.selected());
        }
        ball(g, v, f);
        if (selected) {
            sensors(g, v, info, f, o.selected(), true);
        }
        if (o.zones()) {
            PitchPainter.legend(g, v, attackSign);
        }
        strip(g, v, f);
        scoreboard(g, v, info, f, o.status());
        if (o.banner() != null) {
            banner(g, v, o.banner());
        }
        if (o.help() != null) {
            help(g, v, o.help());
        }
        return v;
    }

    /** The radius of a player's disc in pixels. */
    static double discPixels(Viewport v) {
        return Math.max(MIN_DISC_PIXELS, v.len(DISC_RADIUS));
    }

    /** The player whose disc is under a pixel, or -1 (the nearest one when discs overlap). */
    public static int playerAt(Viewport v, Frame f, double px, double py) {
        return playerAt(v, f, px, py, -1);
    }

    /**
     * The player under a click, given who is selected now: the nearest disc under it, or, when
     * the selected player is one of several discs under it, the next of them by distance, so
     * that clicking again on a crowd goes through it.
     */
    public static int playerAt(Viewport v, Frame f, double px, double py, int selected) {
        double r = discPixels(v) + 3;
        java.util.List<double[]> under = new java.util.ArrayList<>();
        for (int i = 0; i < Match.PLAYERS; i++) {
            double dx = v.px(f.x[i]) - px;
            double dy = v.py(f.y[i]) - py;
            double d = dx * dx + dy * dy;
            if (d <= r * r) {
                under.add(new double[] {d, i});
            }
        }
        if (under.isEmpty()) {
            return -1;
        }
        under.sort(java.util.Comparator.comparingDouble((double[] a) -> a[0]).thenComparingDouble(a -> a[1]));
        for (int k = 0; k < under.size(); k++) {
            if ((int) under.get(k)[1] == selected) {
                return (int) under.get((k + 1) % under.size())[1];
            }
        }
        return (int) under.get(0)[1];
    }

    /**
     * The three view sectors (left 20-60 deg, centre +-20 deg, right) out to the view range and the
     * around-sense, or, with {@code labels}, the sectors' numbers as the inputs have them (1 left,
     * 2 centre, 3 right), which are drawn after the players so that no disc hides them.
     */
    private static void sensors(Graphics2D g, Viewport v, MatchInfo info, Frame f, int i, boolean labels) {
        Player body = info.body(i);
        double range = body.viewRange;
        double h = Math.toDegrees(f.heading[i]);
        double c = Math.toDegrees(Sensors.CENTRE_HALF_ANGLE);
        double e = Math.toDegrees(Sensors.CONE_HALF_ANGLE);
        double x = f.x[i];
        double y = f.y[i];
        java.awt.Shape clip = g.getClip();
        // The sectors stop at the walls on the lines and at the nets: the field is closed, and
        // nothing can be out there to see (the senses themselves have no edge).
        double l = Pitch.HALF_LENGTH;
        double gy = Pitch.GOAL_HALF_WIDTH;
        double gd = Pitch.GOAL_DEPTH;
        Area field = new Area(PitchPainter.rect(v, -l, -Pitch.HALF_WIDTH, l, Pitch.HALF_WIDTH));
        field.add(new Area(PitchPainter.rect(v, -l - gd, -gy, -l, gy)));
        field.add(new Area(PitchPainter.rect(v, l, -gy, l + gd, gy)));
        g.clip(field);
        if (!labels) {
            Arc2D left = arc(v, x, y, range, h + c, e - c);
            Arc2D centre = arc(v, x, y, range, h - c, 2 * c);
            Arc2D right = arc(v, x, y, range, h - e, e - c);
            g.setColor(Palette.SENSOR_LEFT);
            g.fill(left);
            g.setColor(Palette.SENSOR_CENTRE);
            g.fill(centre);
            g.setColor(Palette.SENSOR_RIGHT);
            g.fill(right);
            Stroke old = g.getStroke();
            g.setStroke(new BasicStroke(1.2f));
            g.setColor(Palette.SENSOR_EDGE);
            g.draw(left);
            g.draw(centre);
            g.draw(right);
            g.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {4f, 4f}, 0f));
            g.draw(PitchPainter.circle(v, x, y, Sensors.AROUND_RANGE));
            g.setStroke(old);
            g.setClip(clip);
            return;
        }
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, (int) Math.max(10, Math.min(16, v.scale() * 1.4))));
        FontMetrics fm = g.getFontMetrics();
        double[] mid = {h + (c + e) / 2, h, h - (c + e) / 2};
        double lr = Math.min(range * 0.55, 18);
        for (int s = 0; s < 3; s++) {
            double a = Math.toRadians(mid[s]);
            String label = String.valueOf(s + 1);
            double lx = v.px(x + Math.cos(a) * lr) - fm.stringWidth(label) / 2.0;
            double ly = v.py(y + Math.sin(a) * lr) + fm.getAscent() / 2.0;
            g.setColor(new Color(0, 0, 0, 150));
            g.drawString(label, (float) lx + 1, (float) ly + 1);
            g.setColor(Color.WHITE);
            g.drawString(label, (float) lx, (float) ly);
        }
        g.setClip(clip);
    }

    private static Arc2D arc(Viewport v, double x, double y, double r, double startDeg, double extentDeg) {
        // Screen y points down, world y up: the visual counter-clockwise angles of Arc2D match the world's.
        return new Arc2D.Double(v.px(x - r), v.py(y + r), v.len(2 * r), v.len(2 * r), startDeg, extentDeg, Arc2D.PIE);
    }

    private static void player(Graphics2D g, Viewport v, MatchInfo info, Frame f, int i, boolean selected) {
        Side side = MatchInfo.side(i);
        PlayerSheet sheet = info.player(i);
        double r = discPixels(v);
        double cx = v.px(f.x[i]);
        double cy = v.py(f.y[i]);
        double hx = Math.cos(f.heading[i]);
        double hy = -Math.sin(f.heading[i]);
        Stroke old = g.getStroke();
        // The heading mark: a nose out of the disc toward where he faces.
        g.setStroke(new BasicStroke((float) Math.max(2, r * 0.35), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(new Color(20, 20, 20));
        g.draw(new Line2D.Double(cx + hx * r * 0.5, cy + hy * r * 0.5, cx + hx * r * 1.75, cy + hy * r * 1.75));
        Ellipse2D disc = new Ellipse2D.Double(cx - r, cy - r, 2 * r, 2 * r);
        g.setColor(Palette.shirt(side, sheet.role()));
        g.fill(disc);
        g.setStroke(new BasicStroke((float) Math.max(1, r * 0.14)));
        g.setColor(new Color(15, 15, 15));
        g.draw(disc);
        if (selected) {
            g.setStroke(new BasicStroke((float) Math.max(2, r * 0.25)));
            g.setColor(Palette.SELECTION);
            g.draw(new Ellipse2D.Double(cx - r * 1.55, cy - r * 1.55, r * 3.1, r * 3.1));
        }
        g.setStroke(old);
        String n = String.valueOf(sheet.number());
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, (int) Math.max(8, r * (n.length() > 1 ? 1.05 : 1.25)));
        // In a small window the 8-pixel floor would spill a two-digit number over the disc's
        // edge: shrink it to the disc's width, down to 6 pixels.
        double room = 1.8 * r;
        int width = g.getFontMetrics(font).stringWidth(n);
        if (width > room && font.getSize() > 6) {
            font = font.deriveFont((float) Math.max(6, Math.floor(font.getSize() * room / width)));
        }
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        g.setColor(Palette.SHIRT_TEXT);
        g.drawString(n, (float) (cx - fm.stringWidth(n) / 2.0), (float) (cy + (fm.getAscent() - fm.getDescent()) / 2.0));
    }

    /** Height of the ball above the grass, from its centre's height. */
    static double lift(Frame f) {
        return Math.max(0, f.ballZ - 0.11);
    }

    private static void shadow(Graphics2D g, Viewport v, Frame f) {
        double h = lift(f);
        // As if lit from the upper left: the higher the ball, the farther its shadow falls.
        double sx = f.ballX + 0.45 * h;
        double sy = f.ballY - 0.45 * h;
        double r = Math.max(2.5, v.len(BALL_RADIUS)) * (1 + 0.08 * h);
        g.setColor(Palette.SHADOW);
        g.fill(new Ellipse2D.Double(v.px(sx) - r, v.py(sy) - r * 0.8, 2 * r, 1.6 * r));
    }

    private static void ball(Graphics2D g, Viewport v, Frame f) {
        double h = lift(f);
        double r = Math.max(3, v.len(BALL_RADIUS)) * (1 + h / 3.0);
        double cx = v.px(f.ballX);
        double cy = v.py(f.ballY);
        Ellipse2D b = new Ellipse2D.Double(cx - r, cy - r, 2 * r, 2 * r);
        g.setColor(Palette.BALL);
        g.fill(b);
        Stroke old = g.getStroke();
        g.setStroke(new BasicStroke((float) Math.max(1, r * 0.2)));
        g.setColor(Color.BLACK);
        g.draw(b);
        g.setStroke(old);
    }

    /** The side strip: a height scale from the grass to 6 m, the crossbar, and the ball on it. */
    private static void strip(Graphics2D g, Viewport v, Frame f) {
        java.awt.Rectangle s = v.strip();
        g.setColor(Palette.SCOREBOARD);
        g.fillRect(s.x, s.y, s.width, s.height);
        int pad = Math.max(22, s.height / 16);
        int bottom = s.y + s.height - pad;
        int top = s.y + pad;
        int axis = s.x + s.width / 2;
        double perMetre = (bottom - top) / STRIP_TOP;
        Font small = new Font(Font.SANS_SERIF, Font.PLAIN, Math.max(9, Math.min(12, s.width / 4)));
        g.setFont(small);
        FontMetrics fm = g.getFontMetrics();
        g.setColor(Palette.DIM_TEXT);
        g.drawLine(axis, top, axis, bottom);
        for (int m = 0; m <= (int) STRIP_TOP; m++) {
            int y = (int) Math.round(bottom - m * perMetre);
            g.drawLine(axis - 4, y, axis + 4, y);
            g.drawString(m + "", s.x + 3, y + fm.getAscent() / 2 - 1);
        }
        int bar = (int) Math.round(bottom - Pitch.GOAL_HEIGHT * perMetre);
        g.setColor(Color.WHITE);
        g.drawLine(axis - 8, bar, s.x + s.width - 3, bar);
        // Right of the axis where the strip is wide enough, else as far right as it fits.
        g.drawString("bar", Math.max(s.x + 1, Math.min(axis + 2, s.x + s.width - fm.stringWidth("bar") - 2)), bar - 2);
        g.setColor(Palette.GRASS);
        g.fillRect(s.x + 2, bottom, s.width - 4, 3);
        double h = lift(f);
        double shown = Math.min(h, STRIP_TOP);
        int by = (int) Math.round(bottom - shown * perMetre);
        int br = Math.max(4, s.width / 7);
        g.setColor(Palette.BALL);
        g.fillOval(axis - br, by - br, 2 * br, 2 * br);
        g.setColor(Color.BLACK);
        g.drawOval(axis - br, by - br, 2 * br, 2 * br);
        if (h > STRIP_TOP) {
            // Off the scale: an arrow over the ball says "higher still"; the number says how high.
            g.setColor(Palette.TEXT);
            g.fillPolygon(new int[] {axis - br, axis + br, axis}, new int[] {by - br - 2, by - br - 2, by - 2 * br - 4}, 3);
        }
        g.setColor(Palette.TEXT);
        String label = String.format(java.util.Locale.ROOT, "%.1f m", h);
        g.drawString(label, s.x + (s.width - fm.stringWidth(label)) / 2, s.y + fm.getAscent() + 1);
    }

    /**
     * The scoreboard's left part, piece by piece: each team's name in its colour with what plays
     * it ({@code home (learned network)  0 - 3  away (rule)}), so that the learner and the rule
     * team can be told apart without clicking a player. Without labels, the names and score alone.
     */
    static List<String> scoreParts(MatchInfo info, Frame f, boolean labels) {
        String home = labels ? TeamLabels.of(info, Side.HOME) : "";
        String away = labels ? TeamLabels.of(info, Side.AWAY) : "";
        return List.of(info.home().name(), home.isEmpty() ? "" : " (" + home + ")",
                "  " + f.homeGoals + " - " + f.awayGoals + "  ", info.away().name(), away.isEmpty() ? "" : " (" + away + ")");
    }

    // The parts' colours and whether each is a label (in the plain face).
    private static final Color[] PART_COLOURS = {Palette.HOME, Palette.DIM_TEXT, Palette.TEXT, Palette.AWAY, Palette.DIM_TEXT};
    private static final boolean[] PART_IS_LABEL = {false, true, false, false, true};

    private static int partsWidth(Graphics2D g, Font font, List<String> parts) {
        int w = 0;
        for (int i = 0; i < parts.size(); i++) {
            w += g.getFontMetrics(PART_IS_LABEL[i] ? font.deriveFont(Font.PLAIN) : font).stringWidth(parts.get(i));
        }
        return w;
    }

    private static void scoreboard(Graphics2D g, Viewport v, MatchInfo info, Frame f, String status) {
        int top = v.top();
        g.setColor(Palette.SCOREBOARD);
        g.fillRect(0, 0, v.width(), top);
        String clock = Clock.format(f.time) + "  " + Clock.period(info, f.time);
        // The three parts side by side, the clock centred: a narrow window gets a smaller font;
        // where even a small one does not fit, first no status (the window's own bar has it),
        // then the clock beside the score instead of centred, then no labels but the status
        // (the inspector has each player's policy), then neither.
        Font start = new Font(Font.SANS_SERIF, Font.BOLD, Math.max(11, top - 10));
        Font font = start;
        boolean hasStatus = status != null && !status.isEmpty();
        boolean withStatus = hasStatus;
        List<String> parts = null;
        boolean fitted = false;
        // Per attempt: labels, status, clock centred, and the smallest font size to try.
        int[][] attempts = {{1, 1, 1, 12}, {1, 0, 1, 10}, {1, 0, 0, 9}, {0, 1, 1, 9}, {0, 0, 0, 9}};
        for (int a = 0; a < attempts.length && !fitted; a++) {
            parts = scoreParts(info, f, attempts[a][0] == 1);
            withStatus = hasStatus && attempts[a][1] == 1;
            boolean centred = attempts[a][2] == 1;
            for (int size = start.getSize(); size >= attempts[a][3]; size--) {
                font = start.deriveFont((float) size);
                int clockWidth = g.getFontMetrics(font).stringWidth(clock);
                int score = partsWidth(g, font, parts);
                int half = Math.max(score + 8,
                        withStatus ? g.getFontMetrics(font.deriveFont(Font.PLAIN)).stringWidth(status) + 8 : 0);
                if (centred ? clockWidth + 2 * (half + 12) <= v.width() : clockWidth + score + 26 <= v.width()) {
                    fitted = true;
                    break;
                }
            }
        }
        // Smaller still (a render of 200 x 150): the clock without its period beside the score,
        // down to 7 px, so that it does not run over the score.
        for (int size = font.getSize(); size >= 7; size--) {
            FontMetrics m = g.getFontMetrics(font.deriveFont((float) size));
            if (m.stringWidth(clock) + partsWidth(g, font.deriveFont((float) size), parts) + 26 <= v.width()) {
                break;
            }
            clock = Clock.format(f.time);
            font = font.deriveFont((float) size);
        }
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        int base = (top + fm.getAscent() - fm.getDescent()) / 2;
        int x = 8;
        for (int i = 0; i < parts.size(); i++) {
            g.setFont(PART_IS_LABEL[i] ? font.deriveFont(Font.PLAIN) : font);
            x = text(g, parts.get(i), x, base, PART_COLOURS[i]);
        }
        int scoreEnd = x;
        g.setFont(font);
        g.setColor(Palette.TEXT);
        // Centred where there is room; else at the right, clear of the score.
        int cx = (v.width() - fm.stringWidth(clock)) / 2;
        if (cx < scoreEnd + 6) {
            cx = Math.max(scoreEnd + 6, v.width() - fm.stringWidth(clock) - 6);
        }
        g.drawString(clock, cx, base);
        if (withStatus) {
            g.setFont(font.deriveFont(Font.PLAIN));
            FontMetrics sm = g.getFontMetrics();
            g.setColor(Palette.DIM_TEXT);
            g.drawString(status, v.width() - sm.stringWidth(status) - 8, base);
        }
    }

    private static int text(Graphics2D g, String s, int x, int base, Color c) {
        g.setColor(c);
        g.drawString(s, x, base);
        return x + g.getFontMetrics().stringWidth(s);
    }

    private static void banner(Graphics2D g, Viewport v, String text) {
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, (int) Math.max(14, v.scale() * 4));
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        int w = fm.stringWidth(text) + 30;
        int h = fm.getHeight() + 12;
        int x = (int) (v.originX() - w / 2.0);
        int y = (int) (v.py(Pitch.HALF_WIDTH * 0.55) - h / 2.0);
        g.setColor(new Color(0, 0, 0, 150));
        g.fillRoundRect(x, y, w, h, 16, 16);
        g.setColor(Palette.SELECTION);
        g.drawString(text, x + 15, y + 6 + fm.getAscent());
    }

    private static void help(Graphics2D g, Viewport v, List<String> lines) {
        // As large as the window's scale asks, but small enough for the box to fit the drawn
        // pitch (not over the height strip), down to a size that can still be read.
        int size = (int) Math.max(11, Math.min(16, v.scale() * 1.4));
        FontMetrics fm;
        int w;
        do {
            g.setFont(new Font(Font.MONOSPACED, Font.PLAIN, size));
            fm = g.getFontMetrics();
            w = 0;
            for (String l : lines) {
                w = Math.max(w, fm.stringWidth(l));
            }
        } while (w + 40 > 2 * v.len(Viewport.HALF_X) && --size >= 7);
        int lh = fm.getHeight();
        int bw = w + 40;
        int bh = lh * lines.size() + 30;
        int x = (int) (v.originX() - bw / 2.0);
        int y = (int) (v.originY() - bh / 2.0);
        // Nearly opaque: the players under it would show through the keys' text.
        g.setColor(new Color(10, 16, 12, 240));
        g.fillRoundRect(x, y, bw, bh, 14, 14);
        g.setColor(Palette.SELECTION);
        g.drawRoundRect(x, y, bw, bh, 14, 14);
        g.setColor(Palette.TEXT);
        for (int k = 0; k < lines.size(); k++) {
            g.drawString(lines.get(k), x + 20, y + 15 + fm.getAscent() + k * lh);
        }
    }
}
