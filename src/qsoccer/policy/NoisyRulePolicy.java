package qsoccer.policy;

/**
 * The rule-based team at a lower strength: each decision is, with probability {@code noise}, a
 * uniformly random legal action instead of the rules' choice. The draw comes from the deciding
 * player's own stream, so a match stays a function of its seed whatever the thread count.
 */
final class NoisyRulePolicy implements Policy {
    private final RulePolicy rules;
    private final double noise;
    private final String name;

    NoisyRulePolicy(RulePolicy rules, double noise, String name) {
        this.rules = rules;
        this.noise = noise;
        this.name = name;
    }

    @Override
    public int choose(Decision d) {
        if (d.rng.nextDouble() < noise) {
            d.hasScores = false;
            return RandomPolicy.pickUniform(d.legalMask, d.rng.nextInt(Integer.bitCount(d.legalMask)));
        }
        return rules.choose(d);
    }

    @Override
    public String name() {
        return name;
    }
}
