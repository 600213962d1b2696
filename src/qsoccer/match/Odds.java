package qsoccer.match;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;

/** The chances the players' skills give in the match's duels and touches: a tackle, two players at a loose ball, a first touch. */
final class Odds {
    private Odds() {}

    /**
     * Tackle (or Sliding), Aggressive, Strength and Defensive of the tackler {@code t} against
     * Dribble, Balance and Strength of the carrier {@code c}: 0.55 when they are level and face to
     * face, 0.6 per unit of the difference of those means, less for a carrier who shields the
     * ball, spread toward a coin toss for an inconsistent tackler, and kept within 0.1 to 0.9.
     */
    static double tackleWin(Player t, Player c, boolean sliding) {
        Skills a = t.skills;
        Skills d = c.skills;
        double attack = ((sliding ? a.fraction(Skill.SLIDING) : a.fraction(Skill.TACKLE))
                + a.fraction(Skill.AGGRESSIVE) + a.fraction(Skill.STRENGTH) + a.fraction(Skill.DEFENSIVE)) / 4;
        double defend = (d.fraction(Skill.DRIBBLE) + d.fraction(Skill.BALANCE) + d.fraction(Skill.STRENGTH)) / 3;
        // A carrier who shields the ball (body between it and the tackler) is harder to rob: the
        // odds drop by 0.15 (1 - cos) with the angle, from 0 face to face to 0.30 from straight behind.
        double toTackler = Math.atan2(t.y - c.y, t.x - c.x);
        double facing = Math.cos(Angles.diff(toTackler, c.heading));
        double pWin = 0.55 + 0.6 * (attack - defend) - 0.15 * (1 - facing);
        // An inconsistent tackler's odds are spread toward a coin toss.
        pWin = 0.5 + (pWin - 0.5) / t.noiseScale;
        return Num.max(0.1, Num.min(0.9, pWin));
    }

    /** A player's weight when he and an opponent both reach a loose ball: he wins it with his share of the two. */
    static double duelStrength(Player p) {
        Skills s = p.skills;
        return 0.6 + s.fraction(Skill.STRENGTH) + s.fraction(Skill.BALANCE) + s.fraction(Skill.AGGRESSIVE);
    }

    /**
     * The chance that a player's first touch of a ball arriving at {@code rel} m/s (relative to
     * him) and {@code height} m fails: Accept Ball takes a comfortable ball almost always, a fast
     * or bouncing one less often, Technique a high one; an inconsistent player fails more.
     */
    static double firstTouchFailure(Player p, double rel, double height) {
        double accept = p.skills.fraction(Skill.ACCEPT_BALL);
        double technique = p.skills.fraction(Skill.TECHNIQUE);
        double comfort = 9.0 + 9.0 * accept;
        double fail = 0.02 + 0.045 * Num.max(0, rel - comfort) + (height > 0.5 ? 0.12 * (1 - technique) : 0);
        fail *= p.noiseScale;
        return Num.min(0.85, fail);
    }
}
