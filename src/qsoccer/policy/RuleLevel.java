package qsoccer.policy;

import qsoccer.io.BadInputException;

/**
 * A strength of the rule-based team: the share of its outfield decisions that are replaced by a
 * uniformly random legal action (keepers always keep the rules). {@code hard} is the full team.
 *
 * <p>The named levels were calibrated once by measurement against the full team (200 ten-minute
 * matches each, the README's table) and are fixed here; they were not tuned to any learner.
 */
public record RuleLevel(double noise) {
    /** The full rule team: {@code rule}, {@code rule:hard} and {@code rule:0} are the same team. */
    public static final RuleLevel HARD = new RuleLevel(0);
    /** Loses to the full team by about half a goal per ten-minute match. */
    public static final RuleLevel MEDIUM = new RuleLevel(0.55);
    /** Loses to the full team by about one and a half goals or more per ten-minute match. */
    public static final RuleLevel EASY = new RuleLevel(0.8);

    /** The accepted forms, for messages. */
    public static final String FORMS = "rule, rule:easy, rule:medium, rule:hard or rule:P with P a share in [0, 1]";

    public RuleLevel {
        if (!(noise >= 0 && noise <= 1)) {
            throw new IllegalArgumentException("noise must be in [0, 1]: " + noise);
        }
    }

    /** Whether a word is meant as a rule team (so that it is parsed as a level, not taken for a folder). */
    public static boolean isSpec(String word) {
        return word.equals("rule") || word.startsWith("rule:");
    }

    /**
     * The level of {@code rule} or {@code rule:LEVEL}.
     *
     * @throws BadInputException for any other word, naming the accepted forms
     */
    public static RuleLevel parse(String word) {
        if (word.equals("rule")) {
            return HARD;
        }
        String level = word.startsWith("rule:") ? word.substring(5) : null;
        if (level != null) {
            switch (level) {
                case "easy":
                    return EASY;
                case "medium":
                    return MEDIUM;
                case "hard":
                    return HARD;
                default:
                    // Plain decimals only: no hex, no exponent, no sign other than a leading minus.
                    if (level.matches("-?(\\d+(\\.\\d*)?|\\.\\d+)")) {
                        double p = Double.parseDouble(level);
                        if (p >= 0 && p <= 1) {
                            return new RuleLevel(p + 0.0);
                        }
                    }
            }
        }
        throw new BadInputException("expected " + FORMS + ", got \"" + word + "\"");
    }

    /**
     * The canonical spec, which traces, replays and results record: {@code rule} for the full team
     * (so that {@code rule:hard} and {@code rule:0} leave the very bytes {@code rule} does), the
     * level's name for a named level, else {@code rule:P}.
     */
    public String spec() {
        if (noise == 0) {
            return "rule";
        }
        if (noise == EASY.noise) {
            return "rule:easy";
        }
        if (noise == MEDIUM.noise) {
            return "rule:medium";
        }
        // Plain digits, as parse reads them back (Double.toString writes 1.0E-4).
        return "rule:" + java.math.BigDecimal.valueOf(noise).stripTrailingZeros().toPlainString();
    }

    /** The outfield policy of this level: the rule policy itself for the full team. */
    public Policy outfieldPolicy() {
        // A random legal action with probability noise, drawn from the player's own stream.
        return noise == 0 ? new RulePolicy() : new ExplorePolicy(new RulePolicy(), noise, noise, spec());
    }
}
