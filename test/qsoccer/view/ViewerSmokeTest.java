package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;

import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import qsoccer.replay.Frame;
import qsoccer.replay.LiveMatch;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayWriter;

/**
 * The real window: opens, plays, answers its keys and clicks, and closes. It needs a display
 * (run under xvfb-run); without one it is skipped, so CI does not depend on X.
 * With {@code -Dqsoccer.screenshot=F.png} it also saves a picture of the window.
 */
class ViewerSmokeTest {
    @TempDir
    Path tmp;

    @Test
    void opensPlaysAndAnswersKeys() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        Replay replay = Matches.recorded(3, 1);
        ViewerWindow w = onEdt(() -> ViewerWindow.open(replay, "qsoccer smoke test"));
        CountDownLatch closed = new CountDownLatch(1);
        onEdt(() -> {
            w.onClose(closed::countDown);
            return null;
        });
        waitFor(() -> onEdt(() -> w.frame().isShowing() && w.pitch().getWidth() > 100));
        Component pitch = w.pitch();
        Playback p = w.playback();

        assertFalse(onEdt(p::playing));
        press(pitch, KeyEvent.VK_SPACE, ' ', 0);
        assertTrue(onEdt(p::playing), "Space plays");
        waitFor(() -> onEdt(() -> p.time() > 0.3));
        press(pitch, KeyEvent.VK_SPACE, ' ', 0);
        assertFalse(onEdt(p::playing), "Space pauses");

        onEdt(() -> {
            p.seek(12.0);
            return null;
        });
        press(pitch, KeyEvent.VK_RIGHT, KeyEvent.CHAR_UNDEFINED, 0);
        assertEquals(12.1, onEdt(p::time), 1e-9, "Right steps a frame");
        press(pitch, KeyEvent.VK_LEFT, KeyEvent.CHAR_UNDEFINED, 0);
        press(pitch, KeyEvent.VK_LEFT, KeyEvent.CHAR_UNDEFINED, 0);
        assertEquals(11.9, onEdt(p::time), 1e-9, "Left steps back");
        press(pitch, KeyEvent.VK_RIGHT, KeyEvent.CHAR_UNDEFINED, InputEvent.SHIFT_DOWN_MASK);
        assertEquals(16.9, onEdt(p::time), 1e-9, "Shift+Right jumps");

        type(pitch, '+');
        assertEquals(2.0, onEdt(p::speed), "+ is faster");
        type(pitch, '-');
        type(pitch, '-');
        assertEquals(0.5, onEdt(p::speed), "- is slower");
        type(pitch, 'z');
        assertTrue(onEdt(p::zones), "Z shows the zones");
        type(pitch, 'h');
        assertTrue(onEdt(p::help), "H shows the help");
        press(pitch, KeyEvent.VK_END, KeyEvent.CHAR_UNDEFINED, 0);
        assertEquals(replay.lastTime(), onEdt(p::time), 1e-9, "End");
        press(pitch, KeyEvent.VK_HOME, KeyEvent.CHAR_UNDEFINED, 0);
        assertEquals(0, onEdt(p::time), 1e-9, "Home");

        // Click a player: the inspector shows him.
        onEdt(() -> {
            p.seek(30);
            p.toggleHelp();
            w.pitch().paintImmediately(w.pitch().getBounds());
            return null;
        });
        int target = 7;
        double[] at = onEdt(() -> {
            PitchPanel pp = (PitchPanel) w.pitch();
            Frame f = pp.frame();
            return new double[] {pp.viewport().px(f.x[target]), pp.viewport().py(f.y[target])};
        });
        click(pitch, (int) Math.round(at[0]), (int) Math.round(at[1]));
        int sel = onEdt(p::selected);
        assertTrue(sel >= 0, "a player is selected");
        // The inspector follows on the window's next timer tick.
        String name = replay.info().player(sel).name();
        waitFor(() -> onEdt(w::inspectorHtml).contains(name));
        String html = onEdt(w::inspectorHtml);
        assertTrue(html.contains("Inputs"), html);
        press(pitch, KeyEvent.VK_ESCAPE, KeyEvent.CHAR_UNDEFINED, 0);
        assertEquals(-1, onEdt(p::selected));
        onEdt(() -> {
            p.select(target);
            return null;
        });
        assertFalse(onEdt(w::anyFocusableButton), "buttons never take the focus from the keys");

        // Opening a damaged replay shows the reason instead of crashing: here, through the loader.
        Path bad = tmp.resolve("bad.qsr");
        byte[] bytes = ReplayWriter.encode(replay);
        Files.write(bad, java.util.Arrays.copyOf(bytes, bytes.length / 2));
        assertTrue(Viewer.load(bad).error().contains("truncated"));

