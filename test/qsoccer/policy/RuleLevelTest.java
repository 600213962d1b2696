package qsoccer.policy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.io.BadInputException;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.perception.Inputs;

/** The rule team's levels: their specs, and the share of decisions each level makes at random. */
class RuleLevelTest {
    @Test
    void specsAndTheirCanonicalNames() {
        assertEquals("rule", RuleLevel.parse("rule").spec());
        assertEquals("rule", RuleLevel.parse("rule:hard").spec());
        assertEquals("rule", RuleLevel.parse("rule:0").spec());
        assertEquals("rule", RuleLevel.parse("rule:0.0").spec());
        assertEquals("rule", RuleLevel.parse("rule:-0").spec(), "minus zero is zero");
        assertEquals("rule:easy", RuleLevel.parse("rule:easy").spec());
        assertEquals("rule:medium", RuleLevel.parse("rule:medium").spec());
        assertEquals("rule:medium", RuleLevel.parse("rule:" + RuleLevel.MEDIUM.noise()).spec(),
                "a level's share is that level");
        assertEquals("rule:0.25", RuleLevel.parse("rule:0.25").spec());
        assertEquals("rule:0.25", RuleLevel.parse("rule:.250").spec());
        assertEquals("rule:1", RuleLevel.parse("rule:1").spec());
        assertEquals("rule:0.0001", RuleLevel.parse("rule:0.0001").spec(), "no exponent, so that it reads back");
        assertEquals(1e-4, RuleLevel.parse(RuleLevel.parse("rule:0.0001").spec()).noise());
        assertEquals(0.25, RuleLevel.parse("rule:0.25").noise());
        assertTrue(RuleLevel.EASY.noise() > RuleLevel.MEDIUM.noise() && RuleLevel.MEDIUM.noise() > 0);
    }

    @Test
    void badSpecsNameTheAcceptedForms() {
        for (String bad : new String[] {"rule:2", "rule:-0.1", "rule:easyy", "rule:", "rule:1.0001", "rule:0x1",
            "rule:1e-1", "rule:NaN", "rule:Infinity", "rule: 0.5", "rules"}) {
            BadInputException e = assertThrows(BadInputException.class, () -> Lineups.canonical(bad), bad);
            assertTrue(e.getMessage().contains("rule:easy, rule:medium, rule:hard or rule:P")
                    && e.getMessage().contains("random") && e.getMessage().contains("\"" + bad + "\""), e.getMessage());
        }
        assertEquals("random", Lineups.canonical("random"));
    }

    @Test
    void theFullTeamIsTheRulePolicyItself() {
        // rule:0 must leave the very bytes rule does: no extra draw from the player's stream.
        assertTrue(RuleLevel.parse("rule:0").outfieldPolicy() instanceof RulePolicy);
        assertTrue(RuleLevel.HARD.outfieldPolicy() instanceof RulePolicy);
        assertEquals("rule:easy", RuleLevel.EASY.outfieldPolicy().name());
    }

    @Test
    void keepersKeepTheRulesAtEveryLevel() {
        TeamSheet sheet = TeamSheet.defaultHome();
        Policy[] side = Lineups.side("rule:1", sheet);
        for (int k = 0; k < side.length; k++) {
            Role role = sheet.players().get(k).role();
            if (role == Role.GK) {
                assertSame(RulePolicy.class, side[k].getClass());
            } else {
                assertEquals("rule:1", side[k].name());
            }
        }
    }

    @Test
    void levelOneIsUniformOverTheLegalActions() {
        Policy p = RuleLevel.parse("rule:1").outfieldPolicy();
        Decision d = new Decision(new SplittableRandom(3));
        d.role = Role.MID;
        for (boolean hasBall : new boolean[] {true, false}) {
            d.legalMask = Action.legalMask(hasBall);
            // Inputs on which a rule would fire every time: the choice must still be uniform.
            d.inputs = hasBall ? bit(Inputs.I_HAVE_BALL) | bit(Inputs.CAN_PASS) : bit(Inputs.CLOSE_TO_BALL)
                    | bit(Inputs.OPPONENTS_HAVE_BALL);
            int n = 56_000;
            int[] counts = new int[Action.COUNT + 1];
            for (int i = 0; i < n; i++) {
                counts[p.choose(d)]++;
            }
            int legal = Integer.bitCount(d.legalMask);
            double expected = (double) n / legal;
            double sd = Math.sqrt(expected * (1 - 1.0 / legal));
            for (int a = 1; a <= Action.COUNT; a++) {
                if (d.legal(a)) {
                    assertTrue(Math.abs(counts[a] - expected) < 6 * sd, "action " + a + ": " + counts[a]);
                } else {
                    assertEquals(0, counts[a], "illegal action " + a);
                }
            }
        }
    }

    @Test
    void aShareBetweenReplacesAboutThatShareOfTheRulesChoices() {
        // A midfielder with the ball and a free teammate under pressure: the rules pass short,
        // every time. With P, a share P is drawn at random, of which 1/legal is a short pass too.
        long inputs = bit(Inputs.I_HAVE_BALL) | bit(Inputs.CAN_PASS) | bit(Inputs.OBSTRUCTION)
                | bit(Inputs.IN_MIDFIELD_THIRD) | bit(Inputs.I_AM_MIDFIELDER);
        Decision d = new Decision(new SplittableRandom(11));
        d.role = Role.MID;
        d.legalMask = Action.legalMask(true);
        d.inputs = inputs;
        assertEquals(Action.SHORT_PASS.id(), new RulePolicy().choose(d), "the rules' choice");
        int legal = Integer.bitCount(d.legalMask);
        for (double share : new double[] {0.2, 0.5, 0.8}) {
            Policy p = new RuleLevel(share).outfieldPolicy();
            int n = 40_000;
            int other = 0;
            for (int i = 0; i < n; i++) {
                if (p.choose(d) != Action.SHORT_PASS.id()) {
                    other++;
                }
            }
            double expected = share * (1 - 1.0 / legal);
            double sd = Math.sqrt(expected * (1 - expected) / n);
            assertEquals(expected, (double) other / n, 6 * sd, "share " + share);
        }
    }

    private static long bit(int input) {
        return 1L << (input - 1);
    }
}
