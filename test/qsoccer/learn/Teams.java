package qsoccer.learn;

import java.util.SplittableRandom;

import qsoccer.action.Action;

/** Test support: learning teams with made-up experience. */
final class Teams {
    private Teams() {}

    /** Gives every learner {@code rows} updates of random input vectors with random legal actions and rewards 0-100. */
    static void fillRandomly(LearningTeam t, SplittableRandom r, int rows) {
        for (Learner l : t.learners()) {
            for (int i = 0; i < rows; i++) {
                long in = r.nextLong() & ((1L << 35) - 1);
                int mask = Action.legalMask((in & 4L) != 0);
                int a;
                do {
                    a = 1 + r.nextInt(28);
                } while (!Action.inMask(mask, a));
                l.table.update(in, a, r.nextInt(101));
            }
        }
    }
}
