package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static qsoccer.perception.Scene.AWAY_DEF;
import static qsoccer.perception.Scene.HOME_MID;

import java.util.SplittableRandom;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.physics.Ball;
import qsoccer.physics.Pitch;

/** The senses of SPEC "Perception (partial view)": 120-degree cone, range, around-sense, sectors, noise and misses. */
class SensorsTest {

    /** Sector code expected for a relative bearing in degrees (left = positive = counter-clockwise). */
    private static byte expectedSector(double relDeg) {
        if (Math.abs(relDeg) > 60) {
            return Memory.NOT_SEEN;
        }
        return relDeg > 20 ? Memory.LEFT : (relDeg < -20 ? Memory.RIGHT : Memory.CENTRE);
    }

    private static boolean isSector(byte code) {
        return code == Memory.LEFT || code == Memory.CENTRE || code == Memory.RIGHT;
    }

    /** An observer (home midfielder, facing headingDeg at (-20, 0)) and one opponent at d metres, relDeg. */
    private static Scene observerWithOpponent(double headingDeg, double d, double relDeg) {
        Scene s = new Scene(HOME_MID).place(-20, 0, headingDeg).parkOthers(AWAY_DEF);
        Player me = s.me();
        double a = me.heading + Angles.rad(relDeg);
        s.put(AWAY_DEF, me.x + d * Math.cos(a), me.y + d * Math.sin(a), 0);
        return s;
    }

    @Test
    @DisplayName("random placements: sector reports only inside the cone and range, with the right sector; around within 4 m")
    void randomPlacementsRespectConeRangeAndAroundSense() {
        Match m = Scene.newMatch(11);
        SplittableRandom place = new SplittableRandom(20240601L);
        SplittableRandom senses = new SplittableRandom(99L);
        double r = m.ballParameters().radius();
        int sectorReports = 0;
        int aroundReports = 0;
        int unseen = 0;
        for (int trial = 0; trial < 1500; trial++) {
            int self = place.nextInt(Match.PLAYERS);
            Player me = m.player(self);
            me.x = place.nextDouble(-Pitch.HALF_LENGTH, Pitch.HALF_LENGTH);
            me.y = place.nextDouble(-Pitch.HALF_WIDTH, Pitch.HALF_WIDTH);
            me.heading = place.nextDouble(-Math.PI, Math.PI);
            double[] ox = new double[Memory.OBJECTS];
            double[] oy = new double[Memory.OBJECTS];
            for (int obj = 0; obj < Memory.OBJECTS; obj++) {
                if (obj == self) {
                    continue;
                }
                if (place.nextDouble() < 0.35) {
                    // Near him, in any direction: exercises the around-sense and its border.
                    double d = place.nextDouble(0.3, 6.0);
                    double a = place.nextDouble(-Math.PI, Math.PI);
                    ox[obj] = me.x + d * Math.cos(a);
                    oy[obj] = me.y + d * Math.sin(a);
                } else {
                    ox[obj] = place.nextDouble(-Pitch.HALF_LENGTH, Pitch.HALF_LENGTH);
                    oy[obj] = place.nextDouble(-Pitch.HALF_WIDTH, Pitch.HALF_WIDTH);
                }
                if (obj == Memory.BALL) {
                    m.placeBall(ox[obj], oy[obj], r, 0, 0, 0);
                } else {
                    m.player(obj).x = ox[obj];
                    m.player(obj).y = oy[obj];
                }
            }
            Memory mem = new Memory();
            Sensors.perceive(m, self, mem, senses);
            double now = m.time();
            for (int obj = 0; obj < Memory.OBJECTS; obj++) {
                if (obj == self) {
                    continue;
                }
                double dist = Math.hypot(ox[obj] - me.x, oy[obj] - me.y);
                double relDeg = Angles.deg(Angles.diff(Math.atan2(oy[obj] - me.y, ox[obj] - me.x), me.heading));
                boolean inCone = Math.abs(relDeg) <= 60;
                byte code = mem.sensor(obj);
                String where = "trial " + trial + " observer " + self + " object " + obj + " at " + dist
                        + " m, " + relDeg + " deg, range " + me.viewRange + ": code " + code;
                if (isSector(code)) {
                    sectorReports++;
                    assertTrue(inCone, "sector report outside the 120-degree cone; " + where);
                    assertTrue(dist <= me.viewRange, "sector report beyond the view range; " + where);
                    assertEquals(expectedSector(relDeg), code, "wrong sector; " + where);
                } else if (code == Memory.AROUND) {
                    aroundReports++;
                    assertTrue(dist <= Sensors.AROUND_RANGE, "around report beyond the around range; " + where);
                    assertFalse(inCone, "an object in the cone must get its sector code; " + where);
                } else {
                    unseen++;
                    assertEquals(Memory.NOT_SEEN, code, where);
                    assertFalse(dist <= Sensors.AROUND_RANGE, "missed within the around range; " + where);
                    assertFalse(inCone && dist <= Sensors.MISS_FROM * me.viewRange,
                            "missed well inside the range; " + where);
                    assertFalse(mem.known(obj, now), "fresh memory holds nothing unseen; " + where);
                }
                if (code != Memory.NOT_SEEN) {
                    assertEquals(now, mem.seenAt(obj), where);
                    assertTrue(mem.known(obj, now), where);
                }
            }
        }
        // The placements did exercise every kind of report.
        assertTrue(sectorReports > 3000, "sector reports " + sectorReports);
        assertTrue(aroundReports > 1000, "around reports " + aroundReports);
        assertTrue(unseen > 3000, "unseen " + unseen);
    }

