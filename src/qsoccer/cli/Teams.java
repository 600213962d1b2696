package qsoccer.cli;

import java.nio.file.Files;
import java.nio.file.Path;

import qsoccer.io.BadInputException;
import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;
import qsoccer.policy.RulePolicy;

/** Turns command-line words into team sheets and policies. */
final class Teams {
    private Teams() {}

    /** The sheet given by an option, or the shipped default of that side. */
    static TeamSheet sheet(Options o, String option, boolean home) {
        if (!o.has(option)) {
            return home ? TeamSheet.defaultHome() : TeamSheet.defaultAway();
        }
        return TeamSheet.load(Path.of(o.string(option, "")));
    }

    /**
     * Fills the 11 policies of one side from a word: {@code rule}, {@code random}, or a model
     * folder. Every keeper plays by the rules (thesis 1.2: the goalkeeper is not trained).
     */
    static void fill(Policy[] all, int first, TeamSheet sheet, String option, String word) {
        Policy outfield;
        switch (word) {
            case "rule" -> outfield = new RulePolicy();
            case "random" -> outfield = new RandomPolicy();
            default -> {
                Path dir = Path.of(word);
                if (!Files.isDirectory(dir)) {
                    throw new BadInputException("--" + option + ": expected rule, random or a model folder, got \""
                            + word + "\"");
                }
                throw new BadInputException("--" + option + ": " + word
                        + " is not a model folder (no manifest.properties)");
            }
        }
        Policy keeper = new RulePolicy();
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            all[first + k] = sheet.players().get(k).role() == Role.GK ? keeper : outfield;
        }
    }
}
