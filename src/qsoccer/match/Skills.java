package qsoccer.match;

import java.util.Arrays;
import java.util.StringJoiner;

/** An immutable set of the 23 skill values of one player, each an integer 1-20. */
public final class Skills {
    /** Lowest skill value. */
    public static final int MIN = 1;
    /** Highest skill value. */
    public static final int MAX = 20;

    private static final Skill[] SKILLS = Skill.values();

    private final int[] values;

    private Skills(int[] values) {
        this.values = values;
    }

    /** All 23 skills at the same value. */
    public static Skills uniform(int value) {
        int[] v = new int[Skill.COUNT];
        Arrays.fill(v, check("every skill", value));
        return new Skills(v);
    }

    /** Skills from 23 values in Table 4-2 order; throws IllegalArgumentException if any is out of 1-20. */
    public static Skills of(int... values) {
        if (values == null || values.length != Skill.COUNT) {
            throw new IllegalArgumentException("expected " + Skill.COUNT + " skill values, got "
                    + (values == null ? "none" : values.length));
        }
        // Copy first, then check, so a caller mutating its array concurrently cannot sneak a bad value in.
        int[] copy = values.clone();
        for (Skill s : SKILLS) {
            check(s.column(), copy[s.ordinal()]);
        }
        return new Skills(copy);
    }

    /** Whether {@code value} is a legal skill value. */
    public static boolean inRange(int value) {
        return value >= MIN && value <= MAX;
    }

    /** The value of one skill, 1-20. */
    public int get(Skill skill) {
        return values[skill.ordinal()];
    }

    /** The skill mapped to [0, 1]: 0 at 1 and 1 at 20, for scaling how well an action is executed. */
    public double fraction(Skill skill) {
        return (get(skill) - MIN) / (double) (MAX - MIN);
    }

    /** A copy with one skill changed. */
    public Skills with(Skill skill, int value) {
        int[] copy = values.clone();
        copy[skill.ordinal()] = check(skill.column(), value);
        return new Skills(copy);
    }

    /** The 23 values in Table 4-2 order, as a fresh array. */
    public int[] toArray() {
        return values.clone();
    }

    private static int check(String what, int value) {
        if (!inRange(value)) {
            throw new IllegalArgumentException(what + " must be " + MIN + "-" + MAX + ", got " + value);
        }
        return value;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Skills other && Arrays.equals(values, other.values);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        StringJoiner j = new StringJoiner(", ", "Skills[", "]");
        for (Skill s : SKILLS) {
            j.add(s.column() + "=" + values[s.ordinal()]);
        }
        return j.toString();
    }
}
