package qsoccer.replay;

import java.io.IOException;
import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.CRC32;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;

import qsoccer.action.Action;
import qsoccer.io.AtomicFiles;
import qsoccer.io.BadInputException;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.MatchEvent;
import qsoccer.match.PlayerSheet;
import qsoccer.match.Role;
import qsoccer.match.Side;
import qsoccer.match.Skill;
import qsoccer.match.Skills;
import qsoccer.match.TeamSheet;
import qsoccer.perception.Inputs;

/**
 * Loads a {@code .qsr} file into a {@link Replay}. Whatever is wrong with the file (missing,
 * empty, truncated, corrupted, another kind of file, a newer format) becomes one
 * {@link BadInputException} line that names the file and the problem; every length is checked
 * against the bytes really there before anything is allocated, so a bad file can neither hang
 * the reader nor exhaust memory.
 */
public final class ReplayReader {
    /** Files larger than this are refused before reading (a 90-minute match is a few MB). */
    static final long MAX_FILE = 1L << 30;

    private final String name;
    private ByteSource in;

    private ReplayReader(String name) {
        this.name = name;
    }

    /** Reads and checks a replay file. */
    public static Replay read(Path file) {
        String name = file.toString();
        byte[] bytes;
        try {
            if (Files.isDirectory(file)) {
                throw new BadInputException(name + ": is a folder, expected a .qsr replay file");
            }
            if (Files.exists(file) && !Files.isRegularFile(file)) {
                // A pipe or a device would block the read or never end.
                throw new BadInputException(name + ": not a regular file, expected a .qsr replay file");
            }
            long size = Files.size(file);
            if (size > MAX_FILE) {
                throw new BadInputException(name + ": " + size + " bytes is too large for a replay");
            }
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new BadInputException(name + ": no such file");
        } catch (AccessDeniedException e) {
            throw new BadInputException(name + ": cannot read it (permission denied)");
        } catch (IOException e) {
            throw new BadInputException(name + ": cannot read it: " + AtomicFiles.describe(e));
        } catch (OutOfMemoryError e) {
            throw new BadInputException(name + ": too large to load into memory");
        }
        return decode(bytes, name);
    }

    /** Decodes a whole replay file already in memory; {@code name} is used in messages. */
    public static Replay decode(byte[] file, String name) {
        ReplayReader r = new ReplayReader(name);
        try {
            return r.parse(file);
        } catch (BufferUnderflowException e) {
            throw r.bad("corrupted: the body ends in the middle of a record");
        } catch (IllegalArgumentException | IndexOutOfBoundsException e) {
            // A value the model refuses (a skill of 0, two keepers...): the bytes are wrong.
            throw r.bad("corrupted: " + e.getMessage());
        } catch (OutOfMemoryError e) {
            throw r.bad("too large to load into memory");
        }
    }

    private BadInputException bad(String problem) {
        return new BadInputException(name + ": " + problem);
    }

    private Replay parse(byte[] file) {
        if (file.length == 0) {
            throw bad("empty file, not a replay");
        }
        for (int i = 0; i < Math.min(4, file.length); i++) {
            if (file[i] != ReplayFormat.MAGIC[i]) {
                throw bad("not a qsoccer replay (it does not start with QSRP)");
            }
        }
        if (file.length < ReplayFormat.HEADER_BYTES) {
            throw bad("truncated: " + file.length + " bytes, shorter than the "
                    + ReplayFormat.HEADER_BYTES + "-byte header");
        }
        ByteBuffer h = ByteBuffer.wrap(file);
        h.position(4);
        int version = h.getInt();
        if (version > ReplayFormat.VERSION) {
            throw bad("replay format version " + version + " is newer than this qsoccer reads (up to "
                    + ReplayFormat.VERSION + "); use a newer qsoccer");
        }
        if (version < 1) {
            throw bad("corrupted header: format version " + version);
        }
        int packed = h.getInt();
        int raw = h.getInt();
        int crc = h.getInt();
        if (packed < 0 || raw < 0 || raw > ReplayFormat.MAX_BODY
                || (long) raw > (long) packed * ReplayFormat.MAX_INFLATE_RATIO + 1024) {
            throw bad("corrupted header: impossible body lengths");
        }
        long expected = (long) ReplayFormat.HEADER_BYTES + packed;
        if (file.length < expected) {
            throw bad("truncated: " + file.length + " bytes, the header promises " + expected);
        }
        if (file.length > expected) {
            throw bad("corrupted: " + (file.length - expected) + " unexpected bytes after the end");
        }
        CRC32 sum = new CRC32();
        sum.update(file, ReplayFormat.HEADER_BYTES, packed);
        if ((int) sum.getValue() != crc) {
            throw bad("corrupted: checksum mismatch (the file was damaged)");
        }
        in = new ByteSource(inflate(file, packed, raw));
        return body();
    }

