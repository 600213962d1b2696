package qsoccer.policy;

import static qsoccer.perception.Inputs.*;
import static qsoccer.action.Action.*;

import qsoccer.match.Role;

/**
 * The rule-based team (thesis 5.3: rules "constructed using domain experts, and the system is not
 * adaptable"): for each role an ordered rule table over the same 35 inputs a learner sees. A
 * final uniform-random legal action covers any situation no rule names.
 */
public final class RulePolicy implements Policy {
    private final RuleTable[] tables = new RuleTable[Role.values().length];

    public RulePolicy() {
        tables[Role.GK.ordinal()] = keeper();
        tables[Role.DEF.ordinal()] = defender();
        tables[Role.MID.ordinal()] = midfielder();
        tables[Role.ATT.ordinal()] = attacker();
    }

    /** The table of a role. */
    public RuleTable table(Role role) {
        return tables[role.ordinal()];
    }

    @Override
    public int choose(Decision d) {
        d.hasScores = false;
        RuleTable t = tables[d.role.ordinal()];
        int i = t.firstFiring(d.inputs, d.legalMask, d.rng);
        if (i >= 0) {
            return t.rule(i).action();
        }
        return RandomPolicy.pickUniform(d.legalMask, d.rng.nextInt(Integer.bitCount(d.legalMask)));
    }

    @Override
    public String name() {
        return "rule";
    }

    /** Seeing the ball nowhere and knowing nothing of it: none of these inputs is set. */
    private static final int[] BALL_UNKNOWN = {BALL_AROUND, BALL_IN_SENSOR_1, BALL_IN_SENSOR_2, BALL_IN_SENSOR_3,
        BALL_IN_DEFENSIVE_THIRD, BALL_IN_MIDFIELD_THIRD, BALL_IN_ATTACKING_THIRD};

    static RuleTable keeper() {
        return RuleTable.forRole("GK")
                .when(I_HAVE_BALL, CAN_PASS).unless(OBSTRUCTION).play("roll it out to a free teammate", SHORT_PASS)
                .when(I_HAVE_BALL).play("kick it long upfield", LONG_PASS)
                .when(CLOSE_TO_BALL, IN_OWN_PENALTY_AREA).unless(TEAM_HAS_BALL).play("claim the ball in my box", CHASE_BALL)
                .when(BALL_IN_DEFENSIVE_THIRD).play("narrow the shooting angle", BLOCKING_SHOOT)
                .unless(BALL_UNKNOWN).play("look for the ball", TURN_TO_BALL)
                .play("hold the goal", ZONE_DEFENSE)
                .build();
    }

    static RuleTable defender() {
        return RuleTable.forRole("DEF")
                .when(I_HAVE_BALL, IN_DEFENSIVE_THIRD, OBSTRUCTION).play("clear it under pressure", LONG_PASS)
                .when(I_HAVE_BALL, CAN_THROUGH_PASS).unless(OBSTRUCTION).sometimes(0.15)
                    .play("now and then, play the ball in behind", THROUGH_PASS)
                .when(I_HAVE_BALL, CAN_PASS, IN_DEFENSIVE_THIRD).sometimes(0.5).play("play it short out of the back", SHORT_PASS)
                .when(I_HAVE_BALL, IN_DEFENSIVE_THIRD).play("get it away long", LONG_PASS)
                .when(I_HAVE_BALL, CAN_PASS).play("build up: pass to a free teammate", SHORT_PASS)
                .when(I_HAVE_BALL, OBSTRUCTION).play("clear it long", LONG_PASS)
                .when(I_HAVE_BALL).play("carry it forward", DRIBBLE)
                .when(CLOSE_TO_BALL, OPPONENTS_HAVE_BALL).play("tackle the carrier", TACKLE)
                .when(BALL_AROUND, OPPONENTS_HAVE_BALL).play("press a carrier near me", DEFENSE_1)
                .when(BALL_AROUND).play("the nearest goes for the ball", CHASE_BALL)
                .when(OPPONENTS_HAVE_BALL, BALL_IN_DEFENSIVE_THIRD).play("mark my man goal-side", MAN_TO_MAN)
                .when(OPPONENTS_HAVE_BALL).play("hold the line", DEFENSE_2)
                .unless(BALL_UNKNOWN).play("look for the ball", TURN_TO_BALL)
                .when(TEAM_HAS_BALL).sometimes(0.2).play("the nearest goes for the ball", CHASE_BALL)
                .play("keep my zone", ZONE_DEFENSE)
                .build();
    }