    @Test
    @DisplayName("sector codes follow the relative bearing: left positive (counter-clockwise), centre +-20, right negative")
    void sectorCodesMatchBearing() {
        double[][] cases = { // {relative bearing deg, distance m}
            {40, 10}, {21, 15}, {19, 15}, {0, 30}, {-19, 15}, {-21, 15}, {-40, 10}, {59, 20}, {-59, 20},
            {61, 20}, {-61, 20}, {120, 10}, {180, 10}, {-100, 3.5}, {175, 3}, {45, 2}, {-45, 2}, {0, 1},
        };
        for (double heading : new double[] {0, 30, 90, 179, -120}) {
            for (double[] c : cases) {
                Scene s = observerWithOpponent(heading, c[1], c[0]).perceive(new SplittableRandom(8));
                byte expected = expectedSector(c[0]);
                if (expected == Memory.NOT_SEEN && c[1] <= Sensors.AROUND_RANGE) {
                    expected = Memory.AROUND;
                }
                assertEquals(expected, s.mem.sensor(AWAY_DEF),
                        "heading " + heading + ", bearing " + c[0] + " deg at " + c[1] + " m");
            }
        }
        // The public helper agrees.
        assertEquals(Memory.LEFT, Sensors.sectorOf(Angles.rad(40)));
        assertEquals(Memory.CENTRE, Sensors.sectorOf(Angles.rad(10)));
        assertEquals(Memory.CENTRE, Sensors.sectorOf(Angles.rad(-10)));
        assertEquals(Memory.RIGHT, Sensors.sectorOf(Angles.rad(-40)));
        assertEquals(Memory.NOT_SEEN, Sensors.sectorOf(Angles.rad(65)));
        assertEquals(Memory.NOT_SEEN, Sensors.sectorOf(Angles.rad(-65)));
    }

    @Test
    @DisplayName("the around-sense reports within 4 m in any direction, never beyond outside the cone")
    void aroundSenseAnyDirection() {
        SplittableRandom rng = new SplittableRandom(21);
        for (double rel = -172.5; rel < 180; rel += 15) { // never on a sector border
            boolean inCone = Math.abs(rel) <= 60;
            Scene near = observerWithOpponent(0, Sensors.AROUND_RANGE - 0.2, rel);
            for (int k = 0; k < 20; k++) {
                near.perceive(rng);
                assertTrue(near.mem.seenNow(AWAY_DEF), "near, bearing " + rel);
                assertEquals(inCone ? expectedSector(rel) : Memory.AROUND, near.mem.sensor(AWAY_DEF),
                        "near, bearing " + rel);
            }
            Scene far = observerWithOpponent(0, Sensors.AROUND_RANGE + 0.3, rel);
            far.perceive(rng);
            assertEquals(inCone, far.mem.seenNow(AWAY_DEF), "just beyond the around range, bearing " + rel);
        }
    }

    @Test
    @DisplayName("behind him the around-sense ends exactly at 4 m")
    void aroundSenseBoundaryBehind() {
        SplittableRandom rng = new SplittableRandom(22);
        for (double rel : new double[] {180, 135, -100, 91}) {
            Scene s = new Scene(HOME_MID).place(-20, 0, 0).parkOthers(AWAY_DEF);
            Player me = s.me();
            double a = me.heading + Angles.rad(rel);
            // Step outward one ulp at a time from just inside 4 m to just beyond it.
            double d = Math.nextDown(Sensors.AROUND_RANGE);
            for (int k = 0; k < 4; k++, d = Math.nextUp(d)) {
                s.put(AWAY_DEF, me.x + d * Math.cos(a), me.y + d * Math.sin(a), 0);
                s.perceive(rng);
                double dx = s.match.player(AWAY_DEF).x - me.x;
                double dy = s.match.player(AWAY_DEF).y - me.y;
                boolean within = Math.sqrt(dx * dx + dy * dy) <= Sensors.AROUND_RANGE;
                assertEquals(within, s.mem.seenNow(AWAY_DEF), "bearing " + rel + ", distance " + d);
            }
        }
    }

