package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Test;

class SkillsTest {
    private static int[] all(int v) {
        int[] a = new int[Skill.COUNT];
        Arrays.fill(a, v);
        return a;
    }

    @Test
    void skillTableOrderAndNames() {
        assertEquals(Skill.COUNT, Skill.values().length);
        assertEquals(1, Skill.ACCEPT_BALL.number());
        assertEquals("accept_ball", Skill.ACCEPT_BALL.column());
        assertEquals("Accept Ball", Skill.ACCEPT_BALL.label());
        assertEquals(9, Skill.HEADING.number());
        assertEquals(23, Skill.CONSISTENCE.number());
        assertEquals("shoot_accuracy", Skill.SHOOT_ACCURACY.column());
    }

    @Test
    void fractionIsZeroAtOneAndOneAtTwenty() {
        assertEquals(0.0, Skills.uniform(1).fraction(Skill.PACE));
        assertEquals(1.0, Skills.uniform(20).fraction(Skill.PACE));
        assertEquals(9 / 19.0, Skills.uniform(10).fraction(Skill.PACE), 1e-12);
    }

    @Test
    void ofRejectsOutOfRangeAndWrongLength() {
        int[] low = all(10);
        low[5] = 0;
        assertThrows(IllegalArgumentException.class, () -> Skills.of(low));
        int[] high = all(10);
        high[22] = 21;
        assertThrows(IllegalArgumentException.class, () -> Skills.of(high));
        assertThrows(IllegalArgumentException.class, () -> Skills.of(new int[22]));
        assertThrows(IllegalArgumentException.class, () -> Skills.of(all(10)[0], 10));
        assertThrows(IllegalArgumentException.class, () -> Skills.uniform(0));
        assertThrows(IllegalArgumentException.class, () -> Skills.uniform(10).with(Skill.PACE, 21));
    }

    @Test
    void ofCopiesItsInput() {
        int[] values = all(10);
        Skills s = Skills.of(values);
        values[0] = 20;
        assertEquals(10, s.get(Skill.ACCEPT_BALL));
        s.toArray()[0] = 20;
        assertEquals(10, s.get(Skill.ACCEPT_BALL));
    }

    @Test
    void withCopies() {
        Skills base = Skills.uniform(10);
        Skills fast = base.with(Skill.PACE, 18);
        assertEquals(10, base.get(Skill.PACE));
        assertEquals(18, fast.get(Skill.PACE));
        assertEquals(10, fast.get(Skill.PASSING));
        assertNotEquals(base, fast);
    }

    @Test
    void valueSemantics() {
        Skills a = Skills.uniform(12);
        Skills b = Skills.of(all(12));
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertTrue(a.toString().contains("accept_ball=12"), a.toString());
    }

    @Test
    void roleCodes() {
        assertEquals(Role.DEF, Role.fromCode("DEF"));
        assertEquals("GK", Role.GK.code());
        assertEquals("midfielder", Role.MID.label());
        assertThrows(IllegalArgumentException.class, () -> Role.fromCode("FW"));
    }
}
