package qsoccer.perception;

import java.util.SplittableRandom;

import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.TeamSheet;

/** Test support: a fresh default match with one deciding player whose memory is built by hand or by his senses. */
final class Scene {
    // Match indices in the default sheets (sheet order: GK, 4 DEF, 4 MID, 2 ATT per side).
    static final int HOME_GK = 0;
    static final int HOME_DEF = 1;
    static final int HOME_MID = 6;
    static final int HOME_MID2 = 7;
    static final int HOME_ATT = 9;
    static final int AWAY_GK = 11;
    static final int AWAY_DEF = 12;
    static final int AWAY_DEF2 = 13;
    static final int AWAY_MID = 16;
    static final int AWAY_ATT = 20;

    final Match match;
    final int self;
    final Memory mem = new Memory();

    Scene(int self) {
        this(self, 1L);
    }

    Scene(int self, long seed) {
        this.match = newMatch(seed);
        this.self = self;
    }

    /** A fresh 10-minute match between the default sheets, just after the opening kick-off. */
    static Match newMatch(long seed) {
        return new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(seed));
    }

    Player me() {
        return match.player(self);
    }

    double now() {
        return match.time();
    }

    /** Places the deciding player (true position) at world (x, y), facing headingDeg. */
    Scene place(double x, double y, double headingDeg) {
        return put(self, x, y, headingDeg);
    }

    /** Places any player (true position), standing still. */
    Scene put(int i, double x, double y, double headingDeg) {
        Player p = match.player(i);
        p.x = x;
        p.y = y;
        p.vx = 0;
        p.vy = 0;
        p.heading = Angles.wrap(Angles.rad(headingDeg));
        p.targetX = x;
        p.targetY = y;
        p.targetSpeed = 0;
        p.faceFixed = false;
        return this;
    }

    /**
     * Moves every player but the deciding one and {@code keep} onto a line behind the deciding
     * player (8 m and more behind him, outside his cone and his around-sense), 1.5 m apart, and
     * the loose ball 6 m behind him and 3 m aside, where nobody can reach it.
     */
    Scene parkOthers(int... keep) {
        Player me = me();
        double cx = Math.cos(me.heading);
        double cy = Math.sin(me.heading);
        int k = 0;
        outer:
        for (int i = 0; i < Match.PLAYERS; i++) {
            if (i == self) {
                continue;
            }
            for (int kk : keep) {
                if (kk == i) {
                    continue outer;
                }
            }
            double d = 8 + 1.5 * k++;
            put(i, me.x - cx * d, me.y - cy * d, 0);
        }
        match.placeBall(me.x - cx * 6 - cy * 3, me.y - cy * 6 + cx * 3,
                match.ballParameters().radius(), 0, 0, 0);
        return this;
    }

    /** The sense code a sighting of (x, y) gets from where the deciding player stands, or NOT_SEEN. */
    byte senseCode(double x, double y) {
        Player me = me();
        double dist = Math.hypot(x - me.x, y - me.y);
        double rel = Angles.diff(Math.atan2(y - me.y, x - me.x), me.heading);
        double deg = Angles.deg(rel);
        if (Math.abs(deg) <= 60 && dist <= me.viewRange) {
            return deg > 20 ? Memory.LEFT : (deg < -20 ? Memory.RIGHT : Memory.CENTRE);
        }
        return dist <= Sensors.AROUND_RANGE ? Memory.AROUND : Memory.NOT_SEEN;
    }

    /** He perceives obj at world (x, y) now (his memory only; the truth is not touched). */
    Scene sees(int obj, double x, double y) {
        mem.see(obj, x, y, now(), senseCode(x, y));
        return this;
    }

    /** He remembers obj at world (x, y), last perceived ageSeconds ago and not perceived now. */
    Scene remembers(int obj, double x, double y, double ageSeconds) {
        mem.see(obj, x, y, now() - ageSeconds, Memory.NOT_SEEN);
        return this;
    }

    /** Real sensing of the current true world into his memory. */
    Scene perceive(SplittableRandom rng) {
        Sensors.perceive(match, self, mem, rng);
        return this;
    }

    /** Steps the match clock forward by n time steps. */
    Scene steps(int n) {
        for (int k = 0; k < n; k++) {
            match.step();
        }
        return this;
    }

    long encode() {
        return Encoder.encode(match, self, mem);
    }

    /** Input n (1-35) of the deciding player's encoding now. */
    boolean input(int n) {
        return Inputs.get(encode(), n);
    }
}
