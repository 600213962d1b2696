package qsoccer.view;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Shape;
import java.awt.Stroke;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;

import qsoccer.perception.Zones;
import qsoccer.physics.Pitch;

/**
 * Draws the pitch to scale: grass, lines, centre circle, penalty and goal areas, penalty spots
 * and arcs, goals with their nets, and on demand the encoder's zones (thesis Figure 4-1) from the
 * {@link Zones} constants, translucent, and their legend (which the frame draws last).
 */
public final class PitchPainter {
    private PitchPainter() {}

    /** Paints the field into the viewport, with the zones of both teams' frames when asked. */
    public static void paint(Graphics2D g, Viewport v, boolean zones) {
        paint(g, v, zones, 0);
    }

    /**
     * Paints the field; with {@code zones}, the encoder's zones of the frame of a player who
     * attacks toward {@code attackSign} (+1 or -1: his centering areas only at that end), or of
     * both frames with 0.
     */
    public static void paint(Graphics2D g, Viewport v, boolean zones, int attackSign) {
        grass(g, v);
        if (zones) {
            zones(g, v, attackSign);
        }
        lines(g, v);
        goals(g, v);
    }

    private static void grass(Graphics2D g, Viewport v) {
        double hx = Pitch.HALF_LENGTH;
        double hy = Pitch.HALF_WIDTH;
        g.setColor(Palette.GRASS);
        g.fill(rect(v, -Viewport.HALF_X, -Viewport.HALF_Y, Viewport.HALF_X, Viewport.HALF_Y));
        // Mowing stripes, 10 m wide, as on a real pitch: they also help to judge distances.
        g.setColor(Palette.GRASS_STRIPE);
        int stripes = 11;
        double w = Pitch.LENGTH / stripes;
        for (int i = 0; i < stripes; i += 2) {
            g.fill(rect(v, -hx + i * w, -hy, -hx + (i + 1) * w, hy));
        }
    }

    private static void lines(Graphics2D g, Viewport v) {
        double hx = Pitch.HALF_LENGTH;
        double hy = Pitch.HALF_WIDTH;
        Stroke old = g.getStroke();
        g.setStroke(new BasicStroke((float) Math.max(1.0, v.len(0.12)), BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER));
        g.setColor(Palette.LINE);
        g.draw(rect(v, -hx, -hy, hx, hy));
        g.draw(new Line2D.Double(v.px(0), v.py(-hy), v.px(0), v.py(hy)));
        g.draw(circle(v, 0, 0, Pitch.CENTRE_CIRCLE_RADIUS));
        g.fill(circle(v, 0, 0, Math.max(0.25, 1.5 / v.scale())));
        for (int s = -1; s <= 1; s += 2) {
            double line = s * hx;
            double inX = line - s * Pitch.PENALTY_DEPTH;
            g.draw(rect(v, Math.min(line, inX), -Pitch.PENALTY_HALF_WIDTH, Math.max(line, inX), Pitch.PENALTY_HALF_WIDTH));
            double gx = line - s * Pitch.GOAL_AREA_DEPTH;
            g.draw(rect(v, Math.min(line, gx), -Pitch.GOAL_AREA_HALF_WIDTH, Math.max(line, gx), Pitch.GOAL_AREA_HALF_WIDTH));
            double spot = line - s * Pitch.PENALTY_SPOT;
            g.fill(circle(v, spot, 0, Math.max(0.2, 1.2 / v.scale())));
            // The arc: the part of the 9.15 m circle round the spot that lies outside the area.
            double r = Pitch.CENTRE_CIRCLE_RADIUS;
            double half = Math.toDegrees(Math.acos((Pitch.PENALTY_DEPTH - Pitch.PENALTY_SPOT) / r));
            double centre = s > 0 ? 180 : 0;
            g.draw(new Arc2D.Double(v.px(spot - r), v.py(r), v.len(2 * r), v.len(2 * r), centre - half, 2 * half, Arc2D.OPEN));
            for (int t = -1; t <= 1; t += 2) {
                double start = s > 0 ? (t > 0 ? 180 : 90) : (t > 0 ? 270 : 0);
                g.draw(new Arc2D.Double(v.px(line - 1), v.py(t * hy + 1), v.len(2), v.len(2), start, 90, Arc2D.OPEN));
            }
        }
        g.setStroke(old);
    }

