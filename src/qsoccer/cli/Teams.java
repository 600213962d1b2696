package qsoccer.cli;

import java.nio.file.Files;
import java.nio.file.Path;

import qsoccer.io.BadInputException;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.ModelFolder;
import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.MatchSeries;

/** Turns command-line words into team sheets and policies. */
final class Teams {
    private Teams() {}

    /** The sheet given by an option, or the shipped default of that side. */
    static TeamSheet sheet(Options o, String option, boolean home) {
        if (!o.has(option)) {
            return home ? TeamSheet.defaultHome() : TeamSheet.defaultAway();
        }
        String file = o.string(option, "");
        if (file.isBlank()) {
            throw new BadInputException("--" + option + ": empty file name");
        }
        return TeamSheet.load(Options.path("--" + option, file));
    }

    /**
     * Fills the 11 policies of one side from a word: a built-in team ({@code random}, {@code rule}
     * or {@code rule:LEVEL}) or a model folder. Every keeper plays by the rules (thesis 1.2: the
     * goalkeeper is not trained).
     */
    static void fill(Policy[] all, int first, TeamSheet sheet, String option, String word) {
        if (Lineups.isWord(word)) {
            fillWord(all, first, sheet, spec(option, word));
            return;
        }
        LearningTeam team = ModelFolder.load(modelFolder(option, word), sheet);
        // Explain: a replay or the viewer can show the outputs behind each choice.
        System.arraycopy(team.policies(0, true), 0, all, first, Match.TEAM_SIZE);
    }

    /**
     * A side for a series of matches from a word, a built-in team or a model folder (greedy, no
     * learning): fresh policies for each match, since a network keeps scratch state and matches
     * run in parallel.
     */
    static MatchSeries.Lineup lineup(String option, String word, TeamSheet sheet) {
        if (Lineups.isWord(word)) {
            String spec = spec(option, word);
            return i -> Lineups.side(spec, sheet);
        }
        LearningTeam team = ModelFolder.load(modelFolder(option, word), sheet);
        return i -> team.policies(0, false);
    }

    /** The model folder a word names, refused in one line when it is neither a team spec nor a folder. */
    private static Path modelFolder(String option, String word) {
        Path dir = word.isBlank() ? null : Options.path("--" + option, word);
        if (dir == null || !Files.isDirectory(dir)) {
            throw new BadInputException("--" + option + ": expected " + Lineups.FORMS + ", or a model folder; got \""
                    + word + "\"");
        }
        return dir;
    }

    /** Fills one side with a built-in team (keeper: rule); the word must be a valid spec. */
    static void fillWord(Policy[] all, int first, TeamSheet sheet, String word) {
        System.arraycopy(Lineups.side(word, sheet), 0, all, first, Match.TEAM_SIZE);
    }

    /**
     * The canonical built-in team spec an option gives ({@code rule:hard} is {@code rule}),
     * refusing a bad one in one line that names the option and the accepted forms.
     */
    static String spec(String option, String word) {
        try {
            return Lineups.canonical(word);
        } catch (BadInputException e) {
            throw new BadInputException("--" + option + ": " + e.getMessage());
        }
    }
}
