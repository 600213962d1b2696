package qsoccer.view;

import java.awt.Color;

import qsoccer.match.Role;
import qsoccer.match.Side;

/** The viewer's colours, in one place so that the painters and the inspector agree. */
final class Palette {
    private Palette() {}

    static final Color BACKGROUND = new Color(0x1d, 0x2b, 0x1f);
    static final Color GRASS = new Color(0x3a, 0x8a, 0x3e);
    static final Color GRASS_STRIPE = new Color(0x36, 0x80, 0x3a);
    static final Color LINE = new Color(255, 255, 255, 225);
    static final Color NET = new Color(235, 235, 235, 150);
    static final Color HOME = new Color(0xd6, 0x33, 0x2e);
    static final Color HOME_KEEPER = new Color(0xf0, 0x9a, 0x1a);
    static final Color AWAY = new Color(0x27, 0x62, 0xd9);
    static final Color AWAY_KEEPER = new Color(0x1f, 0xb5, 0xa8);
    static final Color SHIRT_TEXT = Color.WHITE;
    static final Color BALL = Color.WHITE;
    static final Color SHADOW = new Color(0, 0, 0, 90);
    static final Color SELECTION = new Color(0xff, 0xe0, 0x40);
    static final Color SCOREBOARD = new Color(0x10, 0x18, 0x12);
    static final Color TEXT = new Color(0xee, 0xee, 0xee);
    static final Color DIM_TEXT = new Color(0xa8, 0xb4, 0xaa);

    // Zones, translucent so the game stays readable through them.
    static final Color ZONE_PENALTY = new Color(230, 60, 60, 70);
    static final Color ZONE_LONG_SHOT = new Color(255, 160, 40, 70);
    static final Color ZONE_WING = new Color(80, 150, 255, 55);
    static final Color ZONE_CENTERING = new Color(170, 90, 255, 75);
    static final Color ZONE_CENTRE = new Color(255, 240, 90, 45);
    static final Color ZONE_THIRD = new Color(255, 255, 255, 170);

    // The three view sectors and the around-sense of the selected player.
    static final Color SENSOR_LEFT = new Color(120, 255, 140, 60);
    static final Color SENSOR_CENTRE = new Color(255, 245, 120, 70);
    static final Color SENSOR_RIGHT = new Color(110, 220, 255, 60);
    static final Color SENSOR_EDGE = new Color(255, 255, 255, 140);

    /** The shirt colour of a player. */
    static Color shirt(Side side, Role role) {
        if (side == Side.HOME) {
            return role == Role.GK ? HOME_KEEPER : HOME;
        }
        return role == Role.GK ? AWAY_KEEPER : AWAY;
    }

    /** The team colour. */
    static Color team(Side side) {
        return side == Side.HOME ? HOME : AWAY;
    }

    /** An HTML colour code. */
    static String hex(Color c) {
        return String.format("#%02x%02x%02x", c.getRed(), c.getGreen(), c.getBlue());
    }
}
