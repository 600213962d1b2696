package qsoccer.sim;

import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.MatchListener;
import qsoccer.match.Side;

/**
 * Counts a match's statistics from its event stream, by the SPEC's rules: a shot is a shooting
 * action that kicked the ball, on target if it scored or the keeper stopped a ball that would have
 * gone in; a pass is a passing action that kicked the ball, completed when a teammate controls it
 * next; a tackle is won when the tackler's side gains control.
 */
public final class MatchStats implements MatchListener {
    private final int[] goals = new int[2];
    private final int[] shots = new int[2];
    private final int[] onTarget = new int[2];
    private final int[] saves = new int[2];
    private final int[] passes = new int[2];
    private final int[] completed = new int[2];
    private final int[] tackles = new int[2];
    private final int[] tacklesWon = new int[2];

    @Override
    public void onEvent(MatchEvent e) {
        int s = e.side() == null ? -1 : e.side().ordinal();
        switch (e.type()) {
            case GOAL -> {
                goals[s]++;
                if (e.success()) {
                    onTarget[s]++;
                }
            }
            case SHOT -> shots[s]++;
            case SAVE -> {
                // The event is the keeper's; the shot (and its being on target) is the other side's.
                saves[s]++;
                if (e.success()) {
                    onTarget[1 - s]++;
                }
            }
            case PASS -> passes[s]++;
            case PASS_COMPLETED -> completed[s]++;
            case TACKLE -> {
                tackles[s]++;
                if (e.success()) {
                    tacklesWon[s]++;
                }
            }
            default -> {
            }
        }
    }

    public int goals(Side s) {
        return goals[s.ordinal()];
    }

    public int shots(Side s) {
        return shots[s.ordinal()];
    }

    public int shotsOnTarget(Side s) {
        return onTarget[s.ordinal()];
    }

    /**
     * The other side's shots that this side's keeper caught or parried, on target or not (a stop
     * of a shot going wide counts too, so this can exceed the other side's shots on target).
     */
    public int keeperStops(Side s) {
        return saves[s.ordinal()];
    }

    public int passesAttempted(Side s) {
        return passes[s.ordinal()];
    }

    public int passesCompleted(Side s) {
        return completed[s.ordinal()];
    }

    public int tackles(Side s) {
        return tackles[s.ordinal()];
    }

    public int tacklesWon(Side s) {
        return tacklesWon[s.ordinal()];
    }

    /** Share of playing time (percent) in which the side was the last to control the ball. */
    public static double possessionPct(Match m, Side s) {
        double h = m.possessionSeconds(Side.HOME);
        double a = m.possessionSeconds(Side.AWAY);
        double total = h + a;
        if (total <= 0) {
            return 50.0;
        }
        return 100.0 * m.possessionSeconds(s) / total;
    }
}
