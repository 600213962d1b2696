package qsoccer.policy;

import qsoccer.io.BadInputException;
import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;

/**
 * The 11 policies of a side that plays by a built-in team spec, {@code random} or {@code rule}
 * at a level ({@code rule:easy} ...; see {@link RuleLevel}); keepers always by the full rules.
 */
public final class Lineups {
    private Lineups() {}

    /** The accepted specs, for messages. */
    public static final String FORMS = "random, " + RuleLevel.FORMS;

    /** Whether a word is meant as a built-in team (rather than a model folder); it may still be a bad spec. */
    public static boolean isWord(String word) {
        return word.equals("random") || RuleLevel.isSpec(word);
    }

    /**
     * The canonical name of a built-in team spec: {@code random}, or the rule level's
     * {@link RuleLevel#spec}.
     *
     * @throws BadInputException if the word is no such spec
     */
    public static String canonical(String word) {
        if (word.equals("random")) {
            return word;
        }
        try {
            return RuleLevel.parse(word).spec();
        } catch (BadInputException e) {
            throw new BadInputException("expected " + FORMS + ", got \"" + word + "\"");
        }
    }

    /** The side's policies in sheet order. */
    public static Policy[] side(String word, TeamSheet sheet) {
        if (!isWord(word)) {
            throw new IllegalArgumentException("not a built-in team: " + word);
        }
        Policy[] p = new Policy[Match.TEAM_SIZE];
        Policy outfield = word.equals("random") ? new RandomPolicy() : RuleLevel.parse(word).outfieldPolicy();
        Policy keeper = new RulePolicy();
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            p[k] = sheet.players().get(k).role() == Role.GK ? keeper : outfield;
        }
        return p;
    }
}
