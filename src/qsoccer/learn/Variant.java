package qsoccer.learn;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import qsoccer.io.BadInputException;

/**
 * A learning-technique variant: the thesis's three switches, and qsoccer's extensions beyond the
 * thesis (each a named switch that composes with the others). Thesis presets: {@code proposed}
 * (decompose + transfer + network), {@code decomposition}, {@code transfer}, {@code plain};
 * qsoccer's preset {@code enhanced} is the best measured combination of the extensions.
 *
 * @param decompose role-based goal decomposition of the rewards (thesis Figure 5-1)
 * @param transfer  knowledge transfer between same-role learners after each match
 * @param network   the 35-35-28 network as the brain (else greedy on the Q table)
 * @param observe   the learners also learn from the opponents' decisions (qsoccer's)
 * @param evidence  the evidence-aware choice rule in the training set, the table policy and the
 *                  chain's next-state value (qsoccer's; see {@link qsoccer.knowledge.ActionChoice})
 * @param credit    goal credit along the possession and a cost for conceding (qsoccer's; see {@link GoalCredit})
 * @param explore   exploration where decisions matter: more with the ball, little without (qsoccer's)
 * @param teacher   with observe and evidence: the evidence rule's incumbent is the action the
 *                  opponents were seen to take most often in the state (qsoccer's)
 */
public record Variant(boolean decompose, boolean transfer, boolean network, boolean observe, boolean evidence,
                      boolean credit, boolean explore, boolean teacher) {
    public static final Variant PROPOSED = new Variant(true, true, true);
    public static final Variant DECOMPOSITION = new Variant(true, false, false);
    public static final Variant TRANSFER = new Variant(false, true, false);
    public static final Variant PLAIN = new Variant(false, false, false);
    /** qsoccer's best measured combination (see the README's "Learning that wins"). */
    public static final Variant ENHANCED = new Variant(true, true, true, true, true, false, false, true);

    /** The training matches {@code enhanced} was measured with: {@code train}'s default for it. */
    public static final int ENHANCED_MATCHES = 60;

    /** The switch names in the order {@link #name()} joins them. */
    public static final List<String> SWITCHES = List.of("decompose", "transfer", "network", "observe", "evidence",
            "credit", "explore", "teacher");

    /** A variant of the thesis's three switches only. */
    public Variant(boolean decompose, boolean transfer, boolean network) {
        this(decompose, transfer, network, false, false, false, false, false);
    }

    /** Whether the variant uses only the thesis's switches. */
    public boolean thesisOnly() {
        return !observe && !evidence && !credit && !explore && !teacher;
    }

    /** Whether switch {@code name} (one of {@link #SWITCHES}) is on. */
    public boolean has(String name) {
        return switch (name) {
            case "decompose" -> decompose;
            case "transfer" -> transfer;
            case "network" -> network;
            case "observe" -> observe;
            case "evidence" -> evidence;
            case "credit" -> credit;
            case "explore" -> explore;
            case "teacher" -> teacher;
            default -> throw new IllegalArgumentException("no switch " + name);
        };
    }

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
        if (equals(ENHANCED)) {
            return "enhanced";
        }
        List<String> parts = new ArrayList<>();
        for (String s : SWITCHES) {
            if (has(s)) {
                parts.add(s);
            }
        }
        return String.join("+", parts);
    }

    /** All 8 combinations of the thesis's switches, presets first. */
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

    /** The variant with the switches of {@code mask} on, bit i for {@code SWITCHES.get(i)}. */
    private static Variant ofMask(int m) {
        return new Variant((m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0, (m & 16) != 0, (m & 32) != 0,
                (m & 64) != 0, (m & 128) != 0);
    }

    /**
     * Parses a preset name, or presets and switches joined by '+' in any order (e.g.
     * {@code decompose+transfer+network+observe}, or {@code proposed+credit}).
     */
    public static Variant parse(String word) {
        String w = word.trim().toLowerCase(Locale.ROOT);
        int mask = 0;
        for (String part : w.split("\\+", -1)) {
            int bits = bitsOf(part);
            if (bits < 0) {
                throw new BadInputException("unknown variant \"" + word
                        + "\": expected proposed, decomposition, transfer, plain, enhanced, or switches joined by '+' ("
                        + String.join(", ", SWITCHES) + ")");
            }
            if ((mask & bits) != 0) {
                throw new BadInputException("variant \"" + word + "\" names " + part + " twice");
            }
            mask |= bits;
        }
        return ofMask(mask);
    }

    /** The switch bits a word names (a switch or a preset), or -1. */
    private static int bitsOf(String part) {
        int i = SWITCHES.indexOf(part);
        if (i >= 0) {
            return 1 << i;
        }
        Variant preset = switch (part) {
            case "proposed" -> PROPOSED;
            case "decomposition" -> DECOMPOSITION;
            case "transfer" -> TRANSFER;
            case "plain" -> PLAIN;
            case "enhanced" -> ENHANCED;
            default -> null;
        };
        if (preset == null) {
            return -1;
        }
        int m = 0;
        for (int k = 0; k < SWITCHES.size(); k++) {
            if (preset.has(SWITCHES.get(k))) {
                m |= 1 << k;
            }
        }
        return m;
    }
}