    @Test
    @DisplayName("an object behind him beyond 4 m is not perceived and takes no random draw, however near the border")
    void behindBeyondAroundDrawsNothing() {
        // Just past the border (the full test's side of the shortcut's margin), past the margin,
        // and far: the same random stream afterwards as with the object out of sight far away.
        SplittableRandom refRng = new SplittableRandom(31);
        observerWithOpponent(0, 30, 180).perceive(refRng);
        long next = refRng.nextLong();
        for (double d : new double[] {Sensors.AROUND_RANGE + 1e-6, Sensors.AROUND_RANGE + 0.005,
                Sensors.AROUND_RANGE + 0.02, 30}) {
            for (double rel : new double[] {180, 120, -95}) {
                Scene s = observerWithOpponent(0, d, rel);
                SplittableRandom rng = new SplittableRandom(31);
                s.perceive(rng);
                assertFalse(s.mem.seenNow(AWAY_DEF), "distance " + d + ", bearing " + rel);
                assertEquals(next, rng.nextLong(), "distance " + d + ", bearing " + rel);
            }
        }
    }

    @Test
    @DisplayName("beyond the view range nothing is seen; near the limit some are missed; well inside none")
    void rangeAndMisses() {
        Scene probe = observerWithOpponent(0, 10, 0);
        double range = probe.me().viewRange;
        assertTrue(range >= 40 && range <= 70, "Flair view range 40-70 m, was " + range);
        SplittableRandom rng = new SplittableRandom(5);
        int trials = 400;

        Scene beyond = observerWithOpponent(0, range + 0.5, 0);
        Scene nearLimit = observerWithOpponent(0, 0.97 * range, 10);
        Scene inside = observerWithOpponent(0, 0.5 * range, -30);
        Scene justInside = observerWithOpponent(0, 0.78 * range, 50);
        int beyondSeen = 0;
        int limitMissed = 0;
        int insideMissed = 0;
        for (int k = 0; k < trials; k++) {
            if (beyond.perceive(rng).mem.seenNow(AWAY_DEF)) {
                beyondSeen++;
            }
            if (!nearLimit.perceive(rng).mem.seenNow(AWAY_DEF)) {
                limitMissed++;
            }
            if (!inside.perceive(rng).mem.seenNow(AWAY_DEF)) {
                insideMissed++;
            }
            if (!justInside.perceive(rng).mem.seenNow(AWAY_DEF)) {
                insideMissed++;
            }
        }
        assertEquals(0, beyondSeen, "seen beyond the view range");
        assertTrue(limitMissed > trials / 10, "near the limit some are missed: " + limitMissed + "/" + trials);
        assertTrue(limitMissed < trials - trials / 10, "near the limit most are not all missed: " + limitMissed);
        assertEquals(0, insideMissed, "missed well inside the range");
    }

    @Test
    @DisplayName("position noise grows with distance: mean error at 40 m clearly larger than at 5 m")
    void noiseGrowsWithDistance() {
        Scene near = observerWithOpponent(0, 5, 10);
        Scene far = observerWithOpponent(0, 40, 10);
        assertTrue(40 < Sensors.MISS_FROM * far.me().viewRange, "precondition: 40 m is not in the miss band");
        SplittableRandom rng = new SplittableRandom(77);
        int trials = 2000;
        double nearSum = 0;
        double farSum = 0;
        Player nearOpp = near.match.player(AWAY_DEF);
        Player farOpp = far.match.player(AWAY_DEF);
        for (int k = 0; k < trials; k++) {
            near.perceive(rng);
            far.perceive(rng);
            assertTrue(near.mem.seenNow(AWAY_DEF) && far.mem.seenNow(AWAY_DEF), "both seen, trial " + k);
            nearSum += Math.hypot(near.mem.x(AWAY_DEF) - nearOpp.x, near.mem.y(AWAY_DEF) - nearOpp.y);
            farSum += Math.hypot(far.mem.x(AWAY_DEF) - farOpp.x, far.mem.y(AWAY_DEF) - farOpp.y);
        }
        double nearMean = nearSum / trials;
        double farMean = farSum / trials;
        assertTrue(nearMean > 0, "sightings carry noise");
        assertTrue(farMean > 3 * nearMean, "mean error at 40 m " + farMean + " vs at 5 m " + nearMean);
    }

    @Test
    @DisplayName("the ball is sensed by the same rules as players")
    void ballSensedLikePlayers() {
        Scene s = new Scene(HOME_MID).place(-20, 0, 0).parkOthers();
        double r = s.match.ballParameters().radius();
        SplittableRandom rng = new SplittableRandom(6);
        s.match.placeBall(-10, 5, r, 0, 0, 0); // 11.2 m, +26.6 deg
        assertEquals(Memory.LEFT, s.perceive(rng).mem.sensor(Memory.BALL));
        s.match.placeBall(-30, 0, r, 0, 0, 0); // 10 m behind
        assertEquals(Memory.NOT_SEEN, s.perceive(rng).mem.sensor(Memory.BALL));
        s.match.placeBall(-23, 0, r, 0, 0, 0); // 3 m behind
        assertEquals(Memory.AROUND, s.perceive(rng).mem.sensor(Memory.BALL));
        Ball b = s.match.ball();
        assertTrue(Math.hypot(s.mem.x(Memory.BALL) - b.x, s.mem.y(Memory.BALL) - b.y) < 1.0);
    }
}
