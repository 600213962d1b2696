package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The evidence rule's choice, its state value and its training set, by hand. */
class ActionChoiceTest {
    private static final long S = 0b1101L;
    private static final ActionChoice EVIDENCE = ActionChoice.evidence(60);

    /** Four actions seen in S: the incumbent 1 (40 visits, 50), a lucky 2 (1 visit, 100), 3 (9 at 75), 4 (4 at 84). */
    private static QTable table() {
        QTable t = new QTable();
        t.put(S, 1, 40, 50);
        t.put(S, 2, 1, 100);
        t.put(S, 3, 9, 75);
        t.put(S, 4, 4, 84);
        return t;
    }

    @Test
    void theIncumbentStaysUnlessAnotherBeatsItAtItsLowerBound() {
        QTable t = table();
        // Bounds: 2: 100 - 60/1 = 40; 3: 75 - 60/3 = 55; 4: 84 - 60/2 = 54; the incumbent's average is 50.
        // 3 and 4 beat it; 3's bound is the higher.
        assertEquals(3, EVIDENCE.choose(t, S, QTable.ALL_ACTIONS));
        assertEquals(75.0, EVIDENCE.value(t, S));
        // Without 3 and 4: the lucky single visit (bound 40) does not beat 50.
        assertEquals(1, EVIDENCE.choose(t, S, 0b0011));
        // Without the incumbent, 3 (9 visits) is the most visited; 4's bound 54 does not beat 75.
        assertEquals(3, EVIDENCE.choose(t, S, 0b1110));
        // The thesis's rule takes the lucky one.
        assertEquals(2, ActionChoice.GREEDY.choose(t, S, QTable.ALL_ACTIONS));
        assertEquals(100.0, ActionChoice.GREEDY.value(t, S));
        assertEquals(0, EVIDENCE.choose(t, 0b1L, QTable.ALL_ACTIONS));
        assertEquals(0.0, EVIDENCE.value(t, 0b1L));
    }

    @Test
    void aTieInVisitsGoesToTheHigherAverage() {
        QTable t = new QTable();
        t.put(S, 5, 10, 30);
        t.put(S, 6, 10, 40);
        assertEquals(6, EVIDENCE.choose(t, S, QTable.ALL_ACTIONS));
    }

    @Test
    void theTrainingSetKeepsTheRulesChoice() {
        QTable t = table();
        t.put(0b10L, 7, 2, 10);
        TrainingSet greedy = TrainingSet.build(t, ActionChoice.GREEDY);
        TrainingSet evidence = TrainingSet.build(t, EVIDENCE);
        assertEquals(2, evidence.size());
        int i = evidence.inputs(0) == S ? 0 : 1;
        assertEquals(3, evidence.action(i));
        assertEquals(9, evidence.frequency(i));
        assertEquals(75.0, evidence.reward(i));
        assertEquals(54, evidence.stateVisits(i));
        assertEquals(7, evidence.action(1 - i));
        assertEquals(2, greedy.action(greedy.inputs(0) == S ? 0 : 1));
    }

    @Test
    void theChainValuesTheNextStateByTheRule() {
        // An earlier decision (state 0b10, action 9), then one in S (action 1); reward 50.
        // S's action 1 becomes 41 visits at 50; S is worth 75 (action 3), so the earlier target is 0.9 * 75.
        QTable t = table();
        ExperienceLog log = new ExperienceLog();
        log.valueRule(EVIDENCE);
        log.record(0b10L, 9, 1.0);
        log.record(S, 1, 2.0);
        log.reward(50, t, 0.9);
        assertEquals(41, t.visits(S, 1));
        assertEquals(67.5, t.q(0b10L, 9), 1e-12);
        // The thesis's rule: 0.9 * 100.
        QTable g = table();
        ExperienceLog plain = new ExperienceLog();
        plain.record(0b10L, 9, 1.0);
        plain.record(S, 1, 2.0);
        plain.reward(50, g, 0.9);
        assertEquals(90.0, g.q(0b10L, 9), 1e-12);
    }

    @Test
    void withATeacherHisMostFrequentActionIsTheIncumbent() {
        QTable t = table();
        QTable taught = new QTable();
        // The opponents were seen in S taking 4 three times and 1 once; 2 and 3 never.
        taught.update(S, 4, 0);
        taught.update(S, 4, 0);
        taught.update(S, 4, 0);
        taught.update(S, 1, 0);
        ActionChoice teacher = ActionChoice.evidence(60, taught);
        // Incumbent 4 (average 84); bounds: 1: 50 - 60/sqrt(40) = 40.51; 2: 40; 3: 55. None beats 84.
        assertEquals(4, teacher.choose(t, S, QTable.ALL_ACTIONS));
        assertEquals(84.0, teacher.value(t, S));
        // Where the teacher took no legal action, the visits pick the incumbent as before.
        assertEquals(1, teacher.choose(t, S, 0b0011));
        // A challenger well above him at its bound replaces him: 5 tried 100 times at 95 (bound 89).
        t.put(S, 5, 100, 95);
        assertEquals(5, teacher.choose(t, S, QTable.ALL_ACTIONS));
        // A state the teacher was never seen in: the plain evidence rule.
        assertEquals(EVIDENCE.choose(table(), S, QTable.ALL_ACTIONS), ActionChoice.evidence(60, new QTable())
                .choose(table(), S, QTable.ALL_ACTIONS));
    }
}
