package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static qsoccer.perception.Inputs.*;
import static qsoccer.perception.Scene.*;

import java.util.SplittableRandom;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.match.Side;

/** Each of the 35 inputs of SPEC "The 35-input encoder": set in one situation, cleared in a minimally different one. */
class EncoderTest {

    // ---- helpers ---------------------------------------------------------------------------------

    private static void on(Scene s, int n) {
        long b = s.encode();
        assertTrue(Inputs.get(b, n), () -> "input " + n + " (" + Inputs.name(n) + ") should be 1; inputs "
                + Inputs.toString(b));
    }

    private static void off(Scene s, int n) {
        long b = s.encode();
        assertFalse(Inputs.get(b, n), () -> "input " + n + " (" + Inputs.name(n) + ") should be 0; inputs "
                + Inputs.toString(b));
    }

    /** A scene of one player placed at (x, y) facing headingDeg, with an empty memory. */
    private static Scene at(int self, double x, double y, double headingDeg) {
        return new Scene(self).place(x, y, headingDeg);
    }

    /** Number of inputs from..to (inclusive) that are 1. */
    private static int count(long bits, int from, int to) {
        int c = 0;
        for (int n = from; n <= to; n++) {
            if (Inputs.get(bits, n)) {
                c++;
            }
        }
        return c;
    }

    /** World point at distance d and bearing (heading + relDeg) from the scene's deciding player. */
    private static double[] polar(Scene s, double d, double relDeg) {
        Player me = s.me();
        double a = me.heading + Angles.rad(relDeg);
        return new double[] {me.x + d * Math.cos(a), me.y + d * Math.sin(a)};
    }

    // ---- 1, 2: possession (the referee's call) -----------------------------------------------------

    @Test
    @DisplayName("input 1: own team has ball")
    void in01_ownTeamHasBall() {
        Scene s = at(HOME_MID, 0, -20, 0);
        s.match.setLastControl(Side.HOME);
        on(s, TEAM_HAS_BALL);
        s.match.setLastControl(Side.AWAY);
        off(s, TEAM_HAS_BALL);
        // Own frame: the same call reads "own team" for the away player only when it is his side.
        Scene a = at(AWAY_MID, 0, 20, 180);
        a.match.setLastControl(Side.AWAY);
        on(a, TEAM_HAS_BALL);
        a.match.setLastControl(Side.HOME);
        off(a, TEAM_HAS_BALL);
    }

    @Test
    @DisplayName("input 2: opponents have ball")
    void in02_opponentsHaveBall() {
        Scene s = at(HOME_MID, 0, -20, 0);
        s.match.setLastControl(Side.AWAY);
        on(s, OPPONENTS_HAVE_BALL);
        s.match.setLastControl(Side.HOME);
        off(s, OPPONENTS_HAVE_BALL);
        Scene a = at(AWAY_MID, 0, 20, 180);
        a.match.setLastControl(Side.HOME);
        on(a, OPPONENTS_HAVE_BALL);
        a.match.setLastControl(Side.AWAY);
        off(a, OPPONENTS_HAVE_BALL);
    }

    @Test
    @DisplayName("inputs 1 and 2: both 0 before the first touch after kick-off, exactly one after it")
    void in01in02_bothZeroOnlyBeforeFirstTouch() {
        Match m = Scene.newMatch(7);
        Memory mem = new Memory();
        assertEquals(null, m.lastControl(), "fresh match: nobody has touched the ball");
        for (int i = 0; i < Match.PLAYERS; i++) {
            long b = Encoder.encode(m, i, mem);
            assertFalse(Inputs.get(b, TEAM_HAS_BALL), "player " + i + " input 1 before the first touch");
            assertFalse(Inputs.get(b, OPPONENTS_HAVE_BALL), "player " + i + " input 2 before the first touch");
        }
        // Let the kicker (standing 0.6 m from the ball) take it.
        for (int k = 0; k < 200 && m.lastControl() == null; k++) {
            m.step();
        }
        Side last = m.lastControl();
        assertTrue(last != null, "someone touched the ball within 10 s of the kick-off");
        for (int i = 0; i < Match.PLAYERS; i++) {
            long b = Encoder.encode(m, i, mem);
            boolean mine = m.player(i).side == last;
            assertEquals(mine, Inputs.get(b, TEAM_HAS_BALL), "player " + i + " input 1");
            assertEquals(!mine, Inputs.get(b, OPPONENTS_HAVE_BALL), "player " + i + " input 2");
        }
    }

    // ---- 3-5: the ball near him ----------------------------------------------------------------------