    private static void goals(Graphics2D g, Viewport v) {
        double hx = Pitch.HALF_LENGTH;
        double gw = Pitch.GOAL_HALF_WIDTH;
        Stroke old = g.getStroke();
        for (int s = -1; s <= 1; s += 2) {
            double line = s * hx;
            double back = line + s * Pitch.GOAL_DEPTH;
            Shape net = rect(v, Math.min(line, back), -gw, Math.max(line, back), gw);
            g.setColor(new Color(255, 255, 255, 40));
            g.fill(net);
            g.setStroke(new BasicStroke((float) Math.max(0.6, v.len(0.03))));
            g.setColor(Palette.NET);
            for (double y = -gw; y <= gw + 1e-9; y += gw / 4) {
                g.draw(new Line2D.Double(v.px(line), v.py(y), v.px(back), v.py(y)));
            }
            for (double d = 0.5; d < Pitch.GOAL_DEPTH; d += 0.5) {
                double x = line + s * d;
                g.draw(new Line2D.Double(v.px(x), v.py(-gw), v.px(x), v.py(gw)));
            }
            g.setStroke(new BasicStroke((float) Math.max(1.5, v.len(0.2))));
            g.setColor(Color.WHITE);
            g.draw(new Line2D.Double(v.px(line), v.py(-gw), v.px(back), v.py(-gw)));
            g.draw(new Line2D.Double(v.px(line), v.py(gw), v.px(back), v.py(gw)));
            g.draw(new Line2D.Double(v.px(back), v.py(-gw), v.px(back), v.py(gw)));
            double post = Math.max(Pitch.POST_RADIUS * 2, 2.0 / v.scale());
            g.fill(circle(v, line, gw, post));
            g.fill(circle(v, line, -gw, post));
        }
        g.setStroke(old);
    }

    /**
     * The areas of Figure 4-1. Penalty and long-shot areas, wings, centre and thirds lie the same
     * in both teams' frames; the centering areas are at the attacking end only, so without a
     * player's frame (attackSign 0) both ends get them.
     */
    private static void zones(Graphics2D g, Viewport v, int attackSign) {
        double hx = Pitch.HALF_LENGTH;
        double hy = Pitch.HALF_WIDTH;
        double in = Zones.WING_INNER;
        g.setColor(Palette.ZONE_WING);
        g.fill(rect(v, -hx, in, hx, hy));
        g.fill(rect(v, -hx, -hy, hx, -in));
        g.setColor(Palette.ZONE_CENTERING);
        for (int s = -1; s <= 1; s += 2) {
            if (attackSign != 0 && s != attackSign) {
                continue;
            }
            double from = s * Zones.CENTERING_FROM_X;
            g.fill(rect(v, Math.min(from, s * hx), in, Math.max(from, s * hx), hy));
            g.fill(rect(v, Math.min(from, s * hx), -hy, Math.max(from, s * hx), -in));
        }
        Rectangle2D[] longShot = new Rectangle2D[2];
        Rectangle2D[] penalty = new Rectangle2D[2];
        for (int k = 0; k < 2; k++) {
            int s = 2 * k - 1;
            double a = s * (hx - Zones.PENALTY_DEPTH);
            double b = s * (hx - Zones.LONG_SHOT_FAR);
            longShot[k] = rect(v, Math.min(a, b), -Zones.PENALTY_HALF_WIDTH, Math.max(a, b), Zones.PENALTY_HALF_WIDTH);
            penalty[k] = rect(v, Math.min(a, s * hx), -Zones.PENALTY_HALF_WIDTH, Math.max(a, s * hx),
                    Zones.PENALTY_HALF_WIDTH);
            g.setColor(Palette.ZONE_LONG_SHOT);
            g.fill(longShot[k]);
            g.setColor(Palette.ZONE_PENALTY);
            g.fill(penalty[k]);
        }
        g.setColor(Palette.ZONE_CENTRE);
        g.fill(rect(v, -hx, -Zones.CENTRE_HALF_WIDTH, hx, Zones.CENTRE_HALF_WIDTH));
        Stroke old = g.getStroke();
        // Where areas overlap their tints blend into colours of no legend entry: an outline in
        // each area's own colour keeps the penalty and long-shot areas readable.
        g.setStroke(new BasicStroke((float) Math.max(1.5, v.len(0.25))));
        for (int k = 0; k < 2; k++) {
            g.setColor(opaque(Palette.ZONE_LONG_SHOT));
            g.draw(longShot[k]);
            g.setColor(opaque(Palette.ZONE_PENALTY));
            g.draw(penalty[k]);
        }
        float w = (float) Math.max(1.0, v.len(0.15));
        g.setStroke(new BasicStroke(w, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {4 * w, 3 * w}, 0f));
        g.setColor(Palette.ZONE_THIRD);
        for (int s = -1; s <= 1; s += 2) {
            g.draw(new Line2D.Double(v.px(s * Zones.THIRD), v.py(-hy), v.px(s * Zones.THIRD), v.py(hy)));
        }
        g.setStroke(old);
    }

