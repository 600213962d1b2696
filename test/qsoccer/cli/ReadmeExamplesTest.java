package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The README's literal examples of output are what the commands print: an engine change that alters them fails here. */
class ReadmeExamplesTest {
    @TempDir
    Path tmp;

    private static String readme() throws IOException {
        return Files.readString(Path.of("README.md"), StandardCharsets.UTF_8);
    }

    @Test
    void theMatchExampleIsWhatMatchPrints() throws IOException {
        Matcher m = Pattern.compile("```\\n\\$ java -jar target/qsoccer\\.jar (match [^\\n]*)\\n(.*?)```", Pattern.DOTALL)
                .matcher(readme());
        assertTrue(m.find(), "the README shows a match and its output");
        CliRunner r = CliRunner.run(m.group(1).split(" "));
        assertEquals(0, r.code, r.err);
        assertEquals(m.group(2), r.out, "README's output of `" + m.group(1) + "`");
    }

    @Test
    void theTraceExampleRowIsInTheTraceItNames() throws IOException {
        Matcher m = Pattern.compile("`(\\d+\\.\\d\\d,(?:home|away),\\d+,[A-Z]+,[01]{35},\\d+,\\w+)` \\(from `match --seed (\\d+) --trace`\\)")
                .matcher(readme());
        assertTrue(m.find(), "the README shows a trace row and where it comes from");
        Path trace = tmp.resolve("t.csv");
        CliRunner r = CliRunner.run("match", "--seed", m.group(2), "--trace", trace.toString());
        assertEquals(0, r.code, r.err);
        assertTrue(Files.readAllLines(trace, StandardCharsets.UTF_8).contains(m.group(1)), m.group(1));
    }
}