    private byte[] inflate(byte[] file, int packed, int raw) {
        Inflater inf = new Inflater();
        try {
            inf.setInput(file, ReplayFormat.HEADER_BYTES, packed);
            byte[] out = new byte[raw];
            int n = 0;
            while (n < raw && !inf.finished()) {
                int k = inf.inflate(out, n, raw - n);
                if (k == 0 && (inf.needsInput() || inf.needsDictionary())) {
                    break;
                }
                n += k;
            }
            if (n == raw && !inf.finished()) {
                // The stream may still owe its end marker; a byte more means the lengths lie.
                n += inf.inflate(new byte[1]);
            }
            if (n != raw || !inf.finished()) {
                throw bad("corrupted: the body does not unpack to its recorded length");
            }
            return out;
        } catch (DataFormatException e) {
            throw bad("corrupted: the compressed body is damaged");
        } finally {
            inf.end();
        }
    }

    private Replay body() {
        MatchInfo info = meta();
        EventType[] types = eventTypes();
        // Every frame takes at least one varint byte per channel and one for its time.
        int frames = count("frames", 1 + ReplayFormat.CHANNELS);
        int channels = in.u16();
        if (channels != ReplayFormat.CHANNELS) {
            throw bad("corrupted: " + channels + " frame channels, version 1 has " + ReplayFormat.CHANNELS);
        }
        if (frames == 0) {
            throw bad("corrupted: no frames");
        }
        Replay r = new Replay(info, frames, 0);
        int[] ticks = new int[frames];
        int t = 0;
        for (int f = 0; f < frames; f++) {
            t += varint();
            if (t < 0 || f > 0 && t <= ticks[f - 1]) {
                throw bad("corrupted: frame times do not increase");
            }
            ticks[f] = t;
        }
        short[] data = new short[frames * ReplayFormat.CHANNELS];
        for (int ch = 0; ch < ReplayFormat.CHANNELS; ch++) {
            boolean moving = ReplayFormat.predictsMotion(ch);
            short p1 = 0;
            short p2 = 0;
            for (int f = 0; f < frames; f++) {
                short v = (short) (ReplayFormat.predict(moving, f, p1, p2) + varint());
                data[f * ReplayFormat.CHANNELS + ch] = v;
                p2 = p1;
                p1 = v;
            }
        }
        for (int f = 0; f < frames; f++) {
            for (int i = 0; i < Match.PLAYERS; i++) {
                int a = data[f * ReplayFormat.CHANNELS + ReplayFormat.PLAYER_BASE + ReplayFormat.PER_PLAYER * i + 3];
                if (a < 0 || a > Action.COUNT) {
                    throw bad("corrupted: action " + a + " in frame " + f);
                }
            }
        }
        r.loadFrames(frames, ticks, data);
        events(r, types, info.dt());
        decisions(r);
        if (in.i32() != ReplayFormat.END_MARK || in.remaining() > 0) {
            throw bad("corrupted: the body does not end where its records do");
        }
        r.finish();
        return r;
    }

    private MatchInfo meta() {
        long seed = in.i64();
        double minutes = in.f64();
        double dt = in.f64();
        int interval = in.i32();
        if (!(minutes > 0 && minutes <= 100_000) || !(dt > 0 && dt <= 1) || interval < 1) {
            throw bad("corrupted: impossible match length, time step or frame interval");
        }
        List<String> policies = new ArrayList<>(Match.PLAYERS);
        TeamSheet home = team(policies);
        TeamSheet away = team(policies);
        return new MatchInfo(seed, minutes, dt, interval, home, away, policies);
    }

    private TeamSheet team(List<String> policies) {
        String team = string();
        int n = in.u8();
        if (n != TeamSheet.SIZE) {
            throw bad("corrupted: a team of " + n + " players");
        }
        List<PlayerSheet> players = new ArrayList<>(n);
        for (int k = 0; k < n; k++) {
            int number = in.u8();
            String who = string();
            String code = string();
            Role role = Role.find(code).orElseThrow(() -> bad("corrupted: unknown role \"" + code + "\""));
            int[] skills = new int[Skill.COUNT];
            for (int s = 0; s < Skill.COUNT; s++) {
                skills[s] = in.s8();
            }
            players.add(new PlayerSheet(number, who, role, Skills.of(skills)));
            policies.add(string());
        }
        return new TeamSheet(team, players);
    }

    private EventType[] eventTypes() {
        int n = in.u8();
        EventType[] types = new EventType[n];
        for (int i = 0; i < n; i++) {
            String s = string();
            try {
                types[i] = EventType.valueOf(s);
            } catch (IllegalArgumentException e) {
                throw bad("unknown event type \"" + s + "\" (written by a newer qsoccer?)");
            }
        }
        return types;
    }

