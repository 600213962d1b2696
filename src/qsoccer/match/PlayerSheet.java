package qsoccer.match;

import java.util.Objects;

/** One row of a team sheet: shirt number, name, role and skills. */
public record PlayerSheet(int number, String name, Role role, Skills skills) {
    /** Lowest shirt number. */
    public static final int MIN_NUMBER = 1;
    /** Highest shirt number. */
    public static final int MAX_NUMBER = 99;

    /** Checks the invariants; user files are checked earlier, with better messages, by TeamSheetReader. */
    public PlayerSheet {
        if (number < MIN_NUMBER || number > MAX_NUMBER) {
            throw new IllegalArgumentException("shirt number must be 1-99, got " + number);
        }
        Objects.requireNonNull(name, "name");
        if (name.isBlank()) {
            throw new IllegalArgumentException("name is empty");
        }
        Objects.requireNonNull(role, "role");
        Objects.requireNonNull(skills, "skills");
    }
}
