package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Set;

import qsoccer.replay.Replay;
import qsoccer.view.Viewer;

/** {@code view}: the Swing replay viewer. */
final class ViewCommand implements Command {
    @Override
    public String name() {
        return "view";
    }

    @Override
    public String summary() {
        return "watch a replay in the Swing viewer";
    }

    @Override
    public String help() {
        return """
            usage: view F.qsr

            Opens the replay in a window: play, pause, step, speed 1/4x-16x, a timeline
            with goal marks, the encoder's zones, and an inspector for the player you
            click (role, skills, action, the 35 inputs of his last decision, his view
            sectors, and the scores behind a learned policy's choice). Press H in the
            window for the keys. Returns when the window is closed.
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of(), Set.of("quiet"));
        // Load before any window exists, so that a bad file is one line on stderr and exit code 2.
        Replay r = ReplayFiles.positional(o, name());
        Viewer.requireDisplay();
        Main.oneLineForWindowErrors(name(), err);
        Viewer.showAndWait(r, "qsoccer - " + Options.path("the replay", o.positional().get(0)).getFileName());
        return 0;
    }
}
