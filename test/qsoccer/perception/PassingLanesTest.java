package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.geom.Planar;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.physics.Pitch;

/**
 * Inputs 26 and 27 as the encoder computes them (it skips lanes that can no longer change an
 * input) equal the plain rule: 26 when some known teammate has a free lane, 27 when one of those
 * is at least 5 m nearer the goal with space in front of him.
 */
class PassingLanesTest {
    @Test
    void theShortcutGivesThePlainRuleOnRandomScenes() {
        SplittableRandom r = new SplittableRandom(5);
        int both = 0;
        for (int trial = 0; trial < 3000; trial++) {
            int self = 1 + r.nextInt(10) + (r.nextBoolean() ? 0 : Match.TEAM_SIZE);
            Scene s = new Scene(self, trial);
            Player me = s.me();
            me.x = r.nextDouble(-50, 50);
            me.y = r.nextDouble(-32, 32);
            double now = s.now();
            for (int j = 0; j < Match.PLAYERS; j++) {
                // Crowded scenes, so that lanes are blocked as often as free; some players unknown.
                double age = r.nextInt(4) == 0 ? 5.0 : r.nextDouble(0, 2);
                s.mem.see(j, me.x + r.nextDouble(-30, 30), me.y + r.nextDouble(-20, 20), now - age, Memory.NOT_SEEN);
            }
            long bits = Encoder.encode(s.match, self, s.mem);
            boolean[] plain = plainRule(s, self, now);
            assertEquals(plain[0], Inputs.get(bits, Inputs.CAN_PASS), "input 26, trial " + trial);
            assertEquals(plain[1], Inputs.get(bits, Inputs.CAN_THROUGH_PASS), "input 27, trial " + trial);
            both += plain[0] && !plain[1] ? 1 : 0;
        }
        // The scenes exercise the shortcut: many have a free lane but no through pass.
        assertTrue(both > 300, "scenes with a free lane and no through pass: " + both);
    }

    private static boolean[] plainRule(Scene s, int self, double now) {
        Player me = s.me();
        int sign = me.side.attackSign();
        int oppFirst = Match.first(me.side.opponent());
        int knownOpp = 0;
        for (int j = 0; j < Match.TEAM_SIZE; j++) {
            if (s.mem.known(oppFirst + j, now)) {
                knownOpp |= 1 << j;
            }
        }
        double myGoalDist = Planar.dist(sign * me.x, sign * me.y, Pitch.HALF_LENGTH, 0);
        boolean canPass = false;
        boolean through = false;
        int mateFirst = Match.first(me.side);
        for (int t = mateFirst; t < mateFirst + Match.TEAM_SIZE; t++) {
            if (t == self || !s.mem.known(t, now)) {
                continue;
            }
            double tx = s.mem.x(t);
            double ty = s.mem.y(t);
            if (Encoder.laneFree(me.x, me.y, tx, ty, oppFirst, knownOpp, s.mem)) {
                canPass = true;
                if (Planar.dist(sign * tx, sign * ty, Pitch.HALF_LENGTH, 0) <= myGoalDist - Encoder.THROUGH_GAIN
                        && Encoder.spaceInFront(sign * tx, sign * ty, sign, oppFirst, knownOpp, s.mem)) {
                    through = true;
                }
            }
        }
        return new boolean[] {canPass, through};
    }
}