    private void events(Replay r, EventType[] types, double dt) {
        int n = count("events", 10);
        for (int k = 0; k < n; k++) {
            int tick = in.i32();
            int type = in.u8();
            int side = in.s8();
            int player = in.s8();
            int other = in.s8();
            int action = in.s8();
            int success = in.s8();
            if (tick < 0 || type >= types.length || side < -1 || side > 1 || player < -1
                    || player >= Match.PLAYERS || other < -1 || other >= Match.PLAYERS || action < 0
                    || action > Action.COUNT || (success & ~1) != 0) {
                throw bad("corrupted: event " + k + " is impossible");
            }
            Side s = side < 0 ? null : Side.values()[side];
            r.addEvent(new MatchEvent(tick * dt, types[type], s, player, other, action, success == 1));
        }
    }

    private void decisions(Replay r) {
        // At least 8 bytes each: a tick varint, 5 input bytes, the action and the score flag.
        int total = count("decisions", 1 + ReplayFormat.INPUT_BYTES + 2);
        int[][] ticks = new int[Match.PLAYERS][];
        long[][] inputs = new long[Match.PLAYERS][];
        byte[][] actions = new byte[Match.PLAYERS][];
        float[][] scores = new float[Match.PLAYERS][];
        int[][] scoreAt = new int[Match.PLAYERS][];
        int sum = 0;
        for (int p = 0; p < Match.PLAYERS; p++) {
            int n = count("decisions of one player", 1 + ReplayFormat.INPUT_BYTES + 2);
            sum += n;
            if (sum > total) {
                throw bad("corrupted: more decisions by player than in all");
            }
            ticks[p] = new int[n];
            int t = 0;
            for (int k = 0; k < n; k++) {
                t += varint();
                if (t < 0 || k > 0 && t <= ticks[p][k - 1]) {
                    throw bad("corrupted: decision times do not increase");
                }
                ticks[p][k] = t;
            }
            inputs[p] = new long[n];
            long last = 0;
            for (int k = 0; k < n; k++) {
                last ^= in.unsigned(ReplayFormat.INPUT_BYTES);
                if (last >>> Inputs.COUNT != 0) {
                    throw bad("corrupted: a decision has bits beyond input 35");
                }
                inputs[p][k] = last;
            }
            actions[p] = new byte[n];
            in.bytes(actions[p]);
            byte[] flags = new byte[n];
            in.bytes(flags);
            int scored = 0;
            scoreAt[p] = new int[n];
            for (int k = 0; k < n; k++) {
                if (actions[p][k] < 1 || actions[p][k] > Action.COUNT || (flags[k] & ~1) != 0) {
                    throw bad("corrupted: an impossible decision by player " + p);
                }
                scoreAt[p][k] = flags[k] == 1 ? Action.COUNT * scored++ : -1;
            }
            if ((long) scored * Action.COUNT * 4 > in.remaining()) {
                throw bad("corrupted: decision scores cannot fit in the bytes left");
            }
            scores[p] = new float[scored * Action.COUNT];
            for (int j = 0; j < scores[p].length; j++) {
                scores[p][j] = in.f32();
            }
        }
        if (sum != total) {
            throw bad("corrupted: " + total + " decisions announced, " + sum + " found");
        }
        // The match decides in time order and, within a step, in player order: merge back to it.
        int[] tick = new int[total];
        byte[] player = new byte[total];
        long[] in35 = new long[total];
        byte[] action = new byte[total];
        int[] at = new int[total];
        int scored = 0;
        for (int p = 0; p < Match.PLAYERS; p++) {
            scored += scores[p].length;
        }
        float[] all = new float[scored];
        int filled = 0;
        int[] next = new int[Match.PLAYERS];
        for (int k = 0; k < total; k++) {
            int best = -1;
            int bestTick = Integer.MAX_VALUE;
            for (int p = 0; p < Match.PLAYERS; p++) {
                if (next[p] < ticks[p].length && ticks[p][next[p]] < bestTick) {
                    bestTick = ticks[p][next[p]];
                    best = p;
                }
            }
            int j = next[best]++;
            tick[k] = bestTick;
            player[k] = (byte) best;
            in35[k] = inputs[best][j];
            action[k] = actions[best][j];
            int o = scoreAt[best][j];
            if (o < 0) {
                at[k] = -1;
            } else {
                System.arraycopy(scores[best], o, all, filled, Action.COUNT);
                at[k] = filled;
                filled += Action.COUNT;
            }
        }
        r.loadDecisions(total, tick, player, in35, action, at, all);
    }

    /** A zigzag varint of at most five bytes (see ByteSink). */
    private int varint() {
        return in.varint();
    }

    /** A record count, checked against the bytes left so that a damaged count cannot allocate gigabytes. */
    private int count(String what, int minBytesEach) {
        int n = in.i32();
        if (n < 0 || (long) n * minBytesEach > in.remaining()) {
            throw bad("corrupted: " + n + " " + what + " cannot fit in the " + in.remaining() + " bytes left");
        }
        return n;
    }

    private String string() {
        int n = in.u16();
        int at = in.skip(n);
        try {
            return StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(in.array(), at, n)).toString();
        } catch (CharacterCodingException e) {
            throw bad("corrupted: a name is not valid UTF-8");
        }
    }
}
