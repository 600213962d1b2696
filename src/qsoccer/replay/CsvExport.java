package qsoccer.replay;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;

import qsoccer.geom.Angles;
import qsoccer.io.AtomicFiles;
import qsoccer.match.Match;

/**
 * Writes a replay's frames as CSV rows {@code time_s,object,x,y,z,heading,action}: per frame one
 * {@code ball} row (x, y, z; heading and action blank) then one row per player labelled like
 * {@code home-7} (x, y, heading in degrees counter-clockwise from +x, action id 1-28 or 0 for
 * none; z blank, since players have no height in the model). Metres and degrees with two decimals.
 */
public final class CsvExport {
    /** The header row. */
    public static final String HEADER = "time_s,object,x,y,z,heading,action";

    private CsvExport() {}

    /** Writes the CSV file atomically. */
    public static void write(Replay r, Path file) {
        AtomicFiles.writeText(file, w -> rows(r, w));
    }

    /** Writes the header and every row. */
    public static void rows(Replay r, Writer w) throws IOException {
        w.write(HEADER);
        w.write('\n');
        MatchInfo info = r.info();
        String[] labels = new String[Match.PLAYERS];
        for (int i = 0; i < Match.PLAYERS; i++) {
            labels[i] = info.label(i);
        }
        Frame f = new Frame();
        StringBuilder sb = new StringBuilder(4096);
        int n = r.frameCount();
        for (int k = 0; k < n; k++) {
            r.frame(k, f);
            sb.setLength(0);
            fixed(sb, f.time);
            sb.append(",ball,");
            fixed(sb, f.ballX);
            sb.append(',');
            fixed(sb, f.ballY);
            sb.append(',');
            fixed(sb, f.ballZ);
            sb.append(",,\n");
            for (int i = 0; i < Match.PLAYERS; i++) {
                fixed(sb, f.time);
                sb.append(',').append(labels[i]).append(',');
                fixed(sb, f.x[i]);
                sb.append(',');
                fixed(sb, f.y[i]);
                sb.append(",,");
                fixed(sb, Angles.deg(f.heading[i]));
                sb.append(',').append(f.action[i]).append('\n');
            }
            w.append(sb);
        }
    }

    /** A number with exactly two decimals, locale-free and without String.format's cost. */
    static void fixed(StringBuilder sb, double v) {
        long c = Math.round(v * 100);
        if (c < 0) {
            sb.append('-');
            c = -c;
        }
        sb.append(c / 100).append('.');
        long frac = c % 100;
        if (frac < 10) {
            sb.append('0');
        }
        sb.append(frac);
    }
}
