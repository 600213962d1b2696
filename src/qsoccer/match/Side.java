package qsoccer.match;

/** The two teams; the home side attacks +x for the whole match, the away side -x. */
public enum Side {
    HOME(1), AWAY(-1);

    private final int attackSign;

    Side(int attackSign) {
        this.attackSign = attackSign;
    }

    /** +1 if this side attacks toward +x, -1 otherwise; multiplies world x and y into the own frame. */
    public int attackSign() {
        return attackSign;
    }

    /** The other side. */
    public Side opponent() {
        return this == HOME ? AWAY : HOME;
    }

    /** "home" or "away", as the trace and the stat lines write it. */
    public String label() {
        return this == HOME ? "home" : "away";
    }
}
