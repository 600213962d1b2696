package qsoccer.policy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static qsoccer.perception.Inputs.*;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Role;

/** The rule team's expert rules, each on a constructed set of inputs. */
class RulePolicyTest {
    private final RulePolicy rule = new RulePolicy();

    private int choose(Role role, int... inputs) {
        return chooseWith(1, role, inputs);
    }

    private int chooseWith(long seed, Role role, int... inputs) {
        Decision d = new Decision(new SplittableRandom(seed));
        long bits = 0;
        for (int n : inputs) {
            bits = set(bits, n);
        }
        bits = set(bits, I_AM_GOALKEEPER + role.ordinal());
        d.inputs = bits;
        d.role = role;
        d.legalMask = Action.legalMask(get(bits, I_HAVE_BALL));
        int a = rule.choose(d);
        assertTrue(Action.inMask(d.legalMask, a), "legal");
        return a;
    }

    @Test
    void attackerInRangeAndClearShoots() {
        // A defender closing in: shoot now.
        assertEquals(Action.NORMAL_SHOOT.id(), choose(Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, CLOSE_TO_BALL, OBSTRUCTION,
                IN_OPPONENT_PENALTY_AREA, IN_CENTRE_AREA, IN_ATTACKING_THIRD, CAN_SHOOT, IN_SHOOTING_RANGE,
                CLEAR_FOR_SHOOT));
        // Unchallenged he often takes it a step closer first, and otherwise shoots.
        int shots = 0;
        int closer = 0;
        for (int seed = 0; seed < 400; seed++) {
            int a = chooseWith(seed, Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, IN_OPPONENT_PENALTY_AREA, IN_CENTRE_AREA,
                    IN_ATTACKING_THIRD, CAN_SHOOT, IN_SHOOTING_RANGE, CLEAR_FOR_SHOOT);
            shots += a == Action.NORMAL_SHOOT.id() ? 1 : 0;
            closer += a == Action.DRIBBLE.id() ? 1 : 0;
        }
        assertEquals(400, shots + closer);
        assertTrue(shots > 25 && shots < 100, "shots " + shots + " of 400");
        // Wide in the box, at a poor angle, he shoots only now and then.
        int wide = 0;
        for (int seed = 0; seed < 400; seed++) {
            if (chooseWith(seed, Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION, IN_OPPONENT_PENALTY_AREA,
                    IN_ATTACKING_THIRD, CAN_SHOOT, IN_SHOOTING_RANGE, CLEAR_FOR_SHOOT) == Action.NORMAL_SHOOT.id()) {
                wide++;
            }
        }
        assertTrue(wide < 80, "wide shots " + wide + " of 400");
        // Facing away from goal in the box, a defender on him, he turns to it first.
        assertEquals(Action.TURNING.id(), choose(Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_OPPONENT_PENALTY_AREA, IN_ATTACKING_THIRD, IN_SHOOTING_RANGE, CLEAR_FOR_SHOOT));
    }

    @Test
    void defenderPressesACarrierNearHimAndTacklesWhenClose() {
        assertEquals(Action.DEFENSE_1.id(), choose(Role.DEF, OPPONENTS_HAVE_BALL, BALL_AROUND, IN_DEFENSIVE_THIRD,
                BALL_IN_DEFENSIVE_THIRD, BALL_IN_SENSOR_2));
        assertEquals(Action.TACKLE.id(), choose(Role.DEF, OPPONENTS_HAVE_BALL, CLOSE_TO_BALL, BALL_AROUND,
                IN_DEFENSIVE_THIRD, BALL_IN_DEFENSIVE_THIRD, BALL_IN_SENSOR_2));
        // Far from the ball: mark goal-side in his third, hold the line elsewhere.
        assertEquals(Action.MAN_TO_MAN.id(), choose(Role.DEF, OPPONENTS_HAVE_BALL, IN_DEFENSIVE_THIRD,
                BALL_IN_DEFENSIVE_THIRD, BALL_IN_SENSOR_2));
        assertEquals(Action.DEFENSE_2.id(), choose(Role.DEF, OPPONENTS_HAVE_BALL, IN_DEFENSIVE_THIRD,
                BALL_IN_MIDFIELD_THIRD, BALL_IN_SENSOR_2));
    }

    @Test
    void defenderClearsUnderPressureInHisBox() {
        assertEquals(Action.LONG_PASS.id(), choose(Role.DEF, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_OWN_PENALTY_AREA, IN_DEFENSIVE_THIRD, CAN_PASS));
    }

