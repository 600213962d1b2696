package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;

/**
 * The rule team plays recognisable football: the realism properties of issue "rule team",
 * measured on a fixed set of 10-minute rule-vs-rule matches and scaled per 90 minutes, so that a
 * change that breaks the football fails the build. The bounds are the targets.
 */
class FootballTest {
    private static final int SEEDS = 48;
    private static final double MINUTES = 10;

    private static int goals;
    private static int shots;
    private static int onTarget;
    private static int passes;
    private static int completed;
    private static final double[] possession = new double[2];
    private static final int[] touchesBySlot = new int[Match.PLAYERS];
    private static double longestDeadBall;
    private static double minDistance = Double.MAX_VALUE;

    @BeforeAll
    static void play() {
        TeamSheet h = TeamSheet.defaultHome();
        TeamSheet a = TeamSheet.defaultAway();
        for (long seed = 1; seed <= SEEDS; seed++) {
            Policy[] p = new Policy[Match.PLAYERS];
            System.arraycopy(Lineups.side("rule", h), 0, p, 0, Match.TEAM_SIZE);
            System.arraycopy(Lineups.side("rule", a), 0, p, Match.TEAM_SIZE, Match.TEAM_SIZE);
            Simulation sim = new Simulation(h, a, MINUTES, seed, p);
            MatchStats stats = new MatchStats();
            sim.addMatchListener(stats);
            int[] touches = new int[Match.PLAYERS];
            sim.addMatchListener(e -> {
                if (e.type() == qsoccer.match.EventType.CONTROL && e.player() >= 0) {
                    touches[e.player()]++;
                }
            });
            double[] distance = new double[Match.PLAYERS];
            double[] lastX = new double[Match.PLAYERS];
            double[] lastY = new double[Match.PLAYERS];
            for (int i = 0; i < Match.PLAYERS; i++) {
                lastX[i] = sim.match().player(i).x;
                lastY[i] = sim.match().player(i).y;
            }
            double[] deadBall = new double[1];
            sim.addTickListener(s -> {
                Match m = s.match();
                deadBall[0] = m.controller() < 0 && m.ball().speed() < 0.05 ? deadBall[0] + Match.DT : 0;
                longestDeadBall = Math.max(longestDeadBall, deadBall[0]);
                for (int i = 0; i < Match.PLAYERS; i++) {
                    Player pl = s.match().player(i);
                    double d = Math.hypot(pl.x - lastX[i], pl.y - lastY[i]);
                    if (d < 5) { // a kick-off reset is not running
                        distance[i] += d;
                    }
                    lastX[i] = pl.x;
                    lastY[i] = pl.y;
                }
            });
            sim.run();
            for (Side s : Side.values()) {
                goals += stats.goals(s);
                shots += stats.shots(s);
                onTarget += stats.shotsOnTarget(s);
                passes += stats.passesAttempted(s);
                completed += stats.passesCompleted(s);
                possession[s.ordinal()] += MatchStats.possessionPct(sim.match(), s) / SEEDS;
            }
            for (int i = 0; i < Match.PLAYERS; i++) {
                if (sim.match().player(i).role != Role.GK) {
                    touchesBySlot[i] += touches[i];
                    minDistance = Math.min(minDistance, distance[i]);
                }
            }
        }
    }

    private static double per90(int count) {
        return count * 90.0 / (SEEDS * MINUTES);
    }

    @Test
    void goalsPerMatchAreInTheRangeOfRealLeagues() {
        double g = per90(goals);
        assertTrue(g >= 1.5 && g <= 5.0, "goals per 90 minutes: " + g);
    }

    @Test
    void shotsAreFewEnoughAndAQuarterOrMoreOnTarget() {
        double perTeam = per90(shots) / 2;
        assertTrue(perTeam >= 6 && perTeam <= 25, "shots per team per 90: " + perTeam);
        assertTrue(onTarget >= 0.25 * shots, onTarget + " of " + shots + " on target");
    }

    @Test
    void keepersSaveMostButNotAllShotsOnTarget() {
        double saved = (onTarget - goals) / (double) onTarget;
        assertTrue(saved >= 0.40 && saved <= 0.85, "share of shots on target saved: " + saved);
    }

    @Test
    void aLooseBallAtRestIsSoonFetched() {
        // Nobody may leave it lying: a receiver once stood for 40 minutes by a pass that had
        // died against the wall, and his teammates left it to him.
        assertTrue(longestDeadBall < 20, "a loose ball lay at rest for " + longestDeadBall + " s");
    }

    @Test
    void passesMostlyArrive() {
        double c = completed / (double) passes;
        assertTrue(c >= 0.65 && c <= 0.92, "pass completion " + c);
    }

    @Test
    void possessionIsShared() {
        assertTrue(possession[0] >= 40 && possession[0] <= 60, "home possession " + possession[0]);
    }

    @Test
    void everyOutfieldPlayerMovesAndTouchesTheBall() {
        // Over the set (eight hours of play) every outfield position has the ball many times.
        int fewest = Integer.MAX_VALUE;
        for (int i = 0; i < Match.PLAYERS; i++) {
            if (i % Match.TEAM_SIZE != 0) { // the keepers are first in the default sheets
                fewest = Math.min(fewest, touchesBySlot[i]);
            }
        }
        assertTrue(fewest >= 10, "fewest touches by an outfield position over the set: " + fewest);
        assertTrue(minDistance >= 300, "least distance run in 10 minutes: " + minDistance + " m");
    }
}