    @Test
    @DisplayName("input 3: I have ball")
    void in03_iHaveBall() {
        Scene s = at(HOME_MID, 10, -20, 0);
        s.match.giveBall(HOME_MID);
        on(s, I_HAVE_BALL);
        s.match.giveBall(HOME_MID2); // a teammate has it: the team does, he does not
        off(s, I_HAVE_BALL);
        on(s, TEAM_HAS_BALL);
    }

    @Test
    @DisplayName("input 4: close to ball (within 2 m)")
    void in04_closeToBall() {
        Scene s = at(HOME_MID, 10, -20, 0).sees(Memory.BALL, 11.8, -20);
        on(s, CLOSE_TO_BALL);
        s = at(HOME_MID, 10, -20, 0).sees(Memory.BALL, 12.3, -20);
        off(s, CLOSE_TO_BALL);
        // Behind him counts just as well: distance, not direction.
        on(at(HOME_MID, 10, -20, 0).sees(Memory.BALL, 8.5, -20), CLOSE_TO_BALL);
        // The ball at his own feet is close, with nothing in memory.
        Scene f = at(HOME_MID, 10, -20, 0);
        f.match.giveBall(HOME_MID);
        on(f, CLOSE_TO_BALL);
    }

    @Test
    @DisplayName("input 5: ball around (within 10 m)")
    void in05_ballAround() {
        Scene s = at(HOME_MID, 10, -20, 0).sees(Memory.BALL, 19.5, -20);
        on(s, BALL_AROUND);
        off(s, CLOSE_TO_BALL);
        off(at(HOME_MID, 10, -20, 0).sees(Memory.BALL, 20.5, -20), BALL_AROUND);
    }

    // ---- 6: obstruction -----------------------------------------------------------------------------

