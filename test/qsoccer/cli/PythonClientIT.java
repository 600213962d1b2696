package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/**
 * The example client shipped in {@code data/examples} (shown whole in the README), run as
 * printed where {@code python3} is on the path: a 10-minute match to the final whistle.
 */
class PythonClientIT {
    static final Path CLIENT = Path.of("data/examples/random_client.py");

    private static boolean onPath(String program) {
        String path = System.getenv("PATH");
        if (path == null) {
            return false;
        }
        for (String dir : path.split(File.pathSeparator)) {
            if (!dir.isEmpty() && Files.isExecutable(Path.of(dir, program))) {
                return true;
            }
        }
        return false;
    }

    @Test
    void playsAMatchToTheFinalWhistle() throws Exception {
        assumeTrue(onPath("python3"), "python3 is not on the path");
        ProcessBuilder pb = new ProcessBuilder("python3", CLIENT.toString());
        // The client starts "java -jar target/qsoccer.jar serve": the java that runs the tests.
        pb.environment().put("PATH", Path.of(System.getProperty("java.home"), "bin") + File.pathSeparator + System.getenv("PATH"));
        Path out = Files.createTempFile("client", ".out");
        Path err = Files.createTempFile("client", ".err");
        try {
            Process p = pb.redirectOutput(out.toFile()).redirectError(err.toFile()).start();
            assertTrue(p.waitFor(300, TimeUnit.SECONDS), "timed out");
            String stderr = Files.readString(err, StandardCharsets.UTF_8);
            assertEquals(0, p.exitValue(), stderr);
            assertEquals("", stderr);
            List<String> lines = Files.readAllLines(out, StandardCharsets.UTF_8);
            assertEquals(2, lines.size(), lines.toString());
            assertTrue(lines.get(0).matches("\\d+ decisions, rewards -?\\d+"), lines.get(0));
            int decisions = Integer.parseInt(lines.get(0).split(" ")[0]);
            assertTrue(decisions > 10_000, "a 10-minute match of ten players: " + decisions);
            assertTrue(lines.get(1).matches("home \\d+ - \\d+ away"), lines.get(1));
        } finally {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
        }
    }

    @Test
    void isAboutFortyLines() throws Exception {
        long lines = Files.readAllLines(CLIENT).size();
        assertTrue(lines >= 30 && lines <= 50, "lines " + lines);
    }
}
