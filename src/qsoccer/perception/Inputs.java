package qsoccer.perception;

/**
 * The 35 binary inputs of thesis Table 4-4, numbered 1-35, packed in a long with input n at bit
 * n-1, and their names as the trace and the viewer show them. Each constant carries its rule
 * in short (the distances are the defaults, named constants in the encoder, which computes the
 * inputs with the same rules beside its code).
 */
public final class Inputs {
    private Inputs() {}

    /** Number of inputs. */
    public static final int COUNT = 35;

    /** 1: own side was the last to control the ball (the referee's call). */
    public static final int TEAM_HAS_BALL = 1;
    /** 2: opponents were the last to control it (1 and 2 both 0 only before the first touch after a kick-off). */
    public static final int OPPONENTS_HAVE_BALL = 2;
    /** 3: this player controls the ball now. */
    public static final int I_HAVE_BALL = 3;
    /** 4: the known ball within 2 m. */
    public static final int CLOSE_TO_BALL = 4;
    /** 5: the known ball within 10 m. */
    public static final int BALL_AROUND = 5;
    /** 6: a known opponent within 5 m and within 30 degrees of the heading. */
    public static final int OBSTRUCTION = 6;
    /** 7: the ball seen now in the left sector. */
    public static final int BALL_IN_SENSOR_1 = 7;
    /** 8: the ball seen now in the centre sector. */
    public static final int BALL_IN_SENSOR_2 = 8;
    /** 9: the ball seen now in the right sector. */
    public static final int BALL_IN_SENSOR_3 = 9;
    /** 10: an opponent seen now in the left sector. */
    public static final int OPPONENT_IN_SENSOR_1 = 10;
    /** 11: an opponent seen now in the centre sector. */
    public static final int OPPONENT_IN_SENSOR_2 = 11;
    /** 12: an opponent seen now in the right sector. */
    public static final int OPPONENT_IN_SENSOR_3 = 12;
    /** 13: in the 16.5 m x 40.32 m box at his own goal. */
    public static final int IN_OWN_PENALTY_AREA = 13;
    /** 14: in that box at the opponent goal. */
    public static final int IN_OPPONENT_PENALTY_AREA = 14;
    /** 15: 16.5-30 m from his own goal line, |y| <= 20.16. */
    public static final int IN_OWN_LONG_SHOT_AREA = 15;
    /** 16: the same at the opponent goal. */
    public static final int IN_OPPONENT_LONG_SHOT_AREA = 16;
    /** 17: |y| > 20.16. */
    public static final int IN_WING = 17;
    /** 18: a wing area with x' > 30. */
    public static final int IN_CENTERING_AREA = 18;
    /** 19: |y| <= 12.5. */
    public static final int IN_CENTRE_AREA = 19;
    /** 20: x' < -18.33 (exactly one of 20-22). */
    public static final int IN_DEFENSIVE_THIRD = 20;
    /** 21: -18.33 <= x' <= 18.33. */
    public static final int IN_MIDFIELD_THIRD = 21;
    /** 22: x' > 18.33. */
    public static final int IN_ATTACKING_THIRD = 22;
    /** 23: the known ball in his defensive third (at most one of 23-25). */
    public static final int BALL_IN_DEFENSIVE_THIRD = 23;
    /** 24: the known ball in the midfield third. */
    public static final int BALL_IN_MIDFIELD_THIRD = 24;
    /** 25: the known ball in his attacking third. */
    public static final int BALL_IN_ATTACKING_THIRD = 25;
    /** 26: a known teammate with no known opponent within 2 m of the lane to him. */
    public static final int CAN_PASS = 26;
    /** 27: such a teammate 5 m or more nearer the opponent goal, no opponent within 8 m in front of him. */
    public static final int CAN_THROUGH_PASS = 27;
    /** 28: has the ball, the opponent goal centre within 45 degrees of the heading. */
    public static final int CAN_SHOOT = 28;
    /** 29: within 30 m of the opponent goal centre. */
    public static final int IN_SHOOTING_RANGE = 29;
    /** 30: no known outfield opponent in the triangle ball - posts. */
    public static final int CLEAR_FOR_SHOOT = 30;
    /** 31: a teammate known to be in the attacking third. */
    public static final int TEAMMATE_IN_OPPONENT_AREA = 31;
    /** 32: his role (exactly one of 32-35, in the order of Role). */
    public static final int I_AM_GOALKEEPER = 32;
    /** 33: his role. */
    public static final int I_AM_DEFENDER = 33;
    /** 34: his role. */
    public static final int I_AM_MIDFIELDER = 34;
    /** 35: his role. */
    public static final int I_AM_ATTACKER = 35;

    private static final String[] NAMES = {
        "own team has ball", "opponents have ball", "I have ball", "close to ball", "ball around",
        "obstruction", "ball in sensor 1", "ball in sensor 2", "ball in sensor 3",
        "opponent in sensor 1", "opponent in sensor 2", "opponent in sensor 3",
        "in own penalty area", "in opponent penalty area", "in own long-shot area",
        "in opponent long-shot area", "in a wing area", "in the centering area", "in the centre area",
        "in defensive third", "in midfield third", "in attacking third",
        "ball in defensive third", "ball in midfield third", "ball in attacking third",
        "can pass", "through pass", "can shoot", "in shooting range", "clear for shoot",
        "teammate in opponent area", "I am goalkeeper", "I am defender", "I am midfielder",
        "I am attacker",
    };

    /** The name of input n (1-35). */
    public static String name(int n) {
        return NAMES[n - 1];
    }

    /** Whether input n (1-35) is set. */
    public static boolean get(long bits, int n) {
        return (bits >>> (n - 1) & 1L) != 0;
    }

    /** Bits with input n set. */
    public static long set(long bits, int n) {
        return bits | 1L << (n - 1);
    }

    /** The 35-character 0/1 string, input 1 first. */
    public static String toString(long bits) {
        char[] c = new char[COUNT];
        for (int n = 1; n <= COUNT; n++) {
            c[n - 1] = get(bits, n) ? '1' : '0';
        }
        return new String(c);
    }

    /** Appends the 35-character string without allocating a String. */
    public static void append(StringBuilder sb, long bits) {
        for (int n = 1; n <= COUNT; n++) {
            sb.append(get(bits, n) ? '1' : '0');
        }
    }

    /** Parses a 35-character 0/1 string, or returns -1 if it is not one. */
    public static long parse(CharSequence s) {
        if (s.length() != COUNT) {
            return -1;
        }
        long bits = 0;
        for (int i = 0; i < COUNT; i++) {
            char ch = s.charAt(i);
            if (ch == '1') {
                bits |= 1L << i;
            } else if (ch != '0') {
                return -1;
            }
        }
        return bits;
    }
}
