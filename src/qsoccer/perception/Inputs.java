package qsoccer.perception;

/**
 * The 35 binary inputs of thesis Table 4-4, numbered 1-35, packed in a long with input n at bit
 * n-1, and their names as the trace and the viewer show them.
 */
public final class Inputs {
    private Inputs() {}

    /** Number of inputs. */
    public static final int COUNT = 35;

    public static final int TEAM_HAS_BALL = 1;
    public static final int OPPONENTS_HAVE_BALL = 2;
    public static final int I_HAVE_BALL = 3;
    public static final int CLOSE_TO_BALL = 4;
    public static final int BALL_AROUND = 5;
    public static final int OBSTRUCTION = 6;
    public static final int BALL_IN_SENSOR_1 = 7;
    public static final int BALL_IN_SENSOR_2 = 8;
    public static final int BALL_IN_SENSOR_3 = 9;
    public static final int OPPONENT_IN_SENSOR_1 = 10;
    public static final int OPPONENT_IN_SENSOR_2 = 11;
    public static final int OPPONENT_IN_SENSOR_3 = 12;
    public static final int IN_OWN_PENALTY_AREA = 13;
    public static final int IN_OPPONENT_PENALTY_AREA = 14;
    public static final int IN_OWN_LONG_SHOT_AREA = 15;
    public static final int IN_OPPONENT_LONG_SHOT_AREA = 16;
    public static final int IN_WING = 17;
    public static final int IN_CENTERING_AREA = 18;
    public static final int IN_CENTRE_AREA = 19;
    public static final int IN_DEFENSIVE_THIRD = 20;
    public static final int IN_MIDFIELD_THIRD = 21;
    public static final int IN_ATTACKING_THIRD = 22;
    public static final int BALL_IN_DEFENSIVE_THIRD = 23;
    public static final int BALL_IN_MIDFIELD_THIRD = 24;
    public static final int BALL_IN_ATTACKING_THIRD = 25;
    public static final int CAN_PASS = 26;
    public static final int CAN_THROUGH_PASS = 27;
    public static final int CAN_SHOOT = 28;
    public static final int IN_SHOOTING_RANGE = 29;
    public static final int CLEAR_FOR_SHOOT = 30;
    public static final int TEAMMATE_IN_OPPONENT_AREA = 31;
    public static final int I_AM_GOALKEEPER = 32;
    public static final int I_AM_DEFENDER = 33;
    public static final int I_AM_MIDFIELDER = 34;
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
