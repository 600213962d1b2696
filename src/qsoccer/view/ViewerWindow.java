package qsoccer.view;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Point;
import java.awt.event.ActionEvent;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.File;
import java.util.ArrayList;
import java.util.List;

import javax.swing.AbstractAction;
import javax.swing.AbstractButton;
import javax.swing.ActionMap;
import javax.swing.BorderFactory;
import javax.swing.InputMap;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JEditorPane;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JToggleButton;
import javax.swing.JViewport;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.filechooser.FileNameExtensionFilter;
import javax.swing.plaf.basic.BasicSplitPaneUI;
import javax.swing.text.DefaultCaret;

import qsoccer.replay.DecisionRecord;
import qsoccer.replay.Frame;
import qsoccer.replay.FrameSource;

/**
 * The viewer's window: the pitch, an inspector for the clicked player, a timeline with goal marks
 * and a row of controls, all driven by one {@link Playback}. A Swing timer advances the playback
 * with the wall clock and repaints. Build it on the event dispatch thread.
 */
public final class ViewerWindow {
    /** Repaint interval in milliseconds (about 60 frames a second). */
    static final int TICK_MS = 16;

    private final JFrame frame;
    private final Playback playback;
    private final PitchPanel pitch;
    private final TimelineBar timeline;
    private final JEditorPane inspector = new JEditorPane("text/html", "");
    private final JLabel clock = new JLabel();
    private final JLabel speed = new JLabel();
    private final JButton play = button("Play", "play / pause (Space)");
    private final JToggleButton zones = new JToggleButton("Zones");
    private final JToggleButton help = new JToggleButton("Help");
    private final Timer timer;
    private Shown lastShown;

    /** What the window shows, to tell whether a timer tick must redraw. */
    private record Shown(FrameSource source, double time, double edge, boolean complete, int events, int selected,
                         boolean zones, boolean help, double speed, boolean playing) {
        static Shown of(Playback p) {
            FrameSource s = p.source();
            return new Shown(s, p.time(), s.lastTime(), s.complete(), s.eventCount(), p.selected(), p.zones(),
                    p.help(), p.speed(), p.playing());
        }
    }
    private final Frame inspected = new Frame();
    private final List<Runnable> closeHooks = new ArrayList<>();
    private String inspectorHtml = "";
    /** The inspector's width at first, in pixels. */
    private static final int INSPECTOR_WIDTH = 330;
    private int inspectorWidth = INSPECTOR_WIDTH;
    private int inspectedPlayer = -1;
    private long lastNanos;
    private boolean failureShown;

