package qsoccer.learn;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import qsoccer.io.BadInputException;

/**
 * A learning-technique variant: the thesis's three switches. Presets: {@code proposed}
 * (decompose + transfer + network), {@code decomposition}, {@code transfer}, {@code plain}.
 *
 * @param decompose role-based goal decomposition of the rewards (thesis Figure 5-1)
 * @param transfer  knowledge transfer between same-role learners after each match
 * @param network   the 35-35-28 network as the brain (else greedy on the Q table)
 */
public record Variant(boolean decompose, boolean transfer, boolean network) {
    public static final Variant PROPOSED = new Variant(true, true, true);
    public static final Variant DECOMPOSITION = new Variant(true, false, false);
    public static final Variant TRANSFER = new Variant(false, true, false);
    public static final Variant PLAIN = new Variant(false, false, false);

    /** The preset name, or the switches joined by '+' (e.g. {@code decompose+network}); "plain" for none. */
    public String name() {
        if (equals(PROPOSED)) {
            return "proposed";
        }
        if (equals(DECOMPOSITION)) {
            return "decomposition";
        }
        if (equals(TRANSFER)) {
            return "transfer";
        }
        if (equals(PLAIN)) {
            return "plain";
        }
        List<String> parts = new ArrayList<>();
        if (decompose) {
            parts.add("decompose");
        }
        if (transfer) {
            parts.add("transfer");
        }
        if (network) {
            parts.add("network");
        }
        return String.join("+", parts);
    }

    /** All 8 combinations of the switches, presets first. */
    public static List<Variant> all() {
        List<Variant> v = new ArrayList<>(List.of(PROPOSED, DECOMPOSITION, TRANSFER, PLAIN));
        for (int m = 0; m < 8; m++) {
            Variant x = new Variant((m & 1) != 0, (m & 2) != 0, (m & 4) != 0);
            if (!v.contains(x)) {
                v.add(x);
            }
        }
        return v;
    }

    /**
     * Parses a preset name or switches joined by '+' ({@code decompose}, {@code transfer},
     * {@code network}, in any order).
     */
    public static Variant parse(String word) {
        String w = word.trim().toLowerCase(Locale.ROOT);
        switch (w) {
            case "proposed":
                return PROPOSED;
            case "decomposition":
                return DECOMPOSITION;
            case "transfer":
                return TRANSFER;
            case "plain":
                return PLAIN;
            default:
                break;
        }
        boolean d = false;
        boolean t = false;
        boolean n = false;
        for (String part : w.split("\\+", -1)) {
            if ((part.equals("decompose") && d) || (part.equals("transfer") && t) || (part.equals("network") && n)) {
                throw new BadInputException("variant \"" + word + "\" names " + part + " twice");
            }
            switch (part) {
                case "decompose" -> d = true;
                case "transfer" -> t = true;
                case "network" -> n = true;
                default -> throw new BadInputException("unknown variant \"" + word
                        + "\": expected proposed, decomposition, transfer, plain, or switches decompose+transfer+network");
            }
        }
        return new Variant(d, t, n);
    }
}