    static RuleTable midfielder() {
        return RuleTable.forRole("MID")
                .when(I_HAVE_BALL, IN_OPPONENT_PENALTY_AREA).unless(OBSTRUCTION).sometimes(0.85)
                    .play("unchallenged in the box, take it closer", DRIBBLE)
                .when(I_HAVE_BALL, CAN_SHOOT, IN_OPPONENT_PENALTY_AREA, IN_CENTRE_AREA, CLEAR_FOR_SHOOT)
                    .play("shoot from the middle of the box when clear", NORMAL_SHOOT)
                .when(I_HAVE_BALL, CAN_SHOOT, IN_OPPONENT_LONG_SHOT_AREA, CLEAR_FOR_SHOOT).sometimes(0.03)
                    .play("now and then, shoot from distance", LONG_SHOOT)
                .when(I_HAVE_BALL, IN_CENTERING_AREA, TEAMMATE_IN_OPPONENT_AREA).play("cross it into the box", CENTERING)
                .when(I_HAVE_BALL, CAN_THROUGH_PASS, IN_ATTACKING_THIRD).play("slide a through ball", THROUGH_PASS)
                .when(I_HAVE_BALL, IN_DEFENSIVE_THIRD, OBSTRUCTION).play("clear it under pressure", LONG_PASS)
                .when(I_HAVE_BALL, IN_DEFENSIVE_THIRD, CAN_PASS).play("no risks in our third: pass it simply", SHORT_PASS)
                .when(I_HAVE_BALL, IN_DEFENSIVE_THIRD).play("no risks in our third: get it away", LONG_PASS)
                .when(I_HAVE_BALL, CAN_PASS, OBSTRUCTION).play("pass out of pressure", SHORT_PASS)
                .when(I_HAVE_BALL, CAN_THROUGH_PASS).sometimes(0.3).play("now and then, a ball in behind", THROUGH_PASS)
                .when(I_HAVE_BALL).unless(OBSTRUCTION).sometimes(0.6).play("drive forward into space", DRIBBLE)
                .when(I_HAVE_BALL, CAN_PASS).play("keep it moving", SHORT_PASS)
                .when(I_HAVE_BALL).unless(OBSTRUCTION).play("drive forward into space", DRIBBLE)
                .when(I_HAVE_BALL).play("switch the play long", LONG_PASS)
                .when(CLOSE_TO_BALL, OPPONENTS_HAVE_BALL).play("tackle the carrier", TACKLE)
                .when(BALL_AROUND, OPPONENTS_HAVE_BALL).play("press the ball", DEFENSE_1)
                .when(BALL_AROUND).play("the nearest goes for the ball", CHASE_BALL)
                .when(OPPONENTS_HAVE_BALL).sometimes(0.5).play("the nearest goes for the ball", CHASE_BALL)
                .when(OPPONENTS_HAVE_BALL).play("cover behind the press", DEFENSE_3)
                .unless(BALL_UNKNOWN).play("look for the ball", TURN_TO_BALL)
                .when(TEAM_HAS_BALL).sometimes(0.3).play("the nearest goes for the ball", CHASE_BALL)
                .when(TEAM_HAS_BALL).play("find space", FINDING_SPACE)
                .play("keep my zone", ZONE_DEFENSE)
                .build();
    }

    static RuleTable attacker() {
        return RuleTable.forRole("ATT")
                .when(I_HAVE_BALL, IN_OPPONENT_PENALTY_AREA).unless(OBSTRUCTION).sometimes(0.85)
                    .play("unchallenged in the box, take it closer", DRIBBLE)
                .when(I_HAVE_BALL, CAN_SHOOT, IN_OPPONENT_PENALTY_AREA, IN_CENTRE_AREA, CLEAR_FOR_SHOOT)
                    .play("shoot from the middle of the box when clear", NORMAL_SHOOT)
                .when(I_HAVE_BALL, CAN_SHOOT, IN_OPPONENT_PENALTY_AREA).sometimes(0.1).play("now and then, shoot through traffic", NORMAL_SHOOT)
                .when(I_HAVE_BALL, CAN_SHOOT, IN_OPPONENT_LONG_SHOT_AREA, CLEAR_FOR_SHOOT).sometimes(0.03)
                    .play("now and then, shoot from distance", LONG_SHOOT)
                .when(I_HAVE_BALL, IN_CENTERING_AREA, TEAMMATE_IN_OPPONENT_AREA).play("cross it into the box", CENTERING)
                .when(I_HAVE_BALL, IN_OPPONENT_PENALTY_AREA).play("turn toward goal", TURNING)
                .when(I_HAVE_BALL, OBSTRUCTION, CAN_PASS).play("lay it off under pressure", SHORT_PASS)
                .when(I_HAVE_BALL, IN_ATTACKING_THIRD).unless(OBSTRUCTION).play("take it into the box", DRIBBLE)
                .when(I_HAVE_BALL, CAN_THROUGH_PASS).play("play a teammate in", THROUGH_PASS)
                .when(I_HAVE_BALL).unless(OBSTRUCTION).sometimes(0.5).play("run at the defence", DRIBBLE)
                .when(I_HAVE_BALL, CAN_PASS).play("lay it off and go", SHORT_PASS)
                .when(I_HAVE_BALL).play("beat the man", DRIBBLE)
                .when(CLOSE_TO_BALL, OPPONENTS_HAVE_BALL).play("tackle the carrier", TACKLE)
                .when(BALL_AROUND, OPPONENTS_HAVE_BALL).play("press from the front", DEFENSE_1)
                .when(BALL_AROUND).play("the nearest goes for the ball", CHASE_BALL)
                .unless(BALL_UNKNOWN).play("look for the ball", TURN_TO_BALL)
                .when(TEAM_HAS_BALL).sometimes(0.3).play("the nearest goes for the ball", CHASE_BALL)
                .when(TEAM_HAS_BALL).play("run behind the line", ATTACK_1)
                .when(OPPONENTS_HAVE_BALL).sometimes(0.3).play("the nearest goes for the ball", CHASE_BALL)
                .play("keep my zone", ZONE_DEFENSE)
                .build();
    }
}
