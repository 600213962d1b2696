package qsoccer.view;

import java.awt.Rectangle;

import qsoccer.physics.Pitch;

/**
 * Where the pitch lies on a canvas of a given size: a scoreboard band on top, the height strip on
 * the right, and the field (with its nets and a margin) scaled to fit what is left, world +y up.
 *
 * @param scale   pixels per metre
 * @param originX the pixel column of x = 0 (the centre spot)
 * @param originY the pixel row of y = 0
 * @param width   canvas width in pixels
 * @param height  canvas height in pixels
 * @param top     height of the scoreboard band
 * @param strip   the ball-height strip
 */
public record Viewport(double scale, double originX, double originY, int width, int height, int top,
                       Rectangle strip) {
    /** Half the drawn world along x: the nets reach 57 m, plus a margin. */
    static final double HALF_X = Pitch.HALF_LENGTH + Pitch.GOAL_DEPTH + 1.5;
    /** Half the drawn world across. */
    static final double HALF_Y = Pitch.HALF_WIDTH + 1.5;

    /** The layout for a canvas. */
    public static Viewport fit(int width, int height) {
        int w = Math.max(width, 60);
        int h = Math.max(height, 40);
        int top = (int) Math.max(18, Math.min(36, h * 0.06));
        int stripW = (int) Math.max(34, Math.min(64, w * 0.05));
        int aw = w - stripW;
        int ah = h - top;
        double scale = Math.min(aw / (2 * HALF_X), ah / (2 * HALF_Y));
        Rectangle strip = new Rectangle(aw, top, stripW, ah);
        return new Viewport(scale, aw / 2.0, top + ah / 2.0, w, h, top, strip);
    }

    /** Pixel column of world x. */
    public double px(double x) {
        return originX + x * scale;
    }

    /** Pixel row of world y (up on the screen). */
    public double py(double y) {
        return originY - y * scale;
    }

    /** World x under a pixel column. */
    public double wx(double px) {
        return (px - originX) / scale;
    }

    /** World y under a pixel row. */
    public double wy(double py) {
        return (originY - py) / scale;
    }

    /** A length in metres in pixels. */
    public double len(double metres) {
        return metres * scale;
    }
}
