package qsoccer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/** The packages point one way: each uses only the packages below it in the README's layout. */
class LayeringTest {
    /** Bottom first, as in the README's Layout section. */
    static final List<String> ORDER = List.of("io", "geom", "physics", "match", "perception", "action", "policy",
            "sim", "nn", "knowledge", "learn", "experiment", "replay", "bench", "view", "cli");

    private static final Pattern USE = Pattern.compile("\\bqsoccer\\.([a-z]+)\\.");

    @Test
    void everyPackageUsesOnlyThoseBelowIt() throws IOException {
        Path root = Path.of("src", "qsoccer");
        List<String> found = new ArrayList<>();
        try (Stream<Path> dirs = Files.list(root)) {
            dirs.filter(Files::isDirectory).forEach(d -> found.add(d.getFileName().toString()));
        }
        assertEquals(new TreeSet<>(ORDER), new TreeSet<>(found), "every package has its place in the order");
        List<String> upward = new ArrayList<>();
        try (Stream<Path> files = Files.walk(root)) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                String pkg = root.relativize(f).getName(0).toString();
                int level = ORDER.indexOf(pkg);
                // Comments may name any package; code is what counts.
                String code = Files.readString(f).replaceAll("(?s)/\\*.*?\\*/", "").replaceAll("//[^\\n]*", "");
                Matcher m = USE.matcher(code);
                while (m.find()) {
                    String used = m.group(1);
                    if (!used.equals(pkg) && ORDER.indexOf(used) > level) {
                        upward.add(root.relativize(f) + " uses " + used);
                    }
                }
            }
        }
        assertTrue(upward.isEmpty(), "uses of a package above: " + upward);
    }
}
