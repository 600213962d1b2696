package qsoccer.replay;

import java.util.Arrays;

import qsoccer.match.Match;
import qsoccer.match.Side;

/**
 * The state of the pitch at one moment as a recording holds it: ball, players, score and clock.
 * A mutable buffer, filled again and again by {@link FrameSource#sample}, because the viewer
 * draws sixty of them a second and should not allocate each.
 */
public final class Frame {
    /** Match time in seconds. */
    public double time;
    public double ballX;
    public double ballY;
    /** Height of the ball's centre in metres (0.11 when it lies on the grass). */
    public double ballZ;
    public int homeGoals;
    public int awayGoals;
    /** Player positions in metres, indexed like the match (0-10 home, 11-21 away). */
    public final double[] x = new double[Match.PLAYERS];
    public final double[] y = new double[Match.PLAYERS];
    /** Facing in radians counter-clockwise from +x, in (-pi, pi]. */
    public final double[] heading = new double[Match.PLAYERS];
    /** The action each player is running (1-28), or 0 for none (just after a kick-off). */
    public final int[] action = new int[Match.PLAYERS];

    /** Goals of a side. */
    public int goals(Side side) {
        return side == Side.HOME ? homeGoals : awayGoals;
    }

    /** Resets every field, for a source that has no frame yet. */
    public void clear(double t) {
        time = t;
        ballX = 0;
        ballY = 0;
        ballZ = 0;
        homeGoals = 0;
        awayGoals = 0;
        Arrays.fill(x, 0);
        Arrays.fill(y, 0);
        Arrays.fill(heading, 0);
        Arrays.fill(action, 0);
    }
}
