package qsoccer.view;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;

import qsoccer.replay.Frame;
import qsoccer.replay.FrameSource;

/** Draws a frame into an image without a screen; {@code render} writes it with {@code PngFiles}. */
public final class FrameRenderer {
    private FrameRenderer() {}

    /** The picture of a source at a time, {@code width x height} pixels. */
    public static BufferedImage render(FrameSource src, double time, int width, int height, FramePainter.Overlay o) {
        Frame f = new Frame();
        src.sample(time, f);
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            FramePainter.paint(g, width, height, src.info(), f, o);
        } finally {
            g.dispose();
        }
        return img;
    }
}
