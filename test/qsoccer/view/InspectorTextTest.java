package qsoccer.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Skill;
import qsoccer.perception.Inputs;
import qsoccer.replay.DecisionRecord;
import qsoccer.replay.Frame;
import qsoccer.replay.Replay;

/** The inspector names the player, his skills, his action, his inputs, and a learned policy's ranking. */
class InspectorTextTest {
    static final Replay REPLAY = Matches.recorded(8, 1);

    @Test
    void learnedPlayerShowsEverything() {
        int i = 6;
        Frame f = new Frame();
        REPLAY.sample(20, f);
        DecisionRecord d = REPLAY.decisionAt(i, 20);
        assertNotNull(d);
        String html = InspectorText.html(REPLAY.info(), f, i, d);
        PlayerSheet s = REPLAY.info().player(i);
        assertTrue(html.contains(s.name()), html);
        assertTrue(html.contains("home " + s.number()), html);
        assertTrue(html.contains(s.role().label()));
        assertTrue(html.contains("network"));
        // How old the inputs are: the pitch's sectors turn with him, the inputs do not.
        double ago = f.time - d.time();
        assertTrue(ago < 0.05 || html.contains(String.format(java.util.Locale.ROOT, "(%.1f s ago)", ago)), html);
        assertTrue(html.contains("as he sensed them at that decision"), html);
        for (Skill k : Skill.values()) {
            assertTrue(html.contains(k.label()), k.label());
        }
        for (int n = 1; n <= Inputs.COUNT; n++) {
            assertTrue(html.contains(Inputs.name(n)), Inputs.name(n));
        }
        assertTrue(html.contains(Inputs.toString(d.inputs())));
        assertTrue(html.contains("view range"));
        if (f.action[i] > 0) {
            assertTrue(html.contains(Action.of(f.action[i]).displayName()));
        }
        List<Integer> ranked = InspectorText.ranked(d);
        assertEquals(d.action(), ranked.get(0), "the chosen action has the top score");
        assertEquals(Integer.bitCount(legalMask(d)), ranked.size(), "every legal action, ranked");
        assertTrue(html.contains("<tr><td>&#9654;</td><td align=right>1.</td>"), "the choice is marked, first");
        assertTrue(html.contains("network outputs (sigmoid, 0-1) of the " + ranked.size() + " actions legal "),
                "says what the numbers are and how many are legal");
    }

    @Test
    void onTheFrameOfADecisionHeDoesWhatHeJustDecided() {
        int i = 6;
        Frame f = new Frame();
        // The first decision of his that falls on a frame and changes what the frame shows.
        for (double t = 1; t < 59; t = Math.round((t + 0.1) * 10) / 10.0) {
            DecisionRecord d = REPLAY.decisionAt(i, t);
            REPLAY.sample(t, f);
            if (d != null && Math.abs(d.time() - t) < 1e-9 && f.action[i] != 0 && f.action[i] != d.action()) {
                String html = InspectorText.html(REPLAY.info(), f, i, d);
                String doing = html.substring(html.indexOf("<b>Doing:</b>"), html.indexOf("</p>", html.indexOf("<b>Doing:</b>")));
                assertTrue(doing.contains(InspectorText.actionName(d.action())), doing + " at " + t);
                return;
            }
        }
        throw new AssertionError("no decision on a frame that changes the action in a minute");
    }

    @Test
    void bothClocksCutTheSameWay() {
        assertEquals("00:07", Clock.format(7.96));
        assertEquals("00:07.9", Clock.precise(7.96));
        assertEquals("01:05.3", Clock.precise(65.3));
        assertEquals("00:08.0", Clock.precise(8.0));
    }

    private static int legalMask(DecisionRecord d) {
        return Action.legalMask(d.input(Inputs.I_HAVE_BALL));
    }

    @Test
    void rulePlayerSaysThereAreNoScores() {
        int i = Match.TEAM_SIZE + 4;
        Frame f = new Frame();
        REPLAY.sample(30, f);
        String html = InspectorText.html(REPLAY.info(), f, i, REPLAY.decisionAt(i, 30));
        assertTrue(html.contains("no scores"), html);
        assertTrue(html.contains("away"));
        String none = InspectorText.html(REPLAY.info(), f, i, null);
        assertTrue(none.contains("none yet"));
    }
}
