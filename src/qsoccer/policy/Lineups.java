package qsoccer.policy;

import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;

/** The 11 policies of a side that plays by one simple word, {@code rule} or {@code random}; keepers always by the rules. */
public final class Lineups {
    private Lineups() {}

    /** Whether a word names such a side. */
    public static boolean isWord(String word) {
        return word.equals("rule") || word.equals("random");
    }

    /** The side's policies in sheet order. */
    public static Policy[] side(String word, TeamSheet sheet) {
        if (!isWord(word)) {
            throw new IllegalArgumentException("not rule or random: " + word);
        }
        Policy[] p = new Policy[Match.TEAM_SIZE];
        Policy outfield = word.equals("rule") ? new RulePolicy() : new RandomPolicy();
        Policy keeper = new RulePolicy();
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            p[k] = sheet.players().get(k).role() == Role.GK ? keeper : outfield;
        }
        return p;
    }
}
