package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Set;

import qsoccer.io.BadInputException;
import qsoccer.replay.CsvExport;
import qsoccer.replay.Replay;

/** {@code export}: writes a replay's frames as CSV rows. */
final class ExportCommand implements Command {
    @Override
    public String name() {
        return "export";
    }

    @Override
    public String summary() {
        return "write a replay's frames as CSV";
    }

    @Override
    public String help() {
        return """
            usage: export F.qsr --csv F.csv

            Writes one row per object and frame (a frame every 0.1 s):
              time_s,object,x,y,z,heading,action
            object is ball, or a player as home-7, away-1 (side and shirt number).
            x, y, z in metres (z is the ball centre's height; blank for players),
            heading in degrees counter-clockwise from +x (blank for the ball),
            action the running action id 1-28 (0 none; blank for the ball).
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of("csv"), Set.of("quiet"));
        Path csv = o.outputFile("csv");
        if (csv == null) {
            throw new BadInputException("--csv F.csv is required");
        }
        if (!o.positional().isEmpty()) {
            Options.notSameFile("csv", csv, "the replay being read", Options.path("the replay", o.positional().get(0)));
        }
        Replay r = ReplayFiles.positional(o, name());
        Options.writing("csv", () -> CsvExport.write(r, csv));
        return 0;
    }
}
