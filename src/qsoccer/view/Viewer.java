package qsoccer.view;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.awt.Toolkit;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.SwingUtilities;

import qsoccer.io.BadInputException;
import qsoccer.io.Messages;
import qsoccer.replay.FrameSource;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayReader;

/** Opening the viewer: loading a replay without throwing, and showing a window until it is closed. */
public final class Viewer {
    private Viewer() {}

    /**
     * A replay, or the one-line reason it could not be loaded.
     *
     * @param replay the loaded replay, or null
     * @param error  the reader's message (naming the file), or null
     */
    public record Loaded(Replay replay, String error) {
    }

    /** Loads a replay; a bad file gives the same one line the commands print, never an exception. */
    public static Loaded load(Path file) {
        try {
            return new Loaded(ReplayReader.read(file), null);
        } catch (BadInputException e) {
            return new Loaded(null, Messages.oneLine(e.getMessage()));
        }
    }

    /** Refuses to go on without a screen that works, with a line saying what to do instead. */
    public static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless()) {
            throw new BadInputException("needs a display (none found: is DISPLAY set?); "
                    + "render draws a frame without one");
        }
        try {
            // Touch the screen now: a DISPLAY that names no reachable X server fails here, with an Error.
            GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice();
            Toolkit.getDefaultToolkit();
        } catch (AWTError | HeadlessException e) {
            throw new BadInputException("cannot open the display: " + e.getMessage());
        }
    }

    /** Shows a viewer on a source and blocks until its window is closed. */
    public static void showAndWait(FrameSource source, String title) {
        CountDownLatch closed = new CountDownLatch(1);
        AtomicReference<RuntimeException> failed = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                try {
                    ViewerWindow.open(source, title).onClose(closed::countDown);
                } catch (RuntimeException e) {
                    failed.set(e);
                    closed.countDown();
                }
            });
            closed.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("the viewer failed to open", e.getCause());
        }
        if (failed.get() != null) {
            throw failed.get();
        }
    }
}
