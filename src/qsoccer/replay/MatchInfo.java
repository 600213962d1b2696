package qsoccer.replay;

import java.util.List;
import java.util.Objects;

import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;

/**
 * What a recording knows about its match before the first frame: the seed, the length, the time
 * step, how often a frame was kept, both team sheets and the policy name of each of the 22 players.
 *
 * @param seed          the match's one seed
 * @param minutes       simulated minutes (two halves)
 * @param dt            the simulation's time step in seconds
 * @param frameInterval a frame was kept every this many steps
 * @param home          the home team sheet (attacks +x)
 * @param away          the away team sheet
 * @param policies      policy name of each player, indexed like the match (0-10 home, 11-21 away)
 */
public record MatchInfo(long seed, double minutes, double dt, int frameInterval, TeamSheet home, TeamSheet away,
                        List<String> policies) {
    /** Copies the list and checks the invariants. */
    public MatchInfo {
        Objects.requireNonNull(home, "home");
        Objects.requireNonNull(away, "away");
        policies = List.copyOf(policies);
        if (policies.size() != Match.PLAYERS) {
            throw new IllegalArgumentException(policies.size() + " policy names, expected " + Match.PLAYERS);
        }
        if (!(minutes > 0) || !(dt > 0) || frameInterval < 1) {
            throw new IllegalArgumentException("bad match length, time step or frame interval");
        }
    }

    /** Length of the whole match in seconds. */
    public double length() {
        return minutes * 60.0;
    }

    /** Length of one half in seconds. */
    public double halfLength() {
        return length() / 2.0;
    }

    /** Seconds between two recorded frames. */
    public double frameSeconds() {
        return dt * frameInterval;
    }

    /** The team sheet of a side. */
    public TeamSheet sheet(Side side) {
        return side == Side.HOME ? home : away;
    }

    /** The side of player i (0-21). */
    public static Side side(int i) {
        return i < Match.TEAM_SIZE ? Side.HOME : Side.AWAY;
    }

    /** The sheet row of player i (0-21). */
    public PlayerSheet player(int i) {
        return sheet(side(i)).players().get(i % Match.TEAM_SIZE);
    }

    /** The label export and the inspector use, e.g. {@code home-7}. */
    public String label(int i) {
        return side(i).label() + "-" + player(i).number();
    }

    /** The player index with this side and shirt number, or -1. */
    public int indexOf(Side side, int number) {
        List<PlayerSheet> ps = sheet(side).players();
        for (int k = 0; k < ps.size(); k++) {
            if (ps.get(k).number() == number) {
                return Match.first(side) + k;
            }
        }
        return -1;
    }

    /**
     * A body built from player i's sheet, to read the abilities the match derives from his skills
     * (view range, decision interval...) by the very rule the match uses.
     */
    public Player body(int i) {
        return new Player(i, side(i), i % Match.TEAM_SIZE, player(i));
    }
}
