package qsoccer.bench;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import qsoccer.io.Json;

/**
 * A client of {@code serve} for measuring it: runs the command in a process of its own, as a
 * user's program would, and plays matches through its pipes with random legal actions for all
 * ten home outfielders, each response read with the project's JSON reader.
 */
public final class ServeClient implements AutoCloseable {
    private final Process process;
    private final BufferedWriter in;
    private final BufferedReader out;
    private final SplittableRandom rng = new SplittableRandom(1);
    private final StringBuilder request = new StringBuilder(256);

    /** Starts {@code serve} in a new JVM from this one's class path. */
    public ServeClient() {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        // The command is named, not imported: the client drives it from outside, as a user's program.
        cmd.add("qsoccer.cli.Main");
        cmd.add("serve");
        cmd.add("--quiet");
        try {
            process = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        in = new BufferedWriter(new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8));
        out = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
    }

    /** One request line and its answer, parsed. */
    @SuppressWarnings("unchecked")
    private Map<String, Object> ask(CharSequence line) {
        try {
            in.append(line).append('\n');
            in.flush();
            String answer = out.readLine();
            if (answer == null) {
                throw new IllegalStateException("serve ended without an answer");
            }
            Map<String, Object> m = (Map<String, Object>) Json.parse(answer);
            if (m.containsKey("error")) {
                throw new IllegalStateException("serve: " + m.get("error"));
            }
            return m;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Plays one match of {@code minutes} on {@code seed} to the final whistle, choosing a random
     * legal action for every player asked; returns the number of decisions made.
     */
    @SuppressWarnings("unchecked")
    public long playMatch(long seed, double minutes) {
        Map<String, Object> obs = ask("{\"cmd\":\"reset\",\"seed\":" + seed + ",\"minutes\":" + minutes + "}");
        long decisions = 0;
        while (obs.get("done") != Boolean.TRUE) {
            Map<String, Object> decide = (Map<String, Object>) obs.get("decide");
            request.setLength(0);
            request.append("{\"cmd\":\"step\",\"actions\":{");
            boolean first = true;
            for (Map.Entry<String, Object> e : decide.entrySet()) {
                List<Object> legal = (List<Object>) ((Map<String, Object>) e.getValue()).get("legal");
                Object action = legal.get(rng.nextInt(legal.size()));
                request.append(first ? "\"" : ",\"").append(e.getKey()).append("\":").append(action);
                first = false;
                decisions++;
            }
            request.append("}}");
            obs = ask(request);
        }
        return decisions;
    }

    /**
     * The CPU time the serve process has used so far, all its threads (the compiler's too), in
     * ns, or -1 where the system does not tell.
     */
    public long serverCpuNanos() {
        return process.info().totalCpuDuration().map(java.time.Duration::toNanos).orElse(-1L);
    }

    /** Closes the session and waits for the process to end. */
    @Override
    public void close() {
        try {
            ask("{\"cmd\":\"close\"}");
            in.close();
            if (!process.waitFor(30, TimeUnit.SECONDS)) {
                process.destroy();
            }
        } catch (IOException e) {
            process.destroy();
        } catch (InterruptedException e) {
            process.destroy();
            Thread.currentThread().interrupt();
        }
    }
}
