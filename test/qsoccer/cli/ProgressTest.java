package qsoccer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;

import org.junit.jupiter.api.Test;

/** Progress on a clock the test moves: a terminal line, or whole lines at milestones and a steady pace; and the interruption line. */
class ProgressTest {
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    private final PrintStream err = new PrintStream(bytes, true, StandardCharsets.UTF_8);
    private long now = 5_000_000_000L; // any start: only differences count

    private Progress progress(Progress.Mode mode) {
        return new Progress(err, mode, () -> now, false, 80);
    }

    private void advance(double seconds) {
        now += (long) (seconds * 1e9);
    }

    private String text() {
        return bytes.toString(StandardCharsets.UTF_8);
    }

    private List<String> lines() {
        return text().lines().toList();
    }

    @Test
    void aLogGetsALinePerMilestoneAndAtLeastEveryThirtySeconds() {
        Progress p = progress(Progress.Mode.LINES);
        advance(2);
        p.show("a: block 1/10, training", 0.01);
        assertEquals("", text(), "work under way: no line before its steady one is due");
        advance(8);
        p.milestone("a: block 1/10, evaluated", 0.02);
        assertEquals(List.of("progress: 2% done, 10 s elapsed, time left not known yet: a: block 1/10, evaluated"),
                lines());
        advance(20);
        p.tick();
        assertEquals(1, lines().size(), "20 s after a line: none yet");
        advance(10);
        p.tick();
        assertEquals(2, lines().size(), "30 s after a line: one, milestone or not");
        assertEquals("progress: 2% done, 40 s elapsed, time left not known yet: a: block 1/10, evaluated",
                lines().get(1));
        advance(29);
        p.show("a: block 2/10, training", 0.03);
        assertEquals(2, lines().size());
        advance(1);
        p.show("a: block 2/10, training", 0.04);
        assertEquals(3, lines().size(), "a report that finds the steady line due prints it");
        assertTrue(lines().get(2).startsWith("progress: 4% done, 1 min 10 s elapsed, time left not known yet"),
                lines().get(2));
        p.done();
        advance(100);
        p.tick();
        p.milestone("late", 0.5);
        assertEquals(3, lines().size(), "nothing after done");
    }

    @Test
    void theTimeLeftIsEstimatedOnlyOnceFivePercentIsDoneByThePaceSinceTheFirstReport() {
        Progress p = progress(Progress.Mode.LINES);
        // Ten seconds of loading, then a first unit (a resumed run may jump to 40 % here).
        advance(10);
        p.milestone("first", 0.40);
        assertTrue(lines().get(0).contains("time left not known yet"), lines().get(0));
        advance(30);
        p.milestone("second", 0.44);
        assertTrue(lines().get(1).contains("time left not known yet"), "4 % since the first report: " + lines().get(1));
        assertTrue(Double.isNaN(p.secondsLeft()));
        advance(10);
        p.milestone("third", 0.50);
        // 10 % in 40 s since the first report: the half left takes 200 s.
        assertEquals(200, p.secondsLeft(), 1e-9);
        assertEquals("progress: 50% done, 50 s elapsed, about 3 min 20 s left: third", lines().get(2));
        advance(50);
        p.milestone("all", 1.0);
        assertEquals("progress: 100% done, 1 min 40 s elapsed, finishing: all", lines().get(3));
    }

