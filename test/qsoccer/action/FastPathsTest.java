package qsoccer.action;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.TeamSheet;
import qsoccer.physics.Pitch;

/** The shortcuts taken for speed in the behaviours give exactly what the plain code gives. */
class FastPathsTest {
    private static final double[] SPECIAL = {Double.NaN, 0.0, -0.0, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
        Pitch.HALF_LENGTH, -Pitch.HALF_LENGTH, Pitch.HALF_WIDTH, -Pitch.HALF_WIDTH, Math.nextUp(Pitch.HALF_LENGTH),
        Math.nextDown(-Pitch.HALF_WIDTH), 1e-300, -1e-300, 12.5, -80.0};

    @Test
    void clampsEqualMathMaxOfMathMinBitForBit() {
        SplittableRandom r = new SplittableRandom(1);
        for (int i = 0; i < 10_000 + SPECIAL.length; i++) {
            double x = i < SPECIAL.length ? SPECIAL[i] : r.nextDouble(-80, 80);
            assertEquals(Double.doubleToRawLongBits(Math.max(-Pitch.HALF_LENGTH, Math.min(Pitch.HALF_LENGTH, x))),
                    Double.doubleToRawLongBits(ActionContext.clampX(x)), "x " + x);
            assertEquals(Double.doubleToRawLongBits(Math.max(-Pitch.HALF_WIDTH, Math.min(Pitch.HALF_WIDTH, x))),
                    Double.doubleToRawLongBits(ActionContext.clampY(x)), "y " + x);
        }
    }

    @Test
    void interceptTimeWithoutOffsetEqualsTheGeneralLoop() {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 1, new SplittableRandom(2));
        Player p = m.player(3);
        SplittableRandom r = new SplittableRandom(3);
        for (int i = 0; i < 20_000; i++) {
            p.x = r.nextDouble(-50, 50);
            p.y = r.nextDouble(-30, 30);
            double bx = i % 7 == 0 ? -0.0 : r.nextDouble(-50, 50);
            double by = r.nextDouble(-30, 30);
            double vx = i % 5 == 0 ? 0 : r.nextDouble(-8, 8);
            double vy = i % 5 == 0 ? 0 : r.nextDouble(-8, 8);
            double general = generalInterceptTime(p, bx, by, vx, vy);
            assertEquals(general, Moves.interceptTime(p, bx, by, vx, vy, 0.0), "case " + i);
            assertEquals(general, Moves.interceptTime(p, bx, by, vx, vy, -0.0), "case " + i + ", offset -0.0");
        }
    }

    // Moves.interceptTime's loop as it reads for any offset, here with offset 0.
    private static double generalInterceptTime(Player p, double bx, double by, double vx, double vy) {
        double offset = 0.0;
        double gx = ActionContext.ownGoalX(p);
        int steps = (int) Math.round(Moves.PURSUIT_HORIZON / Moves.PURSUIT_STEP);
        for (int k = 0; k <= steps; k++) {
            double t = k * Moves.PURSUIT_STEP;
            double px = bx + vx * t;
            double py = by + vy * t;
            double ox = gx - px;
            double oy = -py;
            double o = Math.max(1e-6, Math.sqrt(ox * ox + oy * oy));
            double reach = p.topSpeed * Math.max(0, t - 0.2) + 0.3;
            double ex = px + ox / o * offset - p.x;
            double ey = py + oy / o * offset - p.y;
            if (ex * ex + ey * ey <= reach * reach) {
                return t;
            }
        }
        return Moves.PURSUIT_HORIZON;
    }
}
