package qsoccer.cli;

import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;

import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;
import qsoccer.io.PngFiles;
import qsoccer.replay.Replay;
import qsoccer.view.FramePainter;
import qsoccer.view.FrameRenderer;

/** {@code render}: draws one viewer frame of a replay into a PNG, without a screen. */
final class RenderCommand implements Command {
    static final int DEFAULT_WIDTH = 1280;
    static final int DEFAULT_HEIGHT = 840;

    @Override
    public String name() {
        return "render";
    }

    @Override
    public String summary() {
        return "draw one frame of a replay into a PNG (headless)";
    }

    @Override
    public String help() {
        return """
            usage: render F.qsr --at SECONDS --out F.png [--width W] [--height H]
                          [--zones] [--player home-7]

            Draws the replay's pitch at one moment, as the viewer shows it, into a PNG
            file. Needs no display.

              --at SECONDS   match time to draw (0 to the match's length)
              --out F.png    the picture to write
              --width W      width in pixels, 200-8000 (default 1280)
              --height H     height in pixels, 150-8000 (default 840)
              --zones        also draw the encoder's zones
              --player P     select a player (home-7, away-1...): his view sectors
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Headless.ensure();
        Options o = Options.parse(name(), args, Set.of("at", "out", "width", "height", "player"), Set.of("zones", "quiet"));
        // The replay first: without it the other options have nothing to refer to.
        ReplayFiles.requireOne(o, name());
        if (!o.has("at")) {
            throw new BadInputException("--at SECONDS is required");
        }
        Path png = o.outputFile("out");
        if (png == null) {
            throw new BadInputException("--out F.png is required");
        }
        int width = (int) o.integer("width", DEFAULT_WIDTH, 200, 8000);
        int height = (int) o.integer("height", DEFAULT_HEIGHT, 150, 8000);
        String atText = o.string("at", "");
        double at;
        try {
            at = Numbers.decimal(atText.trim());
        } catch (NumberFormatException e) {
            throw new BadInputException("--at: expected seconds, got \"" + atText + "\"");
        }
        Options.notSameFile("out", png, "the replay being read", Options.path("the replay", o.positional().get(0)));
        // The picture is a PNG: a name that says otherwise (f.jpg) would mislead whoever opens it.
        String name = png.getFileName().toString();
        int dot = name.lastIndexOf('.');
        if (dot > 0 && !name.substring(dot + 1).equalsIgnoreCase("png")) {
            throw new BadInputException("--out: " + png + " names a ." + name.substring(dot + 1)
                    + " file; the picture is a PNG (name it .png)");
        }
        Replay r = ReplayFiles.positional(o, name());
        if (!(at >= r.firstTime() && at <= r.lastTime())) {
            throw new BadInputException(String.format(Locale.ROOT, "--at: %s s is outside the match (%.1f to %.1f s)",
                    atText, r.firstTime(), r.lastTime()));
        }
        int selected = o.has("player") ? ReplayFiles.player(r.info(), "player", o.string("player", "")) : -1;
        FramePainter.Overlay overlay = new FramePainter.Overlay(o.flag("zones"), selected, "", null, null);
        BufferedImage picture = FrameRenderer.render(r, at, width, height, overlay);
        Options.writing("out", () -> PngFiles.write(picture, png));
        return 0;
    }
}
