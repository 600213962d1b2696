package qsoccer.replay;

import qsoccer.match.Match;

/**
 * The constants of the {@code .qsr} format: magic, version, header layout, frame channels and
 * fixed-point scales. The whole format is described in {@code package-info.java}.
 */
public final class ReplayFormat {
    private ReplayFormat() {}

    /** The first four bytes of every replay: ASCII {@code QSRP}. */
    static final byte[] MAGIC = {'Q', 'S', 'R', 'P'};
    /** The format version this build writes, and the newest it reads. */
    public static final int VERSION = 1;
    /** Magic, version, body length, inflated body length, CRC32: five 4-byte fields. */
    static final int HEADER_BYTES = 20;
    /** The ASCII {@code QEND} that closes the body, so a body cut short by a bug is caught. */
    static final int END_MARK = 0x51454E44;
    /** The largest inflated body this build will allocate (1 GiB). */
    static final int MAX_BODY = 1 << 30;
    /** Deflate cannot expand more than about 1032:1, so a larger claim is a corrupt header. */
    static final int MAX_INFLATE_RATIO = 1100;

    /** Deflate level: 6 packs within a few percent of 9 at a fraction of its time. */
    static final int DEFLATE_LEVEL = 6;
    /** The 35 inputs of a decision take 5 bytes. */
    static final int INPUT_BYTES = 5;

    /** A frame is kept every this many 0.05 s steps: every 0.1 s. */
    public static final int DEFAULT_FRAME_INTERVAL = 2;

    /** Positions are stored in centimetres, as 16-bit integers (the net reaches x = +-57 m). */
    static final double POSITION_SCALE = 100.0;
    /** Headings are stored as 16-bit binary angles: 65536 units per turn. */
    static final double HEADING_SCALE = 32768.0 / Math.PI;

    // Frame channels: 16-bit values, one set per frame.
    /** Bit 0: a kick-off happened since the previous frame (do not interpolate across it). */
    static final int FLAGS = 0;
    static final int BALL_X = 1;
    static final int BALL_Y = 2;
    static final int BALL_Z = 3;
    static final int HOME_GOALS = 4;
    static final int AWAY_GOALS = 5;
    /** Player i's channels start at PLAYER_BASE + PER_PLAYER * i: x, y, heading, action. */
    static final int PLAYER_BASE = 6;
    static final int PER_PLAYER = 4;
    static final int CHANNELS = PLAYER_BASE + PER_PLAYER * Match.PLAYERS;
    static final int FLAG_CUT = 1;

    /** Positions and headings change smoothly, so they are predicted from the last two frames. */
    static boolean predictsMotion(int channel) {
        return channel >= BALL_X && channel <= BALL_Z
                || channel >= PLAYER_BASE && (channel - PLAYER_BASE) % PER_PLAYER != 3;
    }

    /**
     * The value frame f of a channel is expected to have, from the two before it (16-bit wrapping):
     * the last value again for counters and ids, the last value plus the last change for motion.
     */
    static short predict(boolean moving, int f, short p1, short p2) {
        if (!moving || f < 2) {
            return p1;
        }
        return (short) (2 * p1 - p2);
    }

    /** Metres to the stored 16-bit centimetres, clamped so that a wild value cannot wrap. */
    static short position(double metres) {
        long v = Math.round(metres * POSITION_SCALE);
        return (short) Math.max(Short.MIN_VALUE, Math.min(Short.MAX_VALUE, v));
    }

    /** Radians to the stored 16-bit binary angle (wraps by design: pi and -pi are one angle). */
    static short heading(double radians) {
        return (short) Math.round(radians * HEADING_SCALE);
    }

    /** Stored centimetres back to metres. */
    static double metres(short v) {
        return v / POSITION_SCALE;
    }

    /** A stored binary angle back to radians in [-pi, pi). */
    static double radians(short v) {
        return v / HEADING_SCALE;
    }
}
