package qsoccer.cli;

/** Makes AWT draw without a display, for the commands that only write pictures. */
final class Headless {
    private Headless() {}

    /**
     * Before anything touches AWT: pictures must be drawn without a display, even where DISPLAY
     * names one that is gone (AWT would throw an error, not an exception). A value the user set
     * stands, and a JVM that already asked keeps its answer; that is harmless.
     */
    static void ensure() {
        if (System.getProperty("java.awt.headless") == null) {
            System.setProperty("java.awt.headless", "true");
        }
    }
}
