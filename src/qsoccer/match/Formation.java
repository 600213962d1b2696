package qsoccer.match;

import java.util.List;

import qsoccer.geom.Num;

/**
 * Home positions of a team's players in the team's own frame (own goal at x' = -55), from the
 * roles in sheet order: one line per role, players spread across it in file order, left (+y') first.
 * The shape slides with the ball so that the team keeps its structure relative to play.
 */
public final class Formation {
    // Depth of each role's line when the ball is on the centre spot (metres, own frame).
    private static final double GK_X = -51.5;
    private static final double DEF_X = -34.0;
    private static final double MID_X = -13.0;
    private static final double ATT_X = 4.0;
    // How far the lines follow the ball along the length, and across the width.
    private static final double FOLLOW_X = 0.55;
    private static final double FOLLOW_Y = 0.30;

    private final double[] baseX;
    private final double[] baseY;
    private final Role[] roles;

    /** Builds the shape for the players of a sheet, in sheet order. */
    public Formation(List<PlayerSheet> players) {
        int n = players.size();
        baseX = new double[n];
        baseY = new double[n];
        roles = new Role[n];
        int[] count = new int[Role.values().length];
        for (PlayerSheet p : players) {
            count[p.role().ordinal()]++;
        }
        int[] seen = new int[Role.values().length];
        for (int i = 0; i < n; i++) {
            Role r = players.get(i).role();
            roles[i] = r;
            int k = seen[r.ordinal()]++;
            int m = count[r.ordinal()];
            double span = Num.min(44.0, 14.0 * (m - 1));
            baseY[i] = m == 1 ? 0.0 : span / 2 - k * span / (m - 1);
            baseX[i] = switch (r) {
                case GK -> GK_X;
                case DEF -> DEF_X;
                case MID -> MID_X;
                case ATT -> ATT_X;
            };
        }
    }

    /** Number of players in the shape. */
    public int size() {
        return baseX.length;
    }

    /** Home x' of player k when the ball is on the centre spot. */
    public double baseX(int k) {
        return baseX[k];
    }

    /** Home y' of player k when the ball is on the centre spot. */
    public double baseY(int k) {
        return baseY[k];
    }

    /** Home x' of player k with the ball at (ballX, ballY) in the own frame. */
    public double homeX(int k, double ballX, double ballY) {
        if (roles[k] == Role.GK) {
            return GK_X;
        }
        double x = baseX[k] + FOLLOW_X * ballX;
        return switch (roles[k]) {
            case DEF -> clamp(x, -46.0, 8.0);
            case MID -> clamp(x, -38.0, 30.0);
            default -> clamp(x, -20.0, 42.0);
        };
    }

    /** Home y' of player k with the ball at (ballX, ballY) in the own frame. */
    public double homeY(int k, double ballX, double ballY) {
        if (roles[k] == Role.GK) {
            return clamp(ballY * 0.08, -2.5, 2.5);
        }
        return clamp(baseY[k] + FOLLOW_Y * ballY, -34.0, 34.0);
    }

    /** Kick-off x' of player k: the home position pulled into the own half. */
    public double kickOffX(int k) {
        return Num.min(baseX[k], -1.5);
    }

    private static double clamp(double v, double lo, double hi) {
        return v < lo ? lo : (v > hi ? hi : v);
    }
}
