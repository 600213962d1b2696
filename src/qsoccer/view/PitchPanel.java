package qsoccer.view;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;

import javax.swing.JComponent;

import qsoccer.replay.Frame;
import qsoccer.replay.FrameSource;

/** The pitch on screen: paints the playback's moment at the panel's size, and selects a clicked player. */
final class PitchPanel extends JComponent {
    private static final long serialVersionUID = 1L;

    private final transient Playback playback;
    private final transient Frame frame = new Frame();
    private transient Viewport viewport = Viewport.fit(1, 1);

    PitchPanel(Playback playback) {
        this.playback = playback;
        setPreferredSize(new Dimension(1000, 680));
        setOpaque(true);
        setFocusable(true);
        addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                int i = FramePainter.playerAt(viewport, frame, e.getX(), e.getY(), playback.selected());
                playback.select(i);
                repaint();
            }
        });
    }

    @Override
    protected void paintComponent(Graphics g) {
        FrameSource src = playback.source();
        src.sample(playback.time(), frame);
        FramePainter.Overlay o = new FramePainter.Overlay(playback.zones(), playback.selected(), playback.status(),
                playback.banner(), playback.help() ? HelpText.LINES : null);
        viewport = FramePainter.paint((Graphics2D) g, getWidth(), getHeight(), src.info(), frame, o);
    }

    /** The frame last painted. */
    Frame frame() {
        return frame;
    }

    /** The layout last painted. */
    Viewport viewport() {
        return viewport;
    }
}
