package qsoccer.policy;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;

import qsoccer.action.Action;

/**
 * An ordered list of expert rules for one role, written as a football person reads them:
 * {@code when(...).unless(...).play(action)}.
 */
public final class RuleTable {
    private final String role;
    private final List<Rule> rules = new ArrayList<>();
    private final Rule[] array;

    private RuleTable(String role, List<Rule> rules) {
        this.role = role;
        this.rules.addAll(rules);
        this.array = rules.toArray(new Rule[0]);
    }

    /** The role the table is for. */
    public String role() {
        return role;
    }

    /** The rules in priority order. */
    public List<Rule> rules() {
        return Collections.unmodifiableList(rules);
    }

    /**
     * The first rule whose inputs match, whose action is legal and whose chance comes up, or -1.
     * The stream is drawn from only for rules with a chance below 1.
     */
    public int firstFiring(long inputs, int legalMask, SplittableRandom rng) {
        for (int i = 0; i < array.length; i++) {
            Rule r = array[i];
            if (r.matches(inputs) && Action.inMask(legalMask, r.action())
                    && (r.chance() >= 1.0 || rng.nextDouble() < r.chance())) {
                return i;
            }
        }
        return -1;
    }

    /** The rule at a position. */
    public Rule rule(int i) {
        return array[i];
    }

    /** Starts a table. */
    static Builder forRole(String role) {
        return new Builder(role);
    }

    /** Builds a table rule by rule. */
    static final class Builder {
        private final String role;
        private final List<Rule> rules = new ArrayList<>();
        private long when;
        private long unless;
        private double chance = 1.0;

        Builder(String role) {
            this.role = role;
        }

        Builder when(int... inputs) {
            when = Rule.inputs(inputs);
            return this;
        }

        Builder unless(int... inputs) {
            unless = Rule.inputs(inputs);
            return this;
        }

        /** The next rule fires only this often when its inputs match. */
        Builder sometimes(double p) {
            chance = p;
            return this;
        }

        Builder play(String name, Action a) {
            rules.add(new Rule(name, when, unless, a.id(), chance));
            when = 0;
            unless = 0;
            chance = 1.0;
            return this;
        }

        RuleTable build() {
            return new RuleTable(role, rules);
        }
    }
}
