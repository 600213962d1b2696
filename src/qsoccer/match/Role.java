package qsoccer.match;

import java.util.Optional;

/** A player's position group on the team sheet. */
public enum Role {
    GK("goalkeeper"),
    DEF("defender"),
    MID("midfielder"),
    ATT("attacker");

    private final String label;

    Role(String label) {
        this.label = label;
    }

    /** The team-sheet code, e.g. {@code GK}. */
    public String code() {
        return name();
    }

    /** The lower-case English name, e.g. {@code goalkeeper}. */
    public String label() {
        return label;
    }

    /** The role with this exact code; throws IllegalArgumentException for anything else. */
    public static Role fromCode(String code) {
        return find(code).orElseThrow(() -> new IllegalArgumentException(
                "unknown role \"" + code + "\", expected " + expectedCodes()));
    }

    /** The role with this exact code, if there is one. */
    public static Optional<Role> find(String code) {
        for (Role r : values()) {
            if (r.code().equals(code)) {
                return Optional.of(r);
            }
        }
        return Optional.empty();
    }

    /** The codes as an English list, {@code GK, DEF, MID or ATT}, for error messages. */
    public static String expectedCodes() {
        Role[] all = values();
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < all.length; i++) {
            if (i > 0) {
                b.append(i == all.length - 1 ? " or " : ", ");
            }
            b.append(all[i].code());
        }
        return b.toString();
    }
}