        String shot = System.getProperty("qsoccer.screenshot");
        if (shot != null && !shot.isBlank()) {
            BufferedImage img = onEdt(() -> {
                var c = w.frame().getContentPane();
                BufferedImage i = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
                var g = i.createGraphics();
                c.paint(g);
                g.dispose();
                return i;
            });
            ImageIO.write(img, "png", Path.of(shot).toFile());
        }

        press(pitch, KeyEvent.VK_W, KeyEvent.CHAR_UNDEFINED, InputEvent.CTRL_DOWN_MASK);
        assertTrue(closed.await(5, TimeUnit.SECONDS), "Ctrl+W closes the window and runs the close hooks");
        assertFalse(onEdt(() -> w.frame().isDisplayable()));
    }

    @Test
    void theKeysWorkFromTheStartWithoutAClick() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        ViewerWindow w = onEdt(() -> ViewerWindow.open(Matches.recorded(3, 1), "qsoccer keys test"));
        try {
            waitFor(() -> onEdt(() -> w.frame().isShowing() && w.pitch().getWidth() > 100));
            // The pitch holds the keyboard focus as soon as the window does, so that a key
            // pressed at once reaches the window's bindings.
            waitFor(() -> onEdt(() -> !w.frame().isFocused()
                    || java.awt.KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner() == w.pitch()));
            assumeFalse(!onEdt(w.frame()::isFocused), "the display gave the window no focus");
            // A real key press, through the display, not an event handed to the pitch.
            java.awt.Robot robot = new java.awt.Robot();
            robot.setAutoDelay(20);
            robot.keyPress(KeyEvent.VK_SPACE);
            robot.keyRelease(KeyEvent.VK_SPACE);
            waitFor(() -> onEdt(w.playback()::playing));
        } finally {
            onEdt(() -> {
                w.dispose();
                return null;
            });
        }
    }

    @Test
    void aLiveMatchPlaysInTheWindow() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        LiveMatch live = new LiveMatch(Matches.sim(5, 1), 5).start();
        ViewerWindow w = onEdt(() -> ViewerWindow.open(live, "live"));
        assertTrue(onEdt(w.playback()::playing));
        type(w.pitch(), '+');
        type(w.pitch(), '+');
        type(w.pitch(), '+');
        waitFor(() -> onEdt(() -> w.playback().time() > 2));
        assertTrue(live.lastTime() >= onEdt(w.playback()::time));
        CountDownLatch closed = new CountDownLatch(1);
        onEdt(() -> {
            w.onClose(closed::countDown);
            return null;
        });
        type(w.pitch(), 'q');
        assertTrue(closed.await(5, TimeUnit.SECONDS), "Q closes the window");
        // Closing the window stopped the match thread.
        double t = live.lastTime();
        Thread.sleep(200);
        assertEquals(t, live.lastTime());
        assertNotNull(live.replay());
    }

    private static void press(Component c, int code, char ch, int mods) throws Exception {
        onEdt(() -> {
            long now = System.currentTimeMillis();
            c.dispatchEvent(new KeyEvent(c, KeyEvent.KEY_PRESSED, now, mods, code, ch));
            c.dispatchEvent(new KeyEvent(c, KeyEvent.KEY_RELEASED, now, mods, code, ch));
            return null;
        });
    }

    private static void type(Component c, char ch) throws Exception {
        onEdt(() -> {
            c.dispatchEvent(new KeyEvent(c, KeyEvent.KEY_TYPED, System.currentTimeMillis(), 0, KeyEvent.VK_UNDEFINED, ch));
            return null;
        });
    }

    private static void click(Component c, int x, int y) throws Exception {
        onEdt(() -> {
            long now = System.currentTimeMillis();
            c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_PRESSED, now, InputEvent.BUTTON1_DOWN_MASK, x, y, 1, false,
                    MouseEvent.BUTTON1));
            c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_RELEASED, now, 0, x, y, 1, false, MouseEvent.BUTTON1));
            return null;
        });
    }

    private static <T> T onEdt(Callable<T> c) throws Exception {
        AtomicReference<T> out = new AtomicReference<>();
        AtomicReference<Exception> err = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                out.set(c.call());
            } catch (Exception e) {
                err.set(e);
            }
        });
        if (err.get() != null) {
            throw err.get();
        }
        return out.get();
    }

    private static void waitFor(Callable<Boolean> c) throws Exception {
        long end = System.nanoTime() + 10_000_000_000L;
        while (!c.call()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out");
            }
            Thread.sleep(10);
        }
    }
}
