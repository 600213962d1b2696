package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/** The field areas of SPEC "The 35-input encoder" (inputs 13-25) in the own frame, at and around their borders. */
class ZonesTest {

    @Test
    @DisplayName("penalty areas: 16.5 m deep, 40.32 m wide, at x' = -55 (own) and +55 (opponent)")
    void penaltyAreas() {
        assertTrue(Zones.inOwnPenaltyArea(-55, 0));
        assertTrue(Zones.inOwnPenaltyArea(-38.6, 20.1));
        assertTrue(Zones.inOwnPenaltyArea(-38.6, -20.1));
        assertFalse(Zones.inOwnPenaltyArea(-38.4, 0));
        assertFalse(Zones.inOwnPenaltyArea(-50, 20.3));
        assertFalse(Zones.inOwnPenaltyArea(45, 0));
        assertTrue(Zones.inOpponentPenaltyArea(55, 0));
        assertTrue(Zones.inOpponentPenaltyArea(38.6, -20.1));
        assertFalse(Zones.inOpponentPenaltyArea(38.4, 0));
        assertFalse(Zones.inOpponentPenaltyArea(50, -20.3));
        assertFalse(Zones.inOpponentPenaltyArea(-45, 0));
    }

    @Test
    @DisplayName("long-shot areas: 16.5-30 m from the goal line, |y'| <= 20.16")
    void longShotAreas() {
        assertTrue(Zones.inOwnLongShotArea(-38.4, 0)); // 16.6 m
        assertTrue(Zones.inOwnLongShotArea(-25.1, 20.1)); // 29.9 m
        assertFalse(Zones.inOwnLongShotArea(-38.6, 0)); // 16.4 m: penalty area
        assertFalse(Zones.inOwnLongShotArea(-24.9, 0)); // 30.1 m
        assertFalse(Zones.inOwnLongShotArea(-30, 20.3));
        assertTrue(Zones.inOpponentLongShotArea(38.4, 0));
        assertTrue(Zones.inOpponentLongShotArea(25.1, -20.1));
        assertFalse(Zones.inOpponentLongShotArea(38.6, 0));
        assertFalse(Zones.inOpponentLongShotArea(24.9, 0));
        assertFalse(Zones.inOpponentLongShotArea(-30, 0));
    }

    @Test
    @DisplayName("wing |y'| > 20.16; centering area = wing with x' > 30; centre |y'| <= 12.5")
    void wingCenteringCentre() {
        assertTrue(Zones.inWing(20.2));
        assertTrue(Zones.inWing(-20.2));
        assertFalse(Zones.inWing(20.1));
        assertFalse(Zones.inWing(0));
        assertTrue(Zones.inCenteringArea(30.1, 25));
        assertTrue(Zones.inCenteringArea(50, -25));
        assertFalse(Zones.inCenteringArea(29.9, 25));
        assertFalse(Zones.inCenteringArea(40, 20));
        assertFalse(Zones.inCenteringArea(-40, 25));
        assertTrue(Zones.inCentre(12.5));
        assertTrue(Zones.inCentre(-12.4));
        assertFalse(Zones.inCentre(12.6));
        assertFalse(Zones.inCentre(-30));
    }

    @Test
    @DisplayName("thirds: x' < -18.33 defensive, x' > 18.33 attacking, midfield between")
    void thirds() {
        assertEquals(0, Zones.third(-55));
        assertEquals(0, Zones.third(-18.34));
        assertEquals(1, Zones.third(-18.32));
        assertEquals(1, Zones.third(0));
        assertEquals(1, Zones.third(18.32));
        assertEquals(2, Zones.third(18.34));
        assertEquals(2, Zones.third(55));
        assertEquals(110.0 / 6, Zones.THIRD, 1e-12);
    }
}