    /** The most of the pitch's height the zones legend may cover. */
    static final double LEGEND_MAX_SHARE = 0.45;

    /**
     * The zones' legend, bottom left; drawn last of the picture (by {@link FramePainter}) so that
     * the view sectors do not cross it.
     */
    static void legend(Graphics2D g, Viewport v, int attackSign) {
        String centering = attackSign > 0 ? "centering area (attacking ->)"
                : attackSign < 0 ? "centering area (attacking <-)" : "centering area (either end)";
        String[] names = {"penalty area", "long-shot area", "wing", centering, "centre area", "thirds"};
        Color[] colors = {Palette.ZONE_PENALTY, Palette.ZONE_LONG_SHOT, Palette.ZONE_WING, Palette.ZONE_CENTERING,
            Palette.ZONE_CENTRE, Palette.ZONE_THIRD};
        Font font = new Font(Font.SANS_SERIF, Font.PLAIN, (int) Math.max(9, Math.min(13, v.scale() * 1.2)));
        FontMetrics fm = g.getFontMetrics(font);
        int line = fm.getHeight();
        // In a picture too small to carry it (a 200 x 150 render) the legend would hide most of
        // the pitch it explains: the tints and outlines stay, the legend goes.
        if (line * names.length + 8 > LEGEND_MAX_SHARE * v.len(2 * Pitch.HALF_WIDTH)) {
            return;
        }
        g.setFont(font);
        int box = line - 4;
        int x = (int) v.px(-Pitch.HALF_LENGTH) + 6;
        int y = (int) v.py(-Pitch.HALF_WIDTH) - 6 - line * names.length;
        int width = 0;
        for (String n : names) {
            width = Math.max(width, fm.stringWidth(n));
        }
        g.setColor(new Color(0, 0, 0, 120));
        g.fillRect(x - 4, y - 4, width + box + 16, line * names.length + 8);
        for (int i = 0; i < names.length; i++) {
            int yy = y + i * line;
            // The tint over grass, as on the pitch: a translucent red on green reads olive there,
            // and the swatch must read the same. The thirds are dashed lines, drawn as they are.
            g.setColor(Palette.GRASS);
            g.fillRect(x, yy + 2, box, box);
            g.setColor(i == names.length - 1 ? opaque(colors[i]) : colors[i]);
            g.fillRect(x, yy + 2, box, box);
            g.setColor(Palette.TEXT);
            g.drawString(names[i], x + box + 6, yy + fm.getAscent());
        }
    }

    private static Color opaque(Color c) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), 220);
    }

    static Rectangle2D rect(Viewport v, double x0, double y0, double x1, double y1) {
        return new Rectangle2D.Double(v.px(x0), v.py(y1), v.len(x1 - x0), v.len(y1 - y0));
    }

    static Ellipse2D circle(Viewport v, double x, double y, double r) {
        return new Ellipse2D.Double(v.px(x - r), v.py(y + r), v.len(2 * r), v.len(2 * r));
    }
}
