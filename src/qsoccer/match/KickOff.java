package qsoccer.match;

import java.util.List;

import qsoccer.geom.Num;
import qsoccer.physics.Pitch;

/** Where the players stand at a kick-off, and who takes it. */
final class KickOff {
    private KickOff() {}

    /** The kicker is the first attacker on the sheet, else the first midfielder, else the last player. */
    static int kickerSlot(List<PlayerSheet> ps) {
        for (Role r : new Role[] {Role.ATT, Role.MID, Role.DEF}) {
            for (int k = 0; k < ps.size(); k++) {
                if (ps.get(k).role() == r) {
                    return k;
                }
            }
        }
        return ps.size() - 1;
    }

    /**
     * Puts both teams at their formation's kick-off places in their own halves, standing, facing
     * the opponent goal, with nothing under way; the kicker of {@code kicking} beside the ball on
     * the centre spot and everyone else outside the centre circle.
     *
     * @param kickers each side's kicker, as a slot on its sheet
     * @param now     the match time, from which everyone decides anew
     */
    static void lineUp(Player[] players, Formation[] formations, int[] kickers, Side kicking, double now) {
        for (int s = 0; s < 2; s++) {
            Side side = s == 0 ? Side.HOME : Side.AWAY;
            Formation f = formations[s];
            int sign = side.attackSign();
            boolean kicks = side == kicking;
            int kicker = kicks ? kickers[s] : -1;
            for (int k = 0; k < Match.TEAM_SIZE; k++) {
                Player p = players[s * Match.TEAM_SIZE + k];
                double ox = f.kickOffX(k);
                double oy = f.baseY(k);
                if (k == kicker) {
                    ox = -0.6;
                    oy = 0.0;
                } else {
                    // Everyone but the kicker starts outside the centre circle.
                    double r = Math.sqrt(ox * ox + oy * oy);
                    double minR = Pitch.CENTRE_CIRCLE_RADIUS + 0.5;
                    if (r < minR) {
                        ox = -Math.sqrt(Num.max(0, minR * minR - oy * oy));
                    }
                }
                p.x = sign * ox;
                p.y = sign * oy;
                p.vx = 0;
                p.vy = 0;
                p.heading = side == Side.HOME ? 0.0 : Math.PI;
                p.targetX = p.x;
                p.targetY = p.y;
                p.targetSpeed = 0;
                p.faceFixed = false;
                p.facePoint = false;
                p.downUntil = 0;
                p.noTouchUntil = 0;
                p.action = 0;
                p.actionPhase = 0;
                p.actionTarget = -1;
                p.nextDecision = now;
            }
        }
    }
}
