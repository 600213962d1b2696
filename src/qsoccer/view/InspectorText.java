package qsoccer.view;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

import qsoccer.action.Action;
import qsoccer.match.Player;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Skill;
import qsoccer.perception.Inputs;
import qsoccer.replay.DecisionRecord;
import qsoccer.replay.Frame;
import qsoccer.replay.MatchInfo;

/**
 * What the inspector says about a player, as HTML for a Swing text pane: who he is, his skills,
 * what he is doing, the 35 inputs of his last decision and, for a learned policy, the ranked
 * scores behind the choice. Pure text, so that it can be tested without a screen.
 */
public final class InspectorText {
    private InspectorText() {}

    /** The inspector's page for player i at the moment of frame f, given his last decision (or null). */
    public static String html(MatchInfo info, Frame f, int i, DecisionRecord d) {
        PlayerSheet s = info.player(i);
        Player body = info.body(i);
        String team = MatchInfo.side(i).label();
        StringBuilder b = new StringBuilder(4096);
        b.append("<html><body style='font-family:sans-serif;font-size:10px'>");
        b.append("<div style='font-size:13px;color:").append(Palette.hex(Palette.team(MatchInfo.side(i))))
                .append("'><b>").append(esc(team)).append(' ').append(s.number()).append(" &nbsp;")
                .append(esc(s.name())).append("</b></div>");
        String sheet = info.sheet(MatchInfo.side(i)).name();
        // The side in brackets only when the sheet's name does not already say it.
        b.append("team ").append(esc(sheet)).append(sheet.equals(team) ? "" : " (" + esc(team) + ")")
                .append(", ").append(s.role().code()).append(" - ").append(s.role().label())
                .append("<br>policy <b>").append(esc(info.policies().get(i))).append("</b>");
        b.append(String.format(Locale.ROOT, "<br>view range %.1f m, decides every %.2f s", body.viewRange,
                body.decisionInterval));
        int now = f.action[i];
        // The frame is recorded before the decisions of its moment: a decision made then is what
        // he does from now on, so it wins over the frame's action (else the two lines disagree).
        b.append("<p><b>Doing:</b> ").append(d != null && d.time() >= f.time - 1e-9 ? actionName(d.action())
                : now != 0 ? actionName(now) : "nothing yet").append("</p>");

        b.append("<p><b>Last decision</b>");
        if (d == null) {
            b.append(": none yet</p>");
        } else {
            double ago = f.time - d.time();
            b.append(" at ").append(Clock.precise(d.time()))
                    .append(ago >= 0.05 ? String.format(Locale.ROOT, " (%.1f s ago)", ago) : "").append(" &rarr; <b>")
                    .append(actionName(d.action())).append("</b><br><tt>")
                    .append(Inputs.toString(d.inputs())).append("</tt></p>");
            // The ranking first: "why this action" is what the inspector is opened for.
            scores(b, d, info.policies().get(i));
            inputs(b, d);
        }
        skills(b, s);
        b.append("</body></html>");
        return b.toString();
    }

    private static void inputs(StringBuilder b, DecisionRecord d) {
        // The sectors drawn on the pitch turn with him between decisions; these inputs do not.
        b.append("<b>Inputs</b> (&#9632; set)<br><font color='#888888'>as he sensed them at that decision;"
                + " the view sectors on the pitch show where he looks now</font><table cellspacing=0 cellpadding=0>");
        for (int n = 1; n <= Inputs.COUNT; n++) {
            boolean on = d.input(n);
            b.append("<tr><td>").append(on ? "&#9632;" : "&#9633;").append("</td><td align=right>&nbsp;")
                    .append(n).append("&nbsp;</td><td>");
            if (on) {
                b.append("<b>").append(esc(Inputs.name(n))).append("</b>");
            } else {
                b.append("<font color='#888888'>").append(esc(Inputs.name(n))).append("</font>");
            }
            b.append("</td></tr>");
        }
        b.append("</table>");
    }

    /** The legal actions ranked by score, best first: what the network (or the Q table) preferred. */
    static List<Integer> ranked(DecisionRecord d) {
        List<Integer> ids = new ArrayList<>();
        for (int id = 1; id <= Action.COUNT; id++) {
            if (d.legal(id) && !Float.isNaN(d.scores()[id - 1])) {
                ids.add(id);
            }
        }
        ids.sort(Comparator.comparingDouble((Integer id) -> -d.scores()[id - 1]).thenComparingInt(id -> id));
        return ids;
    }

    private static void scores(StringBuilder b, DecisionRecord d, String policy) {
        b.append("<p><b>Scores behind the choice</b>");
        if (!d.hasScores()) {
            b.append("<br><font color='#888888'>").append(esc(policy)).append(policy.endsWith("table")
                    ? " policy: a state its table has not seen, so the choice was at random</font></p>"
                    : " policy: no scores (its choice is not a ranking)</font></p>");
            return;
        }
        b.append(" (&#9654; chosen)</p><table cellspacing=0 cellpadding=1>");
        int rank = 1;
        for (int id : ranked(d)) {
            boolean chosen = id == d.action();
            b.append("<tr><td>").append(chosen ? "&#9654;" : "").append("</td><td align=right>").append(rank++)
                    .append(".</td><td align=right>&nbsp;[")
                    .append(id).append("]&nbsp;</td><td>").append(chosen ? "<b>" : "")
                    .append(esc(Action.of(id).displayName())).append(chosen ? "</b>" : "")
                    .append("&nbsp;</td><td align=right>")
                    .append(String.format(Locale.ROOT, "%.4f", d.scores()[id - 1])).append("</td></tr>");
        }
        b.append("</table>");
        // What the numbers are, and what the list leaves out.
        int legal = Integer.bitCount(Action.legalMask(d.input(Inputs.I_HAVE_BALL)));
        int listed = ranked(d).size();
        b.append("<p><font color='#888888'>").append(policy.endsWith("table")
                ? "averaged Q values of the actions his table has seen in this state (" + listed + " of "
                        + legal + " legal); the highest is chosen"
                : "network outputs (sigmoid, 0-1) of the " + legal + " actions legal "
                        + (d.input(Inputs.I_HAVE_BALL) ? "with" : "without") + " the ball; the highest is chosen, the "
                        + (Action.COUNT - legal) + " others cannot be chosen here")
                .append("</font></p>");
    }

    private static void skills(StringBuilder b, PlayerSheet s) {
        b.append("<p><b>Skills</b> (1-20)</p><table cellspacing=0 cellpadding=0>");
        Skill[] all = Skill.values();
        int half = (all.length + 1) / 2;
        for (int r = 0; r < half; r++) {
            b.append("<tr>");
            for (int c = 0; c < 2; c++) {
                int k = r + c * half;
                if (k < all.length) {
                    b.append("<td>").append(esc(all[k].label())).append("&nbsp;</td><td align=right><b>")
                            .append(s.skills().get(all[k])).append("</b>&nbsp;&nbsp;&nbsp;</td>");
                }
            }
            b.append("</tr>");
        }
        b.append("</table>");
    }

    static String actionName(int id) {
        return id + " " + esc(Action.of(id).displayName());
    }

    private static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