    @Test
    void aTerminalGetsOneLineRedrawnInPlaceAndClearedAtTheEnd() {
        Progress p = progress(Progress.Mode.TERMINAL);
        advance(3);
        p.show("train plain: match 1/40", 0.025);
        assertEquals("\r  2% | 0:03 elapsed, estimating... | train plain: match 1/40", text());
        bytes.reset();
        advance(0.5);
        p.tick();
        assertEquals("", text(), "redrawn once a second, no more");
        advance(0.5);
        p.tick();
        assertEquals("\r  2% | 0:04 elapsed, estimating... | train plain: match 1/40", text(), "the clock moves");
        bytes.reset();
        advance(60);
        p.milestone("train plain: match 3/40", 0.085);
        // 6 % in 61 s since the first report: 91.5 % takes 930 s more.
        // (Two blanks over the end of the longer line before.)
        assertEquals("\r  8% | 1:04 elapsed, ~15:30 left | train plain: match 3/40  ", text());
        bytes.reset();
        p.show("x".repeat(200), 0.1);
        String drawn = text();
        assertEquals(79, drawn.length() - 1, "no wider than the terminal, so it cannot wrap: " + drawn);
        assertTrue(drawn.endsWith("~"), drawn);
        bytes.reset();
        p.show("short", 0.1);
        assertEquals(80, text().length(), "a shorter line blanks the rest of the longer one");
        int shortLine = text().stripTrailing().length() - 1;
        bytes.reset();
        p.done();
        assertEquals("\r" + " ".repeat(shortLine) + "\r", text(), "the last line blanked");
    }

    @Test
    void theHeartbeatThreadKeepsThePaceWithoutReports() throws InterruptedException {
        java.util.concurrent.atomic.AtomicLong clock = new java.util.concurrent.atomic.AtomicLong();
        Progress p = new Progress(err, Progress.Mode.LINES, clock::get, true, 80);
        p.show("loading a large model", 0);
        clock.addAndGet(31_000_000_000L);
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (text().isEmpty() && System.nanoTime() < deadline) {
            Thread.sleep(50); // the thread looks once a second
        }
        p.done();
        assertEquals("progress: 0% done, 31 s elapsed, time left not known yet: loading a large model\n",
                text().replace("\r\n", "\n"));
    }

    @Test
    void quietShowsNothing() {
        Progress p = progress(Progress.Mode.OFF);
        assertFalse(p.on());
        p.show("a", 0.5);
        p.milestone("b", 0.6);
        advance(100);
        p.tick();
        p.done();
        assertEquals("", text());
    }

    @Test
    void anInterruptionEndsTheLineAndSaysWhatIsSavedAndNotAfterANormalEnd() {
        Progress p = progress(Progress.Mode.TERMINAL);
        p.onInterrupt("interrupted: first message");
        p.onInterrupt("interrupted: saved, run again to resume");
        Thread hook = p.hook();
        assertNotNull(hook);
        advance(1);
        p.show("work", 0.1);
        bytes.reset();
        p.interrupted();
        assertEquals("\ninterrupted: saved, run again to resume\n", text().replace("\r\n", "\n"));
        bytes.reset();
        p.show("more", 0.2);
        p.milestone("more", 0.3);
        assertEquals("", text(), "nothing after the interruption's line");
        p.done();
        assertFalse(Runtime.getRuntime().removeShutdownHook(hook), "the hook is gone once done");

        // A run that ends normally removes its hook: nothing is printed then.
        bytes.reset();
        Progress q = progress(Progress.Mode.LINES);
        q.onInterrupt("interrupted: never shown");
        Thread h = q.hook();
        q.milestone("work", 1);
        q.done();
        q.interrupted();
        assertFalse(text().contains("interrupted"), text());
        assertFalse(Runtime.getRuntime().removeShutdownHook(h));
    }

    @Test
    void quietStillSaysWhatAnInterruptionLeaves() {
        Progress p = progress(Progress.Mode.OFF);
        p.onInterrupt("interrupted: nothing saved");
        p.show("work", 0.5);
        p.interrupted();
        p.done();
        assertEquals("interrupted: nothing saved\n", text().replace("\r\n", "\n"));
    }

    @Test
    void durationsInWordsAndAsAClock() {
        assertEquals("0 s", Progress.duration(0.2));
        assertEquals("59 s", Progress.duration(59.4));
        assertEquals("1 min 00 s", Progress.duration(59.6));
        assertEquals("2 min 10 s", Progress.duration(130));
        assertEquals("1 h 03 min", Progress.duration(3780));
        assertEquals("0:07", Progress.clock(7));
        assertEquals("3:40", Progress.clock(220));
        assertEquals("1:03:00", Progress.clock(3780));
    }
}
