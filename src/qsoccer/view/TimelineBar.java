package qsoccer.view;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;

import javax.swing.JComponent;

import qsoccer.match.MatchEvent;
import qsoccer.replay.FrameSource;

/**
 * The timeline: the whole match's length with its minutes, the part recorded so far, half time,
 * a mark in the scorer's colour at every goal, and the current time; click or drag to seek. It paints through
 * {@link #paint(Graphics2D, Playback, int, int)}, which draws into any {@code Graphics2D}.
 */
final class TimelineBar extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final int PAD = 12;
    private static final int[] TICK_STEPS = {1, 2, 5, 10, 15, 30, 45};

    private final transient Playback playback;

    TimelineBar(Playback playback) {
        this.playback = playback;
        setPreferredSize(new Dimension(600, 30));
        MouseAdapter seek = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                seekTo(e.getX());
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                seekTo(e.getX());
            }
        };
        addMouseListener(seek);
        addMouseMotionListener(seek);
        setToolTipText("click or drag to seek; marks are goals");
    }

    private void seekTo(int px) {
        double len = playback.source().info().length();
        double t = (px - PAD) / (double) Math.max(1, getWidth() - 2 * PAD) * len;
        // The bar's last pixel is full time (a pixel short of it is a frame or more short).
        if (px >= getWidth() - PAD - 1) {
            t = len;
        }
        // Onto a frame, as stepping lands: a click falls between frames (a pixel is 0.4 s here).
        double frame = playback.source().info().frameSeconds();
        t = Math.round(t / frame) * frame;
        playback.seek(t);
        // The whole window shows the new time: pitch, clock and inspector, not only this bar.
        java.awt.Container top = getTopLevelAncestor();
        if (top != null) {
            top.repaint();
        } else {
            repaint();
        }
    }

    @Override
    protected void paintComponent(Graphics g) {
        paint((Graphics2D) g, playback, getWidth(), getHeight());
    }

    /** Where time {@code t} lies on a timeline {@code w} pixels wide. */
    static double x(double t, FrameSource src, int w) {
        return PAD + t / src.info().length() * (w - 2 * PAD);
    }

    /** Draws the timeline of {@code playback} into any {@code g}, {@code w} x {@code h} pixels from its origin. */
    static void paint(Graphics2D target, Playback playback, int w, int h) {
        // On a copy: the caller's graphics keep their colour, hints and stroke.
        Graphics2D g = (Graphics2D) target.create();
        try {
            paintOn(g, playback, w, h);
        } finally {
            g.dispose();
        }
    }

    /** Minutes between ticks: the first round step that leaves room for its label (40 px). */
    static int tickMinutes(double lengthSeconds, int w) {
        double pxPerMinute = (w - 2 * PAD) / Math.max(1e-9, lengthSeconds / 60.0);
        for (int step : TICK_STEPS) {
            if (step * pxPerMinute >= 40) {
                return step;
            }
        }
        return TICK_STEPS[TICK_STEPS.length - 1];
    }

    /** A tick and its minute below the bar at every round minute, so a click can be aimed. */
    private static void paintMinutes(Graphics2D g, FrameSource src, int w, int h, int mid) {
        double length = src.info().length();
        int step = tickMinutes(length, w);
        g.setFont(g.getFont().deriveFont(9f));
        java.awt.FontMetrics fm = g.getFontMetrics();
        for (int m = step; m * 60.0 < length - 1e-9; m += step) {
            int tx = (int) Math.round(x(m * 60.0, src, w));
            g.drawLine(tx, mid + 4, tx, mid + 6);
            String label = Integer.toString(m);
            g.drawString(label, tx - fm.stringWidth(label) / 2, h - 1);
        }
    }

    private static void paintOn(Graphics2D g, Playback playback, int w, int h) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        FrameSource src = playback.source();
        g.setColor(Palette.SCOREBOARD);
        g.fillRect(0, 0, w, h);
        int mid = h / 2;
        g.setColor(new Color(0x44, 0x4c, 0x46));
        g.fillRoundRect(PAD, mid - 3, w - 2 * PAD, 6, 6, 6);
        g.setColor(new Color(0x7a, 0x86, 0x7c));
        int recorded = (int) x(src.lastTime(), src, w);
        g.fillRoundRect(PAD, mid - 3, Math.max(0, recorded - PAD), 6, 6, 6);
        g.setColor(Palette.DIM_TEXT);
        int half = (int) x(src.info().halfLength(), src, w);
        g.drawLine(half, mid - 8, half, mid + 8);
        paintMinutes(g, src, w, h, mid);
        for (MatchEvent e : playback.goals()) {
            int gx = (int) Math.round(x(e.time(), src, w));
            g.setColor(Palette.team(e.side()));
            g.fillPolygon(new Polygon(new int[] {gx - 5, gx + 5, gx}, new int[] {mid - 13, mid - 13, mid - 4}, 3));
        }
        int cx = (int) Math.round(x(playback.time(), src, w));
        g.setColor(Palette.SELECTION);
        g.fillOval(cx - 6, mid - 6, 12, 12);
        g.setColor(Color.BLACK);
        g.drawOval(cx - 6, mid - 6, 12, 12);
    }
}
