package qsoccer.replay;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

import qsoccer.action.Action;
import qsoccer.io.AtomicFiles;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Side;
import qsoccer.match.Skill;
import qsoccer.match.TeamSheet;

/** Encodes a {@link Replay} as a {@code .qsr} file (layout in {@code package-info.java}). */
public final class ReplayWriter {
    private ReplayWriter() {}

    /** Writes a replay to a file atomically (temporary sibling, then rename). */
    public static void write(Replay r, Path file) {
        byte[] bytes = encode(r);
        AtomicFiles.writeBytes(file, out -> out.write(bytes));
    }

    /** The whole file as bytes: header, then the deflated body. */
    public static byte[] encode(Replay r) {
        byte[] raw = body(r);
        ByteArrayOutputStream packed = new ByteArrayOutputStream(raw.length / 4 + 64);
        Deflater deflater = new Deflater(ReplayFormat.DEFLATE_LEVEL);
        try (DeflaterOutputStream z = new DeflaterOutputStream(packed, deflater, 1 << 16)) {
            z.write(raw);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } finally {
            deflater.end();
        }
        byte[] body = packed.toByteArray();
        CRC32 crc = new CRC32();
        crc.update(body);
        ByteArrayOutputStream file = new ByteArrayOutputStream(ReplayFormat.HEADER_BYTES + body.length);
        try (DataOutputStream out = new DataOutputStream(file)) {
            out.write(ReplayFormat.MAGIC);
            out.writeInt(ReplayFormat.VERSION);
            out.writeInt(body.length);
            out.writeInt(raw.length);
            out.writeInt((int) crc.getValue());
            out.write(body);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return file.toByteArray();
    }

    /** The uncompressed body. */
    static byte[] body(Replay r) {
        Replay.Columns c = r.columns();
        ByteSink out = new ByteSink(c.frames() * ReplayFormat.CHANNELS + c.decisions() * 8 + 4096);
        meta(out, r.info());
        frames(out, c);
        events(out, c, r.info().dt());
        decisions(out, c);
        out.i32(ReplayFormat.END_MARK);
        return out.toArray();
    }

    private static void meta(ByteSink out, MatchInfo info) {
        out.i64(info.seed());
        out.f64(info.minutes());
        out.f64(info.dt());
        out.i32(info.frameInterval());
        for (Side side : Side.values()) {
            TeamSheet t = info.sheet(side);
            out.string(t.name());
            out.u8(t.players().size());
            for (int k = 0; k < t.players().size(); k++) {
                PlayerSheet p = t.players().get(k);
                out.u8(p.number());
                out.string(p.name());
                out.string(p.role().code());
                for (Skill s : Skill.values()) {
                    out.u8(p.skills().get(s));
                }
                out.string(info.policies().get(Match.first(side) + k));
            }
        }
        EventType[] types = EventType.values();
        out.u8(types.length);
        for (EventType t : types) {
            out.string(t.name());
        }
    }

    private static void frames(ByteSink out, Replay.Columns c) {
        int n = c.frames();
        out.i32(n);
        out.u16(ReplayFormat.CHANNELS);
        int prev = 0;
        for (int f = 0; f < n; f++) {
            out.varint(c.ticks()[f] - prev);
            prev = c.ticks()[f];
        }
        // Channel by channel, each value as its error against a prediction from the frames before
        // it: small numbers that take one varint byte and that deflate packs further.
        short[] d = c.data();
        for (int ch = 0; ch < ReplayFormat.CHANNELS; ch++) {
            boolean moving = ReplayFormat.predictsMotion(ch);
            short p1 = 0;
            short p2 = 0;
            for (int f = 0; f < n; f++) {
                short v = d[f * ReplayFormat.CHANNELS + ch];
                out.varint((short) (v - ReplayFormat.predict(moving, f, p1, p2)));
                p2 = p1;
                p1 = v;
            }
        }
    }

    private static void events(ByteSink out, Replay.Columns c, double dt) {
        out.i32(c.events().size());
        for (MatchEvent e : c.events()) {
            out.i32((int) Math.round(e.time() / dt));
            out.u8(e.type().ordinal());
            out.u8(e.side() == null ? -1 : e.side().ordinal());
            out.u8(e.player());
            out.u8(e.other());
            out.u8(e.actionId());
            out.u8(e.success() ? 1 : 0);
        }
    }

    /**
     * Decisions player by player (each player's inputs change little from one decision to the
     * next, so their XOR with the previous ones is mostly zero bytes); the reader restores the
     * match's order, which is by time and then by player index.
     */
    private static void decisions(ByteSink out, Replay.Columns c) {
        int n = c.decisions();
        out.i32(n);
        int[][] mine = new int[Match.PLAYERS][];
        int[] count = new int[Match.PLAYERS];
        for (int k = 0; k < n; k++) {
            count[c.decisionPlayer()[k]]++;
        }
        for (int p = 0; p < Match.PLAYERS; p++) {
            mine[p] = new int[count[p]];
            count[p] = 0;
        }
        for (int k = 0; k < n; k++) {
            int p = c.decisionPlayer()[k];
            mine[p][count[p]++] = k;
        }
        for (int p = 0; p < Match.PLAYERS; p++) {
            int[] ks = mine[p];
            out.i32(ks.length);
            int prev = 0;
            for (int k : ks) {
                out.varint(c.decisionTick()[k] - prev);
                prev = c.decisionTick()[k];
            }
            long last = 0;
            for (int k : ks) {
                long x = c.decisionInputs()[k] ^ last;
                last = c.decisionInputs()[k];
                for (int b = ReplayFormat.INPUT_BYTES - 1; b >= 0; b--) {
                    out.u8((int) (x >>> (8 * b)));
                }
            }
            for (int k : ks) {
                out.u8(c.decisionAction()[k]);
            }
            for (int k : ks) {
                out.u8(c.decisionScores()[k] >= 0 ? 1 : 0);
            }
            for (int k : ks) {
                int o = c.decisionScores()[k];
                if (o >= 0) {
                    for (int j = 0; j < Action.COUNT; j++) {
                        out.f32(c.scores()[o + j]);
                    }
                }
            }
        }
    }
}