    @Test
    @DisplayName("input 6: obstruction (opponent within 5 m and +-30 deg of heading)")
    void in06_obstruction() {
        Scene s = at(HOME_MID, 10, -20, 90);
        double[] p = polar(s, 4, 0);
        on(s.sees(AWAY_DEF, p[0], p[1]), OBSTRUCTION);
        // Angle: 25 deg off the heading obstructs, 40 deg does not.
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 4, 25);
        on(s.sees(AWAY_DEF, p[0], p[1]), OBSTRUCTION);
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 4, 40);
        off(s.sees(AWAY_DEF, p[0], p[1]), OBSTRUCTION);
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 4, -40);
        off(s.sees(AWAY_DEF, p[0], p[1]), OBSTRUCTION);
        // Distance: 6 m straight ahead does not.
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 6, 0);
        off(s.sees(AWAY_DEF, p[0], p[1]), OBSTRUCTION);
        // A teammate in the same spot is no obstruction.
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 4, 0);
        off(s.sees(HOME_MID2, p[0], p[1]), OBSTRUCTION);
        // Remembered (1 s ago, not in view now) still counts.
        s = at(HOME_MID, 10, -20, 90);
        p = polar(s, 4, 0);
        on(s.remembers(AWAY_DEF, p[0], p[1], 1.0), OBSTRUCTION);
        // The same for an away player facing -x.
        s = at(AWAY_MID, -10, 20, 180);
        on(s.sees(HOME_DEF, -14, 20), OBSTRUCTION);
        s = at(AWAY_MID, -10, 20, 180);
        off(s.sees(HOME_DEF, -6, 20), OBSTRUCTION); // behind him
    }

    // ---- 7-12: view sectors, by real sensing ------------------------------------------------------------

    /** Ball placed at 10 m and relDeg from the heading (30 deg) of a home midfielder; he perceives. */
    private static Scene ballAt(double relDeg) {
        Scene s = at(HOME_MID, 0, -10, 30).parkOthers();
        double[] p = polar(s, 10, relDeg);
        s.match.placeBall(p[0], p[1], s.match.ballParameters().radius(), 0, 0, 0);
        return s.perceive(new SplittableRandom(3));
    }

    @Test
    @DisplayName("input 7: ball in sensor 1 (left)")
    void in07_ballInSensor1() {
        Scene s = ballAt(40);
        on(s, BALL_IN_SENSOR_1);
        off(s, BALL_IN_SENSOR_2);
        off(s, BALL_IN_SENSOR_3);
        s = ballAt(100); // out of the cone on the left, beyond the around-sense
        off(s, BALL_IN_SENSOR_1);
    }

    @Test
    @DisplayName("input 8: ball in sensor 2 (centre)")
    void in08_ballInSensor2() {
        Scene s = ballAt(5);
        on(s, BALL_IN_SENSOR_2);
        off(s, BALL_IN_SENSOR_1);
        off(s, BALL_IN_SENSOR_3);
        s = ballAt(180);
        off(s, BALL_IN_SENSOR_2);
    }

    @Test
    @DisplayName("input 9: ball in sensor 3 (right)")
    void in09_ballInSensor3() {
        Scene s = ballAt(-40);
        on(s, BALL_IN_SENSOR_3);
        off(s, BALL_IN_SENSOR_1);
        off(s, BALL_IN_SENSOR_2);
        s = ballAt(-100);
        off(s, BALL_IN_SENSOR_3);
    }

    @Test
    @DisplayName("inputs 7-9: a ball only remembered, not seen now, is in no sensor")
    void in07to09_rememberedBallIsInNoSensor() {
        Scene s = at(HOME_MID, 0, -10, 0);
        s.remembers(Memory.BALL, 5, -10, 0.5); // straight ahead, but from memory
        long b = s.encode();
        assertEquals(0, count(b, BALL_IN_SENSOR_1, BALL_IN_SENSOR_3), Inputs.toString(b));
        assertTrue(Inputs.get(b, BALL_AROUND), "remembered ball still counts for distance");
    }

    /**
     * SPEC "The 35-input encoder", input 8 "ball seen in the centre sector", and "Perception": the
     * three view sensors cover the cone in front of the player. A player carrying the ball has it
     * 0.58 m straight ahead of him, inside the centre sector, so input 8 must be 1 (the sensors
     * record the ball at his own feet in the centre sector, not as merely around him).
     */
    @Test
    @DisplayName("input 8 (SPEC): the ball carried at his feet, straight ahead, is in sensor 2")
    void in08_ballAtOwnFeetIsInSensor2_spec() {
        Scene s = at(HOME_ATT, 10, -20, 0).parkOthers();
        s.match.giveBall(HOME_ATT);
        double rel = Angles.deg(Angles.diff(Math.atan2(s.match.ball().y - s.me().y,
                s.match.ball().x - s.me().x), s.me().heading));
        assertTrue(Math.abs(rel) < 1, "precondition: the carried ball is straight ahead, bearing " + rel);
        s.perceive(new SplittableRandom(5));
        on(s, BALL_IN_SENSOR_2);
    }

    /** An opponent (or, with mate = true, a teammate instead) at 10 m and relDeg from the heading. */
    private static Scene someoneAt(double relDeg, boolean mate) {
        int who = mate ? HOME_MID2 : AWAY_DEF;
        Scene s = at(HOME_MID, 0, -10, 30).parkOthers(who);
        double[] p = polar(s, 10, relDeg);
        s.put(who, p[0], p[1], 0);
        return s.perceive(new SplittableRandom(4));
    }

    @Test
    @DisplayName("input 10: opponent in sensor 1 (left)")
    void in10_opponentInSensor1() {
        Scene s = someoneAt(40, false);
        on(s, OPPONENT_IN_SENSOR_1);
        off(s, OPPONENT_IN_SENSOR_2);
        off(s, OPPONENT_IN_SENSOR_3);
        off(someoneAt(40, true), OPPONENT_IN_SENSOR_1); // a teammate there instead
        off(someoneAt(100, false), OPPONENT_IN_SENSOR_1); // outside the cone
    }

    @Test
    @DisplayName("input 11: opponent in sensor 2 (centre)")
    void in11_opponentInSensor2() {
        Scene s = someoneAt(-10, false);
        on(s, OPPONENT_IN_SENSOR_2);
        off(s, OPPONENT_IN_SENSOR_1);
        off(s, OPPONENT_IN_SENSOR_3);
        off(someoneAt(-10, true), OPPONENT_IN_SENSOR_2);
        off(someoneAt(180, false), OPPONENT_IN_SENSOR_2);
    }

    @Test
    @DisplayName("input 12: opponent in sensor 3 (right)")
    void in12_opponentInSensor3() {
        Scene s = someoneAt(-50, false);
        on(s, OPPONENT_IN_SENSOR_3);
        off(s, OPPONENT_IN_SENSOR_1);
        off(s, OPPONENT_IN_SENSOR_2);
        off(someoneAt(-50, true), OPPONENT_IN_SENSOR_3);
        off(someoneAt(-70, false), OPPONENT_IN_SENSOR_3);
    }

    // ---- 13-19: field areas in the own frame ---------------------------------------------------------

    @Test
    @DisplayName("input 13: in own penalty area")
    void in13_inOwnPenaltyArea() {
        on(at(HOME_MID, -45, 10, 0), IN_OWN_PENALTY_AREA);
        off(at(HOME_MID, -37, 10, 0), IN_OWN_PENALTY_AREA); // 18 m from the line
        off(at(HOME_MID, -45, 21, 0), IN_OWN_PENALTY_AREA); // wider than 20.16
        on(at(HOME_MID, -54, -20, 0), IN_OWN_PENALTY_AREA);
        // Own frame: the same world spot is the away player's opponent area, and vice versa.
        off(at(AWAY_MID, -45, 10, 0), IN_OWN_PENALTY_AREA);
        on(at(AWAY_MID, 45, 10, 0), IN_OWN_PENALTY_AREA);
    }

    @Test
    @DisplayName("input 14: in opponent penalty area")
    void in14_inOpponentPenaltyArea() {
        on(at(HOME_MID, 45, 10, 0), IN_OPPONENT_PENALTY_AREA);
        off(at(HOME_MID, 37, 10, 0), IN_OPPONENT_PENALTY_AREA);
        off(at(HOME_MID, 45, -21, 0), IN_OPPONENT_PENALTY_AREA);
        off(at(HOME_MID, -45, 10, 0), IN_OPPONENT_PENALTY_AREA);
        on(at(AWAY_MID, -45, 10, 0), IN_OPPONENT_PENALTY_AREA);
        off(at(AWAY_MID, 45, 10, 0), IN_OPPONENT_PENALTY_AREA);
    }

    @Test
    @DisplayName("inputs 13/14: one world spot is own area for one side and opponent area for the other")
    void in13in14_ownFrame() {
        long home = at(HOME_DEF, -45, 5, 0).encode();
        long away = at(AWAY_ATT, -45, 5, 180).encode();
        assertTrue(Inputs.get(home, IN_OWN_PENALTY_AREA) && !Inputs.get(home, IN_OPPONENT_PENALTY_AREA));
        assertTrue(Inputs.get(away, IN_OPPONENT_PENALTY_AREA) && !Inputs.get(away, IN_OWN_PENALTY_AREA));
    }

    @Test
    @DisplayName("input 15: in own long-shot area (16.5-30 m from own goal line)")
    void in15_inOwnLongShotArea() {
        on(at(HOME_MID, -30, 0, 0), IN_OWN_LONG_SHOT_AREA); // 25 m
        off(at(HOME_MID, -20, 0, 0), IN_OWN_LONG_SHOT_AREA); // 35 m
        off(at(HOME_MID, -40, 0, 0), IN_OWN_LONG_SHOT_AREA); // 15 m: penalty area
        off(at(HOME_MID, -30, 21, 0), IN_OWN_LONG_SHOT_AREA); // too wide
        off(at(HOME_MID, 30, 0, 0), IN_OWN_LONG_SHOT_AREA);
        on(at(AWAY_MID, 30, 0, 0), IN_OWN_LONG_SHOT_AREA);
        off(at(AWAY_MID, -30, 0, 0), IN_OWN_LONG_SHOT_AREA);
    }

    @Test
    @DisplayName("input 16: in opponent long-shot area")
    void in16_inOpponentLongShotArea() {
        on(at(HOME_MID, 30, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
        off(at(HOME_MID, 20, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
        off(at(HOME_MID, 40, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
        off(at(HOME_MID, -30, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
        on(at(AWAY_MID, -30, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
        off(at(AWAY_MID, 30, -5, 0), IN_OPPONENT_LONG_SHOT_AREA);
    }

    @Test
    @DisplayName("input 17: in a wing area (|y| > 20.16)")
    void in17_inWing() {
        on(at(HOME_MID, 0, 25, 0), IN_WING);
        on(at(HOME_MID, 0, -25, 0), IN_WING);
        off(at(HOME_MID, 0, 15, 0), IN_WING);
        off(at(HOME_MID, 0, 20, 0), IN_WING);
        on(at(AWAY_MID, 0, 25, 0), IN_WING);
        off(at(AWAY_MID, 0, -15, 0), IN_WING);
    }

    @Test
    @DisplayName("input 18: in the centering area (wing with x' > 30)")
    void in18_inCenteringArea() {
        on(at(HOME_MID, 40, 25, 0), IN_CENTERING_AREA);
        on(at(HOME_MID, 40, -25, 0), IN_CENTERING_AREA);
        off(at(HOME_MID, 25, 25, 0), IN_CENTERING_AREA); // wing, not far enough
        off(at(HOME_MID, 40, 15, 0), IN_CENTERING_AREA); // far enough, not a wing
        off(at(HOME_MID, -40, 25, 0), IN_CENTERING_AREA); // own end
        on(at(AWAY_MID, -40, 25, 0), IN_CENTERING_AREA);
        off(at(AWAY_MID, 40, 25, 0), IN_CENTERING_AREA);
    }

    @Test
    @DisplayName("input 19: in the centre area (|y| <= 12.5)")
    void in19_inCentreArea() {
        on(at(HOME_MID, 0, 10, 0), IN_CENTRE_AREA);
        on(at(HOME_MID, 30, -12, 0), IN_CENTRE_AREA);
        off(at(HOME_MID, 0, 15, 0), IN_CENTRE_AREA);
        off(at(HOME_MID, 0, -13, 0), IN_CENTRE_AREA);
        on(at(AWAY_MID, 0, 10, 0), IN_CENTRE_AREA);
        off(at(AWAY_MID, 0, 14, 0), IN_CENTRE_AREA);
    }

    // ---- 20-22: his third --------------------------------------------------------------------------------

    @Test
    @DisplayName("input 20: in defensive third (x' < -18.33)")
    void in20_inDefensiveThird() {
        on(at(HOME_MID, -19, 0, 0), IN_DEFENSIVE_THIRD);
        off(at(HOME_MID, -18, 0, 0), IN_DEFENSIVE_THIRD);
        on(at(AWAY_MID, 19, 0, 0), IN_DEFENSIVE_THIRD);
        off(at(AWAY_MID, -19, 0, 0), IN_DEFENSIVE_THIRD);
    }

    @Test
    @DisplayName("input 21: in midfield third")
    void in21_inMidfieldThird() {
        on(at(HOME_MID, 0, 0, 0), IN_MIDFIELD_THIRD);
        on(at(HOME_MID, 18, 0, 0), IN_MIDFIELD_THIRD);
        off(at(HOME_MID, 19, 0, 0), IN_MIDFIELD_THIRD);
        off(at(HOME_MID, -19, 0, 0), IN_MIDFIELD_THIRD);
        on(at(AWAY_MID, -18, 0, 0), IN_MIDFIELD_THIRD);
    }

    @Test
    @DisplayName("input 22: in attacking third (x' > 18.33)")
    void in22_inAttackingThird() {
        on(at(HOME_MID, 19, 0, 0), IN_ATTACKING_THIRD);
        off(at(HOME_MID, 18, 0, 0), IN_ATTACKING_THIRD);
        on(at(AWAY_MID, -19, 0, 0), IN_ATTACKING_THIRD);
        off(at(AWAY_MID, 19, 0, 0), IN_ATTACKING_THIRD);
    }

    @Test
    @DisplayName("inputs 20-22: exactly one is 1, anywhere, for either side")
    void in20to22_exactlyOne() {
        for (int who : new int[] {HOME_MID, AWAY_MID}) {
            Scene s = new Scene(who);
            for (double x = -56; x <= 56; x += 0.25) {
                for (double y = -37; y <= 37; y += 18.5) {
                    s.place(x, y, 0);
                    long b = s.encode();
                    assertEquals(1, count(b, IN_DEFENSIVE_THIRD, IN_ATTACKING_THIRD),
                            "player " + who + " at (" + x + ", " + y + "): " + Inputs.toString(b));
                    int expected = s.me().ownX() < -18.33 ? IN_DEFENSIVE_THIRD
                            : s.me().ownX() > 18.34 ? IN_ATTACKING_THIRD : IN_MIDFIELD_THIRD;
                    assertTrue(Inputs.get(b, expected), "player " + who + " at x " + x);
                }
            }
        }
    }

    // ---- 23-25: the ball's third ----------------------------------------------------------------------

    @Test
    @DisplayName("input 23: ball in defensive third")
    void in23_ballInDefensiveThird() {
        on(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, -30, 0), BALL_IN_DEFENSIVE_THIRD);
        off(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, -10, 0), BALL_IN_DEFENSIVE_THIRD);
        off(at(HOME_MID, 0, -20, 0).remembers(Memory.BALL, -30, 0, 3.1), BALL_IN_DEFENSIVE_THIRD);
        on(at(AWAY_MID, 0, 20, 180).sees(Memory.BALL, 30, 0), BALL_IN_DEFENSIVE_THIRD);
        off(at(AWAY_MID, 0, 20, 180).sees(Memory.BALL, -30, 0), BALL_IN_DEFENSIVE_THIRD);
    }

    @Test
    @DisplayName("input 24: ball in midfield third")
    void in24_ballInMidfieldThird() {
        on(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, 10, 0), BALL_IN_MIDFIELD_THIRD);
        off(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, 25, 0), BALL_IN_MIDFIELD_THIRD);
        off(at(HOME_MID, 0, -20, 0).remembers(Memory.BALL, 10, 0, 3.1), BALL_IN_MIDFIELD_THIRD);
        on(at(AWAY_MID, 0, 20, 180).sees(Memory.BALL, -10, 0), BALL_IN_MIDFIELD_THIRD);
    }

    @Test
    @DisplayName("input 25: ball in attacking third")
    void in25_ballInAttackingThird() {
        on(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, 30, 0), BALL_IN_ATTACKING_THIRD);
        off(at(HOME_MID, 0, -20, 0).sees(Memory.BALL, 15, 0), BALL_IN_ATTACKING_THIRD);
        off(at(HOME_MID, 0, -20, 0).remembers(Memory.BALL, 30, 0, 3.1), BALL_IN_ATTACKING_THIRD);
        on(at(AWAY_MID, 0, 20, 180).sees(Memory.BALL, -30, 0), BALL_IN_ATTACKING_THIRD);
        off(at(AWAY_MID, 0, 20, 180).sees(Memory.BALL, 30, 0), BALL_IN_ATTACKING_THIRD);
    }

    @Test
    @DisplayName("inputs 23-25: at most one; none when the ball is unknown or remembered 3 s and more")
    void in23to25_atMostOne() {
        Scene s = at(HOME_MID, 0, -20, 0);
        assertEquals(0, count(s.encode(), BALL_IN_DEFENSIVE_THIRD, BALL_IN_ATTACKING_THIRD), "never seen");
        for (double x = -55; x <= 55; x += 0.5) {
            s.sees(Memory.BALL, x, 3);
            long b = s.encode();
            assertEquals(1, count(b, BALL_IN_DEFENSIVE_THIRD, BALL_IN_ATTACKING_THIRD), "ball at x " + x);
            s.remembers(Memory.BALL, x, 3, 2.9);
            assertEquals(1, count(s.encode(), BALL_IN_DEFENSIVE_THIRD, BALL_IN_ATTACKING_THIRD),
                    "ball at x " + x + " 2.9 s ago");
            s.remembers(Memory.BALL, x, 3, 3.1);
            assertEquals(0, count(s.encode(), BALL_IN_DEFENSIVE_THIRD, BALL_IN_ATTACKING_THIRD),
                    "ball at x " + x + " 3.1 s ago");
        }
        // The ball at his own feet is known without memory: the third he stands in.
        Scene f = at(HOME_MID, 30, -20, 0);
        f.match.giveBall(HOME_MID);
        long b = f.encode();
        assertEquals(1, count(b, BALL_IN_DEFENSIVE_THIRD, BALL_IN_ATTACKING_THIRD));
        assertTrue(Inputs.get(b, BALL_IN_ATTACKING_THIRD));
    }

    // ---- 26, 27: passing ------------------------------------------------------------------------------

    @Test
    @DisplayName("input 26: can pass (a known teammate, no opponent within 2 m of the lane)")
    void in26_canPass() {
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -20), CAN_PASS);
        // An opponent 1 m off the lane blocks it; 3 m off does not.
        off(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -20).sees(AWAY_DEF, 7.5, -19), CAN_PASS);
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -20).sees(AWAY_DEF, 7.5, -17), CAN_PASS);
        // A teammate there blocks nothing.
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -20).sees(HOME_MID2, 7.5, -19), CAN_PASS);
        // A teammate remembered too long ago is not known.
        off(at(HOME_MID, 0, -20, 0).remembers(HOME_ATT, 15, -20, 3.1), CAN_PASS);
        on(at(HOME_MID, 0, -20, 0).remembers(HOME_ATT, 15, -20, 2.9), CAN_PASS);
        // He is not his own receiver.
        Scene self = at(HOME_MID, 0, -20, 0);
        off(self.sees(HOME_MID, 0, -20), CAN_PASS);
        // Away side, same geometry mirrored.
        on(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, -15, 20), CAN_PASS);
        off(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, -15, 20).sees(HOME_DEF, -7.5, 19), CAN_PASS);
    }

    @Test
    @DisplayName("input 27: through pass (free teammate >= 5 m nearer goal, no opponent 8 m in front of him)")
    void in27_throughPass() {
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -15), CAN_THROUGH_PASS);
        // An opponent 5 m in front of the receiver (lane still free): no through pass, still a pass.
        Scene s = at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -15).sees(AWAY_DEF, 20, -15);
        off(s, CAN_THROUGH_PASS);
        on(s, CAN_PASS);
        // The same opponent behind the receiver (and clear of the lane) leaves the space in front.
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -15).sees(AWAY_DEF, 10, -12), CAN_THROUGH_PASS);
        // Beyond 8 m in front is not in his space.
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -15).sees(AWAY_DEF, 24, -15), CAN_THROUGH_PASS);
        // The receiver 7.4 m nearer the goal qualifies; 2.8 m nearer does not.
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 8, -20), CAN_THROUGH_PASS);
        s = at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 3, -20);
        off(s, CAN_THROUGH_PASS);
        on(s, CAN_PASS);
        // A blocked lane is no pass at all.
        s = at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 15, -15).sees(AWAY_DEF, 7.5, -17.5);
        off(s, CAN_THROUGH_PASS);
        off(s, CAN_PASS);
        // Own frame: for the away side "nearer the goal" is toward -x.
        on(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, -15, 15), CAN_THROUGH_PASS);
        off(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, 15, 15), CAN_THROUGH_PASS);
        off(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, -15, 15).sees(HOME_DEF, -20, 15), CAN_THROUGH_PASS);
    }

    // ---- 28-30: shooting ------------------------------------------------------------------------------

    /** A player at (x, y) facing headingDeg who has the ball. */
    private static Scene withBall(int who, double x, double y, double headingDeg) {
        Scene s = at(who, x, y, headingDeg);
        s.match.giveBall(who);
        return s;
    }

    @Test
    @DisplayName("input 28: can shoot (has the ball, goal centre within +-45 deg of heading)")
    void in28_canShoot() {
        on(withBall(HOME_ATT, 30, 0, 0), CAN_SHOOT);
        on(withBall(HOME_ATT, 30, 0, 40), CAN_SHOOT);
        off(withBall(HOME_ATT, 30, 0, 50), CAN_SHOOT);
        off(withBall(HOME_ATT, 30, 0, 180), CAN_SHOOT); // facing his own goal
        off(at(HOME_ATT, 30, 0, 0), CAN_SHOOT); // same, without the ball
        on(withBall(HOME_ATT, 30, 10, 0), CAN_SHOOT); // goal centre at -21.8 deg
        on(withBall(AWAY_ATT, -30, 0, 180), CAN_SHOOT);
        off(withBall(AWAY_ATT, -30, 0, 0), CAN_SHOOT);
    }

    @Test
    @DisplayName("input 29: in shooting range (within 30 m of the opponent goal centre)")
    void in29_inShootingRange() {
        on(at(HOME_ATT, 30, 0, 0), IN_SHOOTING_RANGE); // 25 m
        off(at(HOME_ATT, 20, 0, 0), IN_SHOOTING_RANGE); // 35 m
        off(at(HOME_ATT, 30, 20, 0), IN_SHOOTING_RANGE); // 32 m
        on(at(HOME_ATT, 35, 20, 0), IN_SHOOTING_RANGE); // 28.3 m
        on(at(HOME_ATT, 30, 0, 180), IN_SHOOTING_RANGE); // heading does not matter
        on(at(AWAY_ATT, -30, 0, 180), IN_SHOOTING_RANGE);
        off(at(AWAY_ATT, 30, 0, 0), IN_SHOOTING_RANGE); // near his own goal
    }

    @Test
    @DisplayName("input 30: clear for shoot (no outfield opponent in the triangle ball-posts)")
    void in30_clearForShoot() {
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3), CLEAR_FOR_SHOOT);
        off(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).sees(AWAY_DEF, 45, -1), CLEAR_FOR_SHOOT);
        // The keeper in the same spot does not count; nor does an opponent beside the triangle.
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).sees(AWAY_GK, 45, -1), CLEAR_FOR_SHOOT);
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).sees(AWAY_DEF, 45, 3), CLEAR_FOR_SHOOT);
        // A teammate there does not block; nor an opponent remembered 3.1 s ago.
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).sees(HOME_MID, 45, -1), CLEAR_FOR_SHOOT);
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).remembers(AWAY_DEF, 45, -1, 3.1),
                CLEAR_FOR_SHOOT);
        off(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).remembers(AWAY_DEF, 45, -1, 2.9),
                CLEAR_FOR_SHOOT);
        // The triangle runs toward the opponent goal: an opponent on the way to his own goal is no block.
        on(at(HOME_ATT, 33, -3, 0).sees(Memory.BALL, 35, -3).sees(AWAY_DEF, 25, -3), CLEAR_FOR_SHOOT);
        // Away side, mirrored.
        on(at(AWAY_ATT, -33, 3, 180).sees(Memory.BALL, -35, 3), CLEAR_FOR_SHOOT);
        off(at(AWAY_ATT, -33, 3, 180).sees(Memory.BALL, -35, 3).sees(HOME_DEF, -45, 1), CLEAR_FOR_SHOOT);
    }

    // ---- 31: a teammate up front ------------------------------------------------------------------

    @Test
    @DisplayName("input 31: teammate in opponent area (known in the attacking third)")
    void in31_teammateInOpponentArea() {
        on(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 25, 0), TEAMMATE_IN_OPPONENT_AREA);
        off(at(HOME_MID, 0, -20, 0).sees(HOME_ATT, 10, 0), TEAMMATE_IN_OPPONENT_AREA);
        off(at(HOME_MID, 0, -20, 0).sees(AWAY_ATT, 25, 0), TEAMMATE_IN_OPPONENT_AREA); // an opponent
        off(at(HOME_MID, 0, -20, 0).remembers(HOME_ATT, 25, 0, 3.1), TEAMMATE_IN_OPPONENT_AREA);
        on(at(HOME_MID, 0, -20, 0).remembers(HOME_ATT, 25, 0, 2.9), TEAMMATE_IN_OPPONENT_AREA);
        // He himself is not a teammate.
        off(at(HOME_MID, 30, 0, 0).sees(HOME_MID, 30, 0), TEAMMATE_IN_OPPONENT_AREA);
        on(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, -25, 0), TEAMMATE_IN_OPPONENT_AREA);
        off(at(AWAY_MID, 0, 20, 180).sees(AWAY_ATT, 25, 0), TEAMMATE_IN_OPPONENT_AREA);
    }

    // ---- 32-35: role -------------------------------------------------------------------------------

    private static void roleInput(int n, int yes, int no) {
        on(at(yes, 0, 0, 0), n);
        off(at(no, 0, 0, 0), n);
    }

    @Test
    @DisplayName("input 32: I am goalkeeper")
    void in32_iAmGoalkeeper() {
        roleInput(I_AM_GOALKEEPER, HOME_GK, HOME_DEF);
        roleInput(I_AM_GOALKEEPER, AWAY_GK, AWAY_DEF);
    }

    @Test
    @DisplayName("input 33: I am defender")
    void in33_iAmDefender() {
        roleInput(I_AM_DEFENDER, HOME_DEF, HOME_GK);
        roleInput(I_AM_DEFENDER, AWAY_DEF, AWAY_MID);
    }

    @Test
    @DisplayName("input 34: I am midfielder")
    void in34_iAmMidfielder() {
        roleInput(I_AM_MIDFIELDER, HOME_MID, HOME_ATT);
        roleInput(I_AM_MIDFIELDER, AWAY_MID, AWAY_DEF);
    }

    @Test
    @DisplayName("input 35: I am attacker")
    void in35_iAmAttacker() {
        roleInput(I_AM_ATTACKER, HOME_ATT, HOME_MID);
        roleInput(I_AM_ATTACKER, AWAY_ATT, AWAY_MID);
    }

    @Test
    @DisplayName("inputs 32-35: exactly one, the player's role, for all 22 players")
    void in32to35_exactlyOneByRole() {
        Match m = Scene.newMatch(1);
        Memory mem = new Memory();
        for (int i = 0; i < Match.PLAYERS; i++) {
            int k = i % Match.TEAM_SIZE;
            Role expected = k == 0 ? Role.GK : k <= 4 ? Role.DEF : k <= 8 ? Role.MID : Role.ATT;
            assertEquals(expected, m.player(i).role, "default sheet order, player " + i);
            long b = Encoder.encode(m, i, mem);
            assertEquals(1, count(b, I_AM_GOALKEEPER, I_AM_ATTACKER), "player " + i + ": " + Inputs.toString(b));
            assertTrue(Inputs.get(b, I_AM_GOALKEEPER + expected.ordinal()), "player " + i);
        }
    }

    // ---- never the truth ----------------------------------------------------------------------------

    @Test
    @DisplayName("the encoder reads memory, not the true positions of others")
    void encoderReadsMemoryNotTruth() {
        Scene s = at(HOME_MID, 10, -20, 0).parkOthers(AWAY_DEF, HOME_ATT);
        s.put(AWAY_DEF, 13, -20, 180); // truly 3 m in front of him
        s.put(HOME_ATT, 30, -5, 0); // truly in the attacking third
        long b = s.encode();
        assertFalse(Inputs.get(b, OBSTRUCTION), "nothing perceived yet");
        assertFalse(Inputs.get(b, OPPONENT_IN_SENSOR_2), "nothing perceived yet");
        assertFalse(Inputs.get(b, TEAMMATE_IN_OPPONENT_AREA), "nothing perceived yet");
        assertFalse(Inputs.get(b, CAN_PASS), "nothing perceived yet");
        s.perceive(new SplittableRandom(2));
        b = s.encode();
        assertTrue(Inputs.get(b, OBSTRUCTION), Inputs.toString(b));
        assertTrue(Inputs.get(b, OPPONENT_IN_SENSOR_2), Inputs.toString(b));
        assertTrue(Inputs.get(b, TEAMMATE_IN_OPPONENT_AREA), Inputs.toString(b));
        // And a remembered opponent where there is truly nobody still obstructs.
        Scene r = at(HOME_MID, 10, -20, 0).parkOthers().sees(AWAY_DEF, 13, -20);
        assertTrue(r.input(OBSTRUCTION));
    }
}
