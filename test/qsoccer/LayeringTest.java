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

/**
 * The packages point one way: each uses only the packages before it in the README's layout list
 * (the lower layers).
 */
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
                // Comments and literals may name any package; code is what counts.
                String code = codeOnly(Files.readString(f));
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

    @Test
    void onlyCodeCounts() {
        assertEquals("a" + " ".repeat(9) + "b", codeOnly("a /* x */ b"));
        String src = "String s = \"data/*.csv\"; qsoccer.view.V v; // qsoccer.cli.X\nchar c = '\\''; String t = \"a\\\"qsoccer.bench.B\";";
        String code = codeOnly(src);
        assertTrue(code.contains("qsoccer.view.V"), code);
        assertTrue(!code.contains("qsoccer.cli") && !code.contains("qsoccer.bench") && !code.contains("*.csv"), code);
        assertEquals(src.length(), code.length());
    }

    /**
     * The source with comments and the contents of string, character and text-block literals
     * blanked out (same length, line ends kept), so that a {@code /*} inside a string starts no
     * comment and a package named in a literal or a comment is not counted as a use.
     */
    static String codeOnly(String src) {
        StringBuilder out = new StringBuilder(src.length());
        int n = src.length();
        int i = 0;
        while (i < n) {
            char c = src.charAt(i);
            char next = i + 1 < n ? src.charAt(i + 1) : '\0';
            if (c == '/' && next == '/') {
                while (i < n && src.charAt(i) != '\n') {
                    out.append(' ');
                    i++;
                }
            } else if (c == '/' && next == '*') {
                int end = src.indexOf("*/", i + 2);
                end = end < 0 ? n : end + 2;
                blank(src, i, end, out);
                i = end;
            } else if (src.startsWith("\"\"\"", i)) {
                int end = src.indexOf("\"\"\"", i + 3);
                while (end > 0 && src.charAt(end - 1) == '\\') {
                    end = src.indexOf("\"\"\"", end + 1);
                }
                end = end < 0 ? n : end + 3;
                blank(src, i, end, out);
                i = end;
            } else if (c == '"' || c == '\'') {
                int j = i + 1;
                while (j < n && src.charAt(j) != c && src.charAt(j) != '\n') {
                    j += src.charAt(j) == '\\' ? 2 : 1;
                }
                int end = Math.min(n, j + 1);
                blank(src, i, end, out);
                i = end;
            } else {
                out.append(c);
                i++;
            }
        }
        return out.toString();
    }

    private static void blank(String src, int from, int to, StringBuilder out) {
        for (int k = from; k < to; k++) {
            out.append(src.charAt(k) == '\n' ? '\n' : ' ');
        }
    }
}
