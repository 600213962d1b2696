package qsoccer.policy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.perception.Inputs;

/** Exploration with one rate, and with one rate with the ball and another without (switch explore). */
class ExplorePolicyTest {
    /** The share of 20,000 decisions in which the explorer departed from a base that always plays its first legal action. */
    private static double departures(ExplorePolicy p, boolean hasBall) {
        Decision d = new Decision(new SplittableRandom(5));
        d.inputs = hasBall ? Inputs.set(0L, Inputs.I_HAVE_BALL) : 0L;
        d.legalMask = Action.legalMask(hasBall);
        int first = Integer.numberOfTrailingZeros(d.legalMask) + 1;
        int n = 20_000;
        int departed = 0;
        for (int i = 0; i < n; i++) {
            if (p.choose(d) != first) {
                departed++;
            }
        }
        return departed / (double) n;
    }

    private static final Policy FIRST = new Policy() {
        @Override
        public int choose(Decision d) {
            return Integer.numberOfTrailingZeros(d.legalMask) + 1;
        }

        @Override
        public String name() {
            return "first";
        }
    };

    @Test
    void withTheBallItExploresAtOneRateWithoutAtTheOther() {
        ExplorePolicy p = new ExplorePolicy(FIRST, 1.0, 0.0);
        assertEquals(0.0, departures(p, false));
        int withBall = Integer.bitCount(Action.legalMask(true));
        // All random with the ball: the first action only 1 time in withBall.
        double d = departures(p, true);
        assertEquals(1 - 1.0 / withBall, d, 0.02);
        ExplorePolicy q = new ExplorePolicy(FIRST, ExplorePolicy.WITH_BALL, ExplorePolicy.WITHOUT_BALL);
        double on = departures(q, true);
        double off = departures(q, false);
        assertEquals(0.2 * (1 - 1.0 / withBall), on, 0.015);
        assertTrue(off < 0.03, "without the ball " + off);
        assertEquals(0.3, new ExplorePolicy(FIRST, 0.3).epsilonWithoutBall());
    }
}
