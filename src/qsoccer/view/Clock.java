package qsoccer.view;

import java.util.Locale;

import qsoccer.replay.MatchInfo;

/** How the viewer writes match time. */
public final class Clock {
    private Clock() {}

    /** Minutes and seconds of match time, e.g. {@code 07:05}. */
    public static String format(double seconds) {
        long s = (long) Math.floor(Math.max(0, seconds) + 1e-6);
        return String.format(Locale.ROOT, "%02d:%02d", s / 60, s % 60);
    }

    /**
     * Minutes, seconds and tenths, e.g. {@code 07:05.3}, for stepping frame by frame. Cut, not
     * rounded, as {@link #format} cuts the seconds, so the two clocks never disagree.
     */
    public static String precise(double seconds) {
        long d = (long) Math.floor(Math.max(0, seconds) * 10 + 1e-6);
        return String.format(Locale.ROOT, "%02d:%02d.%d", d / 600, d / 10 % 60, d % 10);
    }

    /** Which part of the match a time is in. */
    public static String period(MatchInfo info, double seconds) {
        if (seconds >= info.length() - 1e-6) {
            return "full time";
        }
        return seconds < info.halfLength() - 1e-6 ? "1st half" : "2nd half";
    }
}
