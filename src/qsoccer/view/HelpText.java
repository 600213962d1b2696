package qsoccer.view;

import java.util.List;

/** The keys of the viewer, as its help overlay lists them. */
public final class HelpText {
    private HelpText() {}

    /** One line per key. */
    public static final List<String> LINES = List.of(
            "Keys",
            "",
            "Space          play / pause",
            "Right / Left   step one frame (0.1 s)",
            "Shift+arrows   jump 5 s",
            "+ / -          faster / slower (1/4x to 16x)",
            "Home / End     first / last frame",
            "Z              zones of the 35-input encoder",
            "H              this help",
            "O              open another replay",
            "Q / Ctrl+W     close the window",
            "Click          inspect a player (Esc: none);",
            "               again on a crowd: the next one",
            "",
            "Timeline: click or drag to seek; marks are goals.");
}
