package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code serve} driven through its standard input and output by a client process, as a user's program drives it. */
class ServeIT {
    @TempDir
    Path tmp;

    /** The packaged jar's serve in a process of its own, and the client's ends of its pipes. */
    final class Server implements AutoCloseable {
        final Process process;
        final Writer in;
        final BufferedReader out;
        final Path err;

        Server(String... extra) throws IOException {
            List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-jar", Path.of("target/qsoccer.jar").toAbsolutePath().toString(), "serve"));
            cmd.addAll(List.of(extra));
            err = Files.createTempFile(tmp, "serve", ".err");
            process = new ProcessBuilder(cmd).directory(tmp.toFile()).redirectError(err.toFile()).start();
            in = new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8);
            out = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
        }

        /** Sends one request line; the answer line. */
        String ask(String request) {
            try {
                in.write(request + "\n");
                in.flush();
                return out.readLine();
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }

        /** Ends the input and waits: the exit code. */
        int end() throws IOException, InterruptedException {
            in.close();
            assertTrue(process.waitFor(60, TimeUnit.SECONDS), "serve ends with its input");
            return process.exitValue();
        }

        String stderr() throws IOException {
            return Files.readString(err);
        }

        @Override
        public void close() {
            process.destroyForcibly();
        }
    }

    private static final String RESET = "{\"cmd\":\"reset\",\"seed\":21,\"minutes\":2,\"away\":\"rule\"}";

    @Test
    void aWholeMatchTheSameTwiceAndEveryBadRequestRefusedWithoutHarm() {
        assertTimeoutPreemptively(Duration.ofSeconds(240), () -> {
            List<String> first;
            try (Server s = new Server()) {
                ServeScript.Played p = ServeScript.play(s::ask, RESET, 7, false, 1);
                first = p.answers();
                assertEquals(Boolean.TRUE, p.last().get("done"));
                assertTrue(first.size() > 500, "answers " + first.size());
                assertEquals("{\"closed\":true}", s.ask("{\"cmd\":\"close\"}"));
                assertEquals(0, s.end(), "close ends with exit code 0");
                assertEquals(null, s.out.readLine(), "nothing on stdout but the answers");
                assertEquals("", s.stderr());
            }
            try (Server s = new Server()) {
                assertEquals(first, ServeScript.play(s::ask, RESET, 7, false, 1).answers(), "byte for byte the same");
                assertEquals(0, s.end());
            }
            try (Server s = new Server()) {
                ServeScript.Played noisy = ServeScript.play(s::ask, RESET, 7, true, 40);
                assertEquals(first, noisy.answers(), "the bad requests changed nothing");
                assertTrue(noisy.errors().size() >= 12 * 10, "refusals " + noisy.errors().size());
                // After the final whistle a step is refused too, and the session still answers.
                Map<String, Object> e = ServeScript.parse(s.ask("{\"cmd\":\"step\",\"actions\":{\"7\":3}}"));
                assertTrue(((String) e.get("error")).startsWith("step: the match is over"), e.toString());
                assertTrue(s.ask(RESET).startsWith("{\"time\":0.00,"));
                assertEquals(0, s.end(), "the end of input ends with exit code 0");
                assertEquals("", s.stderr(), "no stack trace, no message");
            }
        });
    }

    @Test
    void aReplayOfAServedMatchOpensInTheReplayCommands() {
        assertTimeoutPreemptively(Duration.ofSeconds(120), () -> {
            try (Server s = new Server()) {
                ServeScript.play(s::ask, "{\"cmd\":\"reset\",\"seed\":2,\"minutes\":0.5,\"control\":[9],\"replay\":\"m.qsr\"}", 1,
                        false, 1);
                assertEquals(0, s.end());
            }
            assertTrue(Files.size(tmp.resolve("m.qsr")) > 1000);
            CliRunner r = CliRunner.run("export", tmp.resolve("m.qsr").toString(), "--csv", tmp.resolve("m.csv").toString());
            assertEquals(0, r.code, r.err);
            assertTrue(Files.readString(tmp.resolve("m.csv")).contains("home-9"));
        });
    }

    @Test
    void helpDocumentsTheProtocol() throws Exception {
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                Path.of("target/qsoccer.jar").toAbsolutePath().toString(), "serve", "--help").start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue());
        for (String s : new String[] {"{\"cmd\":\"reset\"", "{\"cmd\":\"step\",\"actions\":{\"7\":16,\"9\":20}}",
            "{\"cmd\":\"close\"}", "\"decide\"", "\"rewards\"", "\"events\"", "decomposed", "\"goal\"", "{\"error\":",
            "replay", "client"}) {
            assertTrue(out.contains(s), s + " in:\n" + out);
        }
    }
}