    private ViewerWindow(FrameSource source, String title) {
        playback = new Playback(source);
        frame = new JFrame(title);
        frame.setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        pitch = new PitchPanel(playback);
        timeline = new TimelineBar(playback);

        inspector.setEditable(false);
        // The reader's place is kept by keepPlace; the caret must not scroll to itself on new text.
        ((DefaultCaret) inspector.getCaret()).setUpdatePolicy(DefaultCaret.NEVER_UPDATE);
        inspector.setFocusable(false);
        inspector.putClientProperty(JEditorPane.HONOR_DISPLAY_PROPERTIES, Boolean.TRUE);
        JScrollPane side = new JScrollPane(inspector);
        side.setPreferredSize(new Dimension(INSPECTOR_WIDTH, 600));
        side.setMinimumSize(new Dimension(220, 100));
        side.setBorder(BorderFactory.createEmptyBorder());
        // A divider the user can drag: in a small window the inspector gives up width to the
        // pitch; a larger window's extra width goes to the pitch.
        pitch.setMinimumSize(new Dimension(200, 150));
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, true, pitch, side);
        split.setResizeWeight(1.0);
        split.setBorder(BorderFactory.createEmptyBorder());
        split.setOneTouchExpandable(true);
        // The split pane binds the arrow keys, Home and End to its divider; they step the replay.
        split.setInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT, new InputMap());
        split.setInputMap(JComponent.WHEN_FOCUSED, new InputMap());
        // The inspector keeps the width the user gave it (INSPECTOR_WIDTH at first), but never more than
        // 40 % of the window: a small window shrinks both instead of only the pitch.
        split.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                fitDivider(split);
            }
        });
        if (split.getUI() instanceof BasicSplitPaneUI ui) {
            // Only the user's own drags and the one-touch arrows set the width to keep: a
            // collapsed inspector stays collapsed when the window is resized.
            ui.getDivider().addMouseListener(new MouseAdapter() {
                @Override
                public void mouseReleased(MouseEvent e) {
                    SwingUtilities.invokeLater(() -> keepInspectorWidth(split));
                }
            });
            for (java.awt.Component c : ui.getDivider().getComponents()) {
                if (c instanceof javax.swing.AbstractButton arrow) {
                    arrow.addActionListener(e -> SwingUtilities.invokeLater(() -> keepInspectorWidth(split)));
                }
            }
        }

        JPanel south = new JPanel(new BorderLayout());
        south.add(timeline, BorderLayout.NORTH);
        south.add(controls(), BorderLayout.CENTER);

        frame.getContentPane().setBackground(Palette.BACKGROUND);
        frame.add(split, BorderLayout.CENTER);
        frame.add(south, BorderLayout.SOUTH);
        bindKeys(frame.getRootPane());
        frame.pack();
        frame.setMinimumSize(new Dimension(640, 420));
        frame.setLocationByPlatform(true);

        timer = new Timer(TICK_MS, e -> tick());
        // The keys act wherever the focus is in the window (bindKeys), but only once something in
        // it holds the focus: the pitch takes it whenever the window gains it with no owner, so
        // that no click is needed first, whatever the window manager does.
        frame.addWindowFocusListener(new WindowAdapter() {
            @Override
            public void windowGainedFocus(WindowEvent e) {
                if (frame.getFocusOwner() == null) {
                    pitch.requestFocusInWindow();
                }
            }
        });
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                timer.stop();
                closeSource(playback.source());
                closeHooks.forEach(Runnable::run);
            }
        });
        refresh();
    }

    /** Builds and shows a viewer on a source; call on the event dispatch thread. */
    public static ViewerWindow open(FrameSource source, String title) {
        ViewerWindow w = new ViewerWindow(source, title);
        w.frame.setVisible(true);
        w.frame.toFront();
        w.pitch.requestFocusInWindow();
        w.lastNanos = System.nanoTime();
        w.timer.start();
        return w;
    }

    /** Runs {@code r} once the window has been closed and disposed. */
    public void onClose(Runnable r) {
        closeHooks.add(r);
    }

    /** The playback the window shows (for tests and tools; touch it on the event thread). */
    public Playback playback() {
        return playback;
    }

    /** The Swing frame. */
    public JFrame frame() {
        return frame;
    }

    /** The component that draws the pitch. */
    public JComponent pitch() {
        return pitch;
    }

    /** Keeps the inspector width the user just set; a drag past 40 % of the window snaps back to it. */
    private void keepInspectorWidth(JSplitPane split) {
        inspectorWidth = Math.max(0, split.getWidth() - split.getDividerSize() - split.getDividerLocation());
        fitDivider(split);
    }

    private void fitDivider(JSplitPane split) {
        int w = split.getWidth() - split.getDividerSize();
        int inspectorPx = Math.min(inspectorWidth, (int) (0.4 * w));
        split.setDividerLocation(Math.max(0, w - inspectorPx));
    }

    /** The inspector's current HTML. */
    public String inspectorHtml() {
        return inspectorHtml;
    }

    /** Closes the window. */
    public void dispose() {
        frame.dispose();
    }

    private JPanel controls() {
        JPanel p = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        p.setBackground(Palette.SCOREBOARD);
        p.add(button("|<", "first frame (Home)", playback::home));
        p.add(button("<", "step back (Left; Shift: 5 s)", playback::stepBack));
        play.addActionListener(e -> act(playback::togglePlay));
        // As wide as its wider label, so the buttons after it do not move at every toggle.
        play.setText("Pause");
        java.awt.Dimension wide = play.getPreferredSize();
        play.setText("Play");
        play.setPreferredSize(wide);
        p.add(play);
        p.add(button(">", "step forward (Right; Shift: 5 s)", playback::stepForward));
        p.add(button(">|", "last frame (End)", playback::end));
        p.add(button("-", "slower (-)", playback::slower));
        speed.setForeground(Palette.TEXT);
        speed.setPreferredSize(new Dimension(42, 20));
        speed.setHorizontalAlignment(JLabel.CENTER);
        p.add(speed);
        p.add(button("+", "faster (+)", playback::faster));
        zones.setFocusable(false);
        zones.setToolTipText("zones of the 35-input encoder (Z)");
        zones.addActionListener(e -> act(playback::toggleZones));
        p.add(zones);
        help.setFocusable(false);
        help.setToolTipText("keys (H)");
        help.addActionListener(e -> act(playback::toggleHelp));
        p.add(help);
        p.add(button("Open...", "open another replay (O)", this::openFile));
        clock.setForeground(Palette.TEXT);
        clock.setBorder(BorderFactory.createEmptyBorder(0, 12, 0, 0));
        p.add(clock);
        return p;
    }

    private static JButton button(String label, String tip) {
        JButton b = new JButton(label);
        // Buttons must not take the keyboard focus, or Space would press them instead of playing.
        b.setFocusable(false);
        b.setToolTipText(tip);
        b.setMargin(new java.awt.Insets(2, 8, 2, 8));
        return b;
    }

    private JButton button(String label, String tip, Runnable r) {
        JButton b = button(label, tip);
        b.addActionListener(e -> act(r));
        return b;
    }

    private void bindKeys(JComponent root) {
        InputMap in = root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        ActionMap am = root.getActionMap();
        key(in, am, "play", playback::togglePlay, "pressed SPACE");
        key(in, am, "forward", playback::stepForward, "pressed RIGHT", "pressed KP_RIGHT");
        key(in, am, "back", playback::stepBack, "pressed LEFT", "pressed KP_LEFT");
        key(in, am, "jumpForward", () -> playback.jump(1), "shift pressed RIGHT");
        key(in, am, "jumpBack", () -> playback.jump(-1), "shift pressed LEFT");
        key(in, am, "home", playback::home, "pressed HOME");
        key(in, am, "end", playback::end, "pressed END");
        key(in, am, "escape", () -> {
            playback.select(-1);
            playback.closeHelp();
        }, "pressed ESCAPE");
        // Characters, not keys, for the rest: '+' sits on different keys on different keyboards,
        // and binding both a key and its character would fire twice.
        key(in, am, "faster", playback::faster, "typed +", "typed =");
        key(in, am, "slower", playback::slower, "typed -", "typed _");
        key(in, am, "zones", playback::toggleZones, "typed z", "typed Z");
        key(in, am, "help", playback::toggleHelp, "typed h", "typed H", "typed ?");
        key(in, am, "open", this::openFile, "typed o", "typed O");
        // As the title bar's close button: the window listener stops the timer and the source.
        key(in, am, "close", () -> frame.dispatchEvent(new WindowEvent(frame, WindowEvent.WINDOW_CLOSING)),
                "ctrl pressed W", "meta pressed W", "typed q", "typed Q");
    }

    private void key(InputMap in, ActionMap am, String name, Runnable r, String... strokes) {
        for (String s : strokes) {
            in.put(KeyStroke.getKeyStroke(s), name);
        }
        am.put(name, new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                act(r);
            }
        });
    }

    private void act(Runnable r) {
        r.run();
        refresh();
    }

    private void tick() {
        long now = System.nanoTime();
        // A stalled machine should not make the match leap ahead.
        double dt = Math.min(0.25, (now - lastNanos) / 1e9);
        lastNanos = now;
        playback.advance(dt);
        // Paused on a finished recording nothing changes: repainting 60 times a second anyway
        // would keep a core busy for a still picture. Only a change (play, a key, a click, a
        // live match's new frames) is drawn.
        Shown shown = Shown.of(playback);
        if (!shown.equals(lastShown)) {
            lastShown = shown;
            refresh();
        }
        if (!failureShown && playback.source().failure() != null) {
            failureShown = true;
            JOptionPane.showMessageDialog(frame, "The match stopped: " + playback.source().failure(), "qsoccer",
                    JOptionPane.ERROR_MESSAGE);
            regainFocus();
        }
    }

    /** Brings every control and the inspector up to date, and repaints. */
    private void refresh() {
        play.setText(playback.playing() ? "Pause" : "Play");
        double s = playback.speed();
        speed.setText(s >= 1 ? "x" + (int) s : s == 0.5 ? "x1/2" : "x1/4");
        zones.setSelected(playback.zones());
        help.setSelected(playback.help());
        FrameSource src = playback.source();
        src.sample(playback.time(), inspected);
        clock.setText(src.info().home().name() + " " + inspected.homeGoals + " - " + inspected.awayGoals + " "
                + src.info().away().name() + "    " + Clock.precise(playback.time()) + "  "
                + Clock.period(src.info(), playback.time()));
        String html;
        int sel = playback.selected();
        if (sel < 0) {
            html = "<html><body style='font-family:sans-serif;font-size:10px'><p><b>Inspector</b></p>"
                    + "<p>Click a player to see his role, skills, current action, the 35 inputs of his "
                    + "last decision, his view sectors and, for a learned policy, the scores behind "
                    + "his choice.</p><p>Press H for the keys.</p></body></html>";
        } else {
            DecisionRecord d = src.decisionAt(sel, playback.time());
            html = InspectorText.html(src.info(), inspected, sel, d);
        }
        if (!html.equals(inspectorHtml)) {
            inspectorHtml = html;
            // Keep the reader's place (his line, not his pixels) while the same player's page
            // updates; a new player starts at the top.
            ReadingPlace.Place place = sel == inspectedPlayer && inspector.getParent() instanceof JViewport vp
                    ? ReadingPlace.of(inspector, vp.getViewPosition().y) : null;
            inspectedPlayer = sel;
            inspector.setText(html);
            // At once, so that the page is never painted at the old pixels, and again once the
            // pane has taken its new height.
            keepPlace(place);
            SwingUtilities.invokeLater(() -> keepPlace(place));
        }
        pitch.repaint();
        timeline.repaint();
    }

    // Scrolls the inspector to the reader's place in its new page (the top for a new player).
    private void keepPlace(ReadingPlace.Place place) {
        if (inspector.getParent() instanceof JViewport vp) {
            int top = place == null ? 0 : (int) Math.round(ReadingPlace.top(inspector, place));
            int bottom = inspector.getPreferredSize().height - vp.getHeight();
            vp.setViewPosition(new Point(0, Math.max(0, Math.min(top, bottom))));
        }
    }

    private void openFile() {
        JFileChooser chooser = new JFileChooser(new File("."));
        chooser.setFileFilter(new FileNameExtensionFilter("qsoccer replays (*.qsr)", "qsr"));
        int answer = chooser.showOpenDialog(frame);
        regainFocus();
        if (answer != JFileChooser.APPROVE_OPTION) {
            return;
        }
        open(chooser.getSelectedFile().toPath());
    }

    // After a dialog the keys must reach this window again; a desktop's window manager gives the
    // focus back, a bare X server (or a manager that does not) leaves it nowhere.
    private void regainFocus() {
        frame.toFront();
        frame.requestFocus();
        pitch.requestFocusInWindow();
    }

    /** Loads another replay into this window, or shows the one-line reason it cannot. */
    public void open(java.nio.file.Path file) {
        Viewer.Loaded l = Viewer.load(file);
        if (l.error() != null) {
            JOptionPane.showMessageDialog(frame, l.error(), "Cannot open replay", JOptionPane.ERROR_MESSAGE);
            regainFocus();
            return;
        }
        FrameSource old = playback.source();
        playback.load(l.replay());
        closeSource(old);
        frame.setTitle("qsoccer - " + file.getFileName());
        refresh();
    }

    private static void closeSource(FrameSource s) {
        if (s instanceof AutoCloseable c) {
            try {
                c.close();
            } catch (Exception e) {
                // Closing a finished live match cannot fail in a way the user could act on.
            }
        }
    }

    /** Whether any button of the window is focusable (they must not be: see {@link #button}). */
    boolean anyFocusableButton() {
        return anyFocusable(frame.getContentPane());
    }

    private static boolean anyFocusable(java.awt.Container c) {
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof AbstractButton && k.isFocusable()) {
                return true;
            }
            if (k instanceof java.awt.Container kc && anyFocusable(kc)) {
                return true;
            }
        }
        return false;
    }
}