    @Test
    void defenderUnderPressureInHisThirdClearsAndWithoutAPassGetsItAway() {
        assertEquals(Action.LONG_PASS.id(), choose(Role.DEF, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_DEFENSIVE_THIRD, CAN_PASS));
        assertEquals(Action.LONG_PASS.id(), choose(Role.DEF, TEAM_HAS_BALL, I_HAVE_BALL, IN_DEFENSIVE_THIRD));
        // In midfield with a free teammate he builds up short.
        assertEquals(Action.SHORT_PASS.id(), choose(Role.DEF, TEAM_HAS_BALL, I_HAVE_BALL, IN_MIDFIELD_THIRD,
                CAN_PASS));
        assertEquals(Action.LONG_PASS.id(), choose(Role.MID, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_DEFENSIVE_THIRD, CAN_PASS));
    }

    @Test
    void attackerDribblesAtTheBoxOnlyInTheAttackingThird() {
        assertEquals(Action.DRIBBLE.id(), choose(Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, IN_ATTACKING_THIRD,
                CAN_PASS));
        // Receiving in midfield he mixes runs with lay-offs.
        int passes = 0;
        for (int seed = 0; seed < 400; seed++) {
            if (chooseWith(seed, Role.ATT, TEAM_HAS_BALL, I_HAVE_BALL, IN_MIDFIELD_THIRD, CAN_PASS)
                    == Action.SHORT_PASS.id()) {
                passes++;
            }
        }
        assertTrue(passes > 120 && passes < 280, "lay-offs from midfield: " + passes + " of 400");
    }

    @Test
    void keeperNarrowsTheAngleAndDistributes() {
        assertEquals(Action.BLOCKING_SHOOT.id(), choose(Role.GK, OPPONENTS_HAVE_BALL, IN_OWN_PENALTY_AREA,
                IN_DEFENSIVE_THIRD, BALL_IN_DEFENSIVE_THIRD, BALL_IN_SENSOR_2));
        assertEquals(Action.SHORT_PASS.id(), choose(Role.GK, TEAM_HAS_BALL, I_HAVE_BALL, IN_OWN_PENALTY_AREA,
                IN_DEFENSIVE_THIRD, CAN_PASS));
        assertEquals(Action.LONG_PASS.id(), choose(Role.GK, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_OWN_PENALTY_AREA, IN_DEFENSIVE_THIRD, CAN_PASS));
    }

    @Test
    void midfielderPlaysForwardWhenALaneIsFree() {
        assertEquals(Action.THROUGH_PASS.id(), choose(Role.MID, TEAM_HAS_BALL, I_HAVE_BALL, IN_ATTACKING_THIRD,
                CAN_PASS, CAN_THROUGH_PASS));
        // In midfield the ball in behind is only an occasional choice: over many decisions it
        // comes up now and then, and the short pass or the run is the rule.
        int through = 0;
        for (int seed = 0; seed < 400; seed++) {
            if (chooseWith(seed, Role.MID, TEAM_HAS_BALL, I_HAVE_BALL, IN_MIDFIELD_THIRD, CAN_PASS,
                    CAN_THROUGH_PASS) == Action.THROUGH_PASS.id()) {
                through++;
            }
        }
        assertTrue(through > 60 && through < 200, "through balls from midfield: " + through + " of 400");
        assertEquals(Action.SHORT_PASS.id(), choose(Role.MID, TEAM_HAS_BALL, I_HAVE_BALL, OBSTRUCTION,
                IN_MIDFIELD_THIRD, CAN_PASS));
    }

    @Test
    void withoutKnowingWhereTheBallIsAPlayerLooksForIt() {
        // No possession call yet and the ball neither seen nor remembered.
        for (Role r : Role.values()) {
            assertEquals(Action.TURN_TO_BALL.id(), choose(r, IN_MIDFIELD_THIRD), r.toString());
        }
        // A defender who knows the opponents have it holds his line meanwhile.
        assertEquals(Action.DEFENSE_2.id(), choose(Role.DEF, OPPONENTS_HAVE_BALL, IN_DEFENSIVE_THIRD));
    }

    @Test
    void everyTableIsLegalOnEveryInputPattern() {
        SplittableRandom r = new SplittableRandom(3);
        for (Role role : Role.values()) {
            for (int i = 0; i < 20_000; i++) {
                Decision d = new Decision(new SplittableRandom(i));
                long bits = r.nextLong() & ((1L << 35) - 1);
                d.inputs = bits;
                d.role = role;
                d.legalMask = Action.legalMask(get(bits, I_HAVE_BALL));
                assertTrue(Action.inMask(d.legalMask, rule.choose(d)));
            }
        }
    }
}
