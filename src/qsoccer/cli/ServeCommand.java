package qsoccer.cli;

import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Set;

import qsoccer.io.Messages;

/**
 * {@code serve}: a JSON-lines protocol on standard input and output through which another
 * program (a learner in Python, say) decides for home players, one request and one response a
 * line.
 */
final class ServeCommand implements Command {
    /** A request line longer than this is refused (and read to its end), not held in memory. */
    static final int MAX_LINE = 1 << 20;

    @Override
    public String name() {
        return "serve";
    }

    @Override
    public String summary() {
        return "let another program decide for home players (JSON lines on stdin/stdout)";
    }

    @Override
    public String help() {
        return """
            usage: serve

            Lets another program decide for home players. It reads requests on standard
            input, one JSON object a line, and answers each with one line of JSON on
            standard output; nothing else is written there (messages go to standard
            error). {"cmd":"close"} or the end of input ends it, with exit code 0.
            Blank lines are no requests and get no answer.

            Requests (every field but cmd may be left out; defaults as shown):
              {"cmd":"reset","seed":1,"minutes":10,"control":[2,3,4,5,6,7,8,9,10,11],
               "home":"rule","away":"rule","rewards":"decomposed"}
                  A new match (one under way is abandoned). control: the home shirt numbers
                  the client decides for (outfielders; the keeper always plays by the
                  rules; default all ten). home: the policy of the other home players,
                  away: the opponents' (rule, rule:easy, rule:medium, rule:P, random or a
                  model folder, as match --home takes them). rewards: "decomposed" or "goal" (below). Also
                  "replay":"F.qsr" to record the match (written at the final whistle,
                  not if the match is abandoned before; view, render and export open
                  it, and the viewer names the controlled players' policy client), and
                  "home_sheet"/"away_sheet":"F.csv" for other team sheets. Answer: the
                  first observation.
              {"cmd":"step","actions":{"7":16,"9":20}}
                  One action id (1-28, thesis Table 4-3) for each player in the last
                  observation's decide, no more, no fewer; the match plays on until one
                  or more controlled players must decide again, or to the final
                  whistle. Answer: the next observation.
              {"cmd":"close"}
                  Answer {"closed":true}, then exit.

            An observation:
              {"time":12.35,"score":[0,1],"done":false,
               "decide":{"7":{"inputs":"10100...","legal":[1,2,...,13,19,23,...,28]}},
               "rewards":{"7":90},"events":[{"t":12.30,"type":"pass","side":"home",
               "player":"home-7","other":"home-9","action":16}]}
              time      the match clock in seconds, always two decimals
              score     [home goals, away goals]
              done      true at the final whistle; decide is then empty
              decide    the controlled players who must choose now (several may in one
                        step), keyed by shirt number: his 35 inputs as the encoder gives
                        them (thesis Table 4-4, input 1 first) and his legal actions
              rewards   for each player in decide, what he earned since his previous
                        decision (0 at his first); at the final whistle, for every
                        controlled player, what he earned since his last. Each reward is
                        told once, when it happens (a kick's outcome too).
                        "decomposed" (thesis Figure 5-1, as training uses it, 0-100):
                        scoring 100 (defender 90), the ball into the penalty area 90
                        (midfielder 80), a completed pass 80 (midfielder, defender 90),
                        losing the ball 0, winning it 100, reaching one's zone without
                        the ball 90, and 100 to all when the team wins.
                        "goal" (qsoccer's): +1 to every controlled player when the home
                        side scores, -1 when it concedes; a match adds up to its goal
                        difference.
              events    what happened since the last answer, in order: kick_off, control,
                        pass, pass_completed, shot, save, tackle, goal, half_time,
                        full_time. t: when; side: the side credited (the scoring side of
                        a goal, own goals too; none at half and full time); player: who
                        acted (a goal's last toucher), other: a second player (a pass's
                        receiver, the carrier in a tackle, the shooter of a save or a
                        goal), both as export names them (home-7); action: the action id
                        of a kick or tackle; won: a tackle won; on_target: a saved shot
                        was on target.
              replay_error  only when the replay could not be written.

            A bad request (malformed JSON, an unknown command or field, a missing,
            unasked or illegal action, a reset with a bad policy or value) is answered
            with {"error":"..."} and changes nothing: the session goes on from where it
            was. The same requests give the same answers, byte for byte.
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of(), Set.of("quiet"));
        o.noPositional();
        if (!o.flag("quiet") && System.console() != null) {
            err.println("qsoccer serve: reading requests, one JSON object a line, such as {\"cmd\":\"reset\"}; "
                    + "{\"cmd\":\"close\"} or end of input ends (see serve --help)");
        }
        serve(new InputStreamReader(System.in, StandardCharsets.UTF_8), out);
        return 0;
    }

    /**
     * Answers the requests of {@code in} on {@code out} until a close request or the end of the
     * input, or until {@code out} cannot be written any more (the client has gone).
     */
    static void serve(Reader in, PrintStream out) {
        ServeSession session = new ServeSession();
        LineReader lines = new LineReader(in);
        StringBuilder line = new StringBuilder(256);
        Sender send = new Sender(out);
        while (!session.closed()) {
            int got;
            try {
                got = lines.next(line);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            if (got == LineReader.END) {
                return;
            }
            String response;
            if (got == LineReader.TOO_LONG) {
                response = ServeSession.error("a request line is longer than " + MAX_LINE + " characters");
            } else {
                try {
                    response = session.handle(line.toString());
                } catch (RuntimeException e) {
                    // A bug, not the request: say so on the protocol too, then stop (the match's state is unknown).
                    send.line(ServeSession.error(Messages.oneLine("internal error: " + e)));
                    throw e;
                }
            }
            if (response != null && !send.line(response)) {
                return;
            }
        }
    }

    /** Writes response lines, each flushed at once: the client waits for it. */
    private static final class Sender {
        private final PrintStream out;
        private byte[] bytes = new byte[8192];

        Sender(PrintStream out) {
            this.out = out;
        }

        /** Writes one line; false once the output cannot be written (the client has gone). */
        boolean line(String text) {
            int n = text.length();
            if (bytes.length < n + 1) {
                bytes = new byte[Math.max(n + 1, 2 * bytes.length)];
            }
            // Responses are ASCII (the JSON writer escapes the rest): a char is its byte.
            for (int i = 0; i < n; i++) {
                bytes[i] = (byte) text.charAt(i);
            }
            bytes[n] = '\n';
            out.write(bytes, 0, n + 1);
            out.flush();
            return !out.checkError();
        }
    }

    /** Reads lines of at most {@link #MAX_LINE} characters, without a line end (and a CR before it). */
    static final class LineReader {
        static final int END = -1;
        static final int LINE = 0;
        static final int TOO_LONG = 1;

        private final Reader in;
        private final char[] buf = new char[1 << 16];
        private int pos;
        private int len;

        LineReader(Reader in) {
            this.in = in;
        }

        /** Reads the next line into {@code line}: {@link #LINE}, {@link #TOO_LONG} (skipped), or {@link #END}. */
        int next(StringBuilder line) throws IOException {
            line.setLength(0);
            boolean any = false;
            boolean tooLong = false;
            while (true) {
                if (pos == len) {
                    len = in.read(buf, 0, buf.length);
                    pos = 0;
                    if (len <= 0) {
                        len = 0;
                        // A last line without its line end is a line all the same.
                        return any ? (tooLong ? TOO_LONG : LINE) : END;
                    }
                }
                any = true;
                int start = pos;
                while (pos < len && buf[pos] != '\n') {
                    pos++;
                }
                if (!tooLong) {
                    line.append(buf, start, pos - start);
                    if (line.length() > MAX_LINE) {
                        tooLong = true;
                        line.setLength(0);
                    }
                }
                if (pos < len) {
                    pos++;
                    int n = line.length();
                    if (n > 0 && line.charAt(n - 1) == '\r') {
                        line.setLength(n - 1);
                    }
                    return tooLong ? TOO_LONG : LINE;
                }
            }
        }
    }
}
