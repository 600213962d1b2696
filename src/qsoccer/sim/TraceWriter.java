package qsoccer.sim;

import java.nio.file.Path;

import qsoccer.io.AtomicFiles;
import qsoccer.match.Player;
import qsoccer.perception.Inputs;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;

/** Collects one CSV row per decision ({@code time_s,team,number,role,inputs,action,policy}) and writes them atomically. */
public final class TraceWriter implements DecisionListener {
    /** The header row. */
    public static final String HEADER = "time_s,team,number,role,inputs,action,policy";

    private final StringBuilder rows = new StringBuilder(1 << 16);

    public TraceWriter() {
        rows.append(HEADER).append('\n');
    }

    @Override
    public void onDecision(Player p, Decision d, int action, Policy policy) {
        appendTime(rows, d.time);
        rows.append(',').append(p.side.label()).append(',').append(p.sheet.number()).append(',')
                .append(p.role.code()).append(',');
        Inputs.append(rows, d.inputs);
        rows.append(',').append(action).append(',').append(policy.name()).append('\n');
    }

    /** Seconds with two decimals (match times are multiples of the 0.05 s step), locale-free. */
    public static void appendTime(StringBuilder sb, double t) {
        long centis = Math.round(t * 100);
        sb.append(centis / 100).append('.');
        long c = centis % 100;
        if (c < 10) {
            sb.append('0');
        }
        sb.append(c);
    }

    /** The trace so far as text. */
    public String text() {
        return rows.toString();
    }

    /** Writes the trace to a file atomically. */
    public void write(Path file) {
        AtomicFiles.writeText(file, w -> w.append(rows));
    }
}
