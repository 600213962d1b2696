package qsoccer.view;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.Side;
import qsoccer.replay.MatchInfo;

/**
 * What plays a team, in a few words for the scoreboard, from the policy names its outfield
 * players were recorded with (the keeper plays by the rules in every team, so he says nothing):
 * {@code learned network}, {@code learned table}, {@code rule}, {@code rule:easy},
 * {@code random}; a learner that explores says so.
 */
final class TeamLabels {
    private TeamLabels() {}

    /** The label of one side of a recorded match. */
    static String of(MatchInfo info, Side side) {
        List<String> names = new ArrayList<>();
        int first = Match.first(side);
        for (int k = 0; k < Match.TEAM_SIZE; k++) {
            if (info.player(first + k).role() != Role.GK) {
                names.add(info.policies().get(first + k));
            }
        }
        return of(names);
    }

    /**
     * The label of a team whose outfield players play these policies: the most common one, then
     * any others with their counts ({@code learned network + 2 random}: learners that had no
     * network yet play at random).
     */
    static String of(List<String> outfield) {
        Map<String, Integer> counts = new LinkedHashMap<>();
        for (String n : outfield) {
            counts.merge(n, 1, Integer::sum);
        }
        if (counts.isEmpty()) {
            return "";
        }
        List<Map.Entry<String, Integer>> byCount = new ArrayList<>(counts.entrySet());
        // Stable: of equal counts, the first player's policy first.
        byCount.sort((a, b) -> Integer.compare(b.getValue(), a.getValue()));
        StringBuilder b = new StringBuilder(describe(byCount.get(0).getKey()));
        for (int i = 1; i < byCount.size(); i++) {
            b.append(" + ").append(byCount.get(i).getValue()).append(' ').append(describe(byCount.get(i).getKey()));
        }
        return b.toString();
    }

    /** One policy name in words: a model's policies say that they were learned; the others are their own words. */
    static String describe(String policy) {
        if (policy.startsWith("explore-")) {
            String base = policy.substring("explore-".length());
            // Exploring at random is playing at random.
            return base.equals("random") ? "random" : describe(base) + ", exploring";
        }
        return switch (policy) {
            case "network", "table" -> "learned " + policy;
            default -> policy;
        };
    }
}
