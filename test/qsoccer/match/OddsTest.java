package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The skills' odds in a tackle, a contest for a loose ball and a first touch, rule by rule. */
class OddsTest {
    private static Player player(int index, Side side, Skills skills) {
        return new Player(index, side, 1, new PlayerSheet(index + 1, "P" + index, Role.MID, skills));
    }

    /** A tackler at the origin and a carrier 1 m away on the x axis, facing {@code heading}. */
    private static double tackle(Skills tackler, Skills carrier, double heading, boolean sliding) {
        Player t = player(1, Side.HOME, tackler);
        Player c = player(12, Side.AWAY, carrier);
        c.x = 1;
        c.heading = heading;
        return Odds.tackleWin(t, c, sliding);
    }

    @Test
    void aLevelTackleFaceToFaceIsFiftyFiveInAHundredScaledByConsistency() {
        Skills level = Skills.uniform(10);
        Player t = player(1, Side.HOME, level);
        // Facing the tackler (the carrier at x = 1 looks back to the origin): no shielding.
        double p = tackle(level, level, Math.PI, false);
        assertEquals(0.5 + 0.05 / t.noiseScale, p, 1e-12);
    }

    @Test
    void shieldingTheBallLowersTheOddsAndTheyStayWithinATenthAndNineTenths() {
        Skills level = Skills.uniform(10);
        double faceToFace = tackle(level, level, Math.PI, false);
        double fromBehind = tackle(level, level, 0, false);
        assertTrue(fromBehind < faceToFace, fromBehind + " vs " + faceToFace);
        assertEquals(0.9, tackle(Skills.uniform(20), Skills.uniform(1), Math.PI, false), 1e-12);
        assertEquals(0.1, tackle(Skills.uniform(1), Skills.uniform(20), 0, false), 1e-12);
    }

    @Test
    void aSlideReadsSlidingAndAStandingTackleReadsTackle() {
        Skills level = Skills.uniform(10);
        Skills slider = level.with(Skill.SLIDING, 20);
        assertEquals(tackle(level, level, Math.PI, false), tackle(slider, level, Math.PI, false), 1e-12);
        assertTrue(tackle(slider, level, Math.PI, true) > tackle(level, level, Math.PI, true));
    }

    @Test
    void theStrongerPlayerWeighsMoreAtALooseBall() {
        Player weak = player(1, Side.HOME, Skills.uniform(5));
        Player strong = player(12, Side.AWAY, Skills.uniform(5).with(Skill.STRENGTH, 20));
        assertTrue(Odds.duelStrength(strong) > Odds.duelStrength(weak));
        assertTrue(Odds.duelStrength(weak) > 0, "even the weakest may win it");
    }

    @Test
    void aFirstTouchFailsMoreOftenForAFastOrHighBallAndAtMost85InAHundred() {
        Player p = player(1, Side.HOME, Skills.uniform(10));
        double easy = Odds.firstTouchFailure(p, 5, 0.1);
        assertTrue(Odds.firstTouchFailure(p, 25, 0.1) > easy, "fast");
        assertTrue(Odds.firstTouchFailure(p, 5, 1.0) > easy, "high");
        assertEquals(0.85, Odds.firstTouchFailure(p, 200, 1.0), 1e-12);
        Player skilled = player(2, Side.HOME, Skills.uniform(10).with(Skill.ACCEPT_BALL, 20));
        assertTrue(Odds.firstTouchFailure(skilled, 20, 0.1) < Odds.firstTouchFailure(p, 20, 0.1), "Accept Ball");
    }
}
