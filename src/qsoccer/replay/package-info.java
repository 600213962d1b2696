/**
 * Recording matches and playing them back: the {@link qsoccer.replay.Recorder} (a listener on the
 * simulation), the in-memory {@link qsoccer.replay.Replay}, the {@code .qsr} file format
 * ({@link qsoccer.replay.ReplayWriter}, {@link qsoccer.replay.ReplayReader}), the CSV export, and
 * the live match feed ({@link qsoccer.replay.LiveMatch}) the viewer watches.
 *
 * <h2>The {@code .qsr} replay format, version 1</h2>
 *
 * <p>All numbers are big-endian. A file is a 20-byte header followed by a body compressed with
 * zlib ({@code java.util.zip.Deflater}, level 6):
 *
 * <pre>
 * offset size field
 *  0     4    magic, the ASCII bytes "QSRP"
 *  4     4    format version (int), 1; a reader refuses a version newer than its own
 *  8     4    N: length of the compressed body in bytes (int); the file is exactly 20 + N bytes
 * 12     4    U: length of the body once inflated (int), at most 1 GiB
 * 16     4    CRC32 of the N compressed body bytes (int)
 * 20     N    the body, zlib-compressed
 * </pre>
 *
 * <p>Only the magic and the version are fixed forever; everything after them may change with the
 * version. In the body, {@code str} is an unsigned 16-bit byte count then that many UTF-8 bytes,
 * and {@code var} is a signed zigzag varint (7 bits a byte, low bits first, high bit set on every
 * byte but the last; at most 5 bytes). The body of version 1:
 *
 * <pre>
 * META
 *   long   seed
 *   double minutes (simulated, two halves)
 *   double dt, the simulation step in seconds (0.05)
 *   int    frame interval: a frame was kept every this many steps (2: every 0.1 s)
 *   2 x team, home then away:
 *     str  team name
 *     byte players (11)
 *     11 x { byte shirt number; str name; str role (GK, DEF, MID, ATT);
 *            23 bytes skills 1-20 in thesis Table 4-2 order; str policy name (rule, random...) }
 *   byte   T, then T x str: event type names; an event's type is an index into this list
 * FRAMES
 *   int    F, the number of frames (at least 1)
 *   short  C, channels per frame (94)
 *   F x var  frame step numbers: the first, then differences (match time = step x dt)
 *   C x F x var  channel by channel, all frames of channel 0 first: each value minus its
 *            prediction, in 16-bit wrapping arithmetic. Positions and headings are predicted from
 *            the two frames before (p1 + (p1 - p2); p1 for the second frame, 0 for the first),
 *            everything else by the frame before (0 for the first).
 *   channels: 0 flags (bit 0: a kick-off happened since the frame before, so a viewer must not
 *            interpolate across it); 1-3 ball x, y, z; 4-5 home and away goals;
 *            6 + 4i .. 9 + 4i for player i (0-10 home, 11-21 away, in sheet order):
 *            x, y, heading, current action id (0 none, else 1-28).
 *            Positions are centimetres (x: +-57 m covers the nets; z is the ball centre's height),
 *            headings are binary angles, 65536 to the turn, counter-clockwise from +x.
 * EVENTS
 *   int    E, then E x { int step; byte type index; byte side (-1 none, 0 home, 1 away);
 *          byte player (-1 none, else 0-21); byte other player (-1 none); byte action id (0 none);
 *          byte success (0/1) }, in match order: kick-offs, controls, passes, completed passes,
 *          shots, saves, tackles, goals, half and full time (see qsoccer.match.EventType).
 * DECISIONS
 *   int    D, the number of decisions
 *   22 x, player by player:
 *     int  n, his decisions
 *     n x var   their step numbers: the first, then differences
 *     n x 5 bytes  the 35 inputs (input k at bit k-1 of a 40-bit number, high byte first),
 *                  each XOR the player's previous inputs (0 before the first)
 *     n x byte  the chosen action id, 1-28
 *     n x byte  1 when the policy left scores (network outputs or Q values), else 0
 *     s x 28 float  the scores of those decisions, action 1 first (NaN where none), s = the 1s above
 *   A decision's legal actions are not stored: they follow from input 3 (I have ball). The match
 *   decides in time order and, within a step, in player order, which the reader restores.
 * int      0x51454E44, ASCII "QEND"
 * </pre>
 *
 * <p>A frame is taken after every second step and after the last one, plus one at the start:
 * {@code F = steps / 2 + 1} for a match of an even number of steps. A 90-minute rule-vs-rule
 * match is about 3 MB and loads in a few tenths of a second.
 *
 * <p>Errors: the reader refuses an empty or missing file, a wrong magic, a newer version, a file
 * shorter or longer than its header says, a checksum mismatch, a body that does not inflate to
 * its length, and any count or value the rest of the file cannot hold, each with one line that
 * names the file.
 */
package qsoccer.replay;
