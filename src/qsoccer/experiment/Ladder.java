package qsoccer.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The ladder of an experiment run with {@code --ladder}: how each team stands against each level
 * of the rule team at the last block, and the first block after which it won more than it lost
 * against that level (wins and losses pooled over seeds): the thesis's "learns to win faster"
 * made measurable.
 */
public final class Ladder {
    private Ladder() {}

    /** One team against one level at its last block, with the first block it won more than it lost. */
    public record Cell(String team, String level, int wins, int draws, int losses, Stats.Interval goalDiff,
                       int firstWinningBlock, int firstWinningMatches, int lastBlock) {
    }

    /** The cells of every team (in order) against every level (in order) that the rows hold. */
    public static List<Cell> cells(List<ResultRow> rows, List<String> teams, List<String> levels) {
        List<Cell> out = new ArrayList<>();
        for (String team : teams) {
            for (String level : levels) {
                List<ResultRow> of = rows.stream().filter(r -> r.variant().equals(team) && r.opponent().equals(level))
                        .toList();
                if (of.isEmpty()) {
                    continue;
                }
                int last = of.stream().mapToInt(ResultRow::block).max().orElseThrow();
                int w = 0;
                int d = 0;
                int l = 0;
                List<ResultRow> at = of.stream().filter(r -> r.block() == last).toList();
                double[] gd = new double[at.size()];
                for (int i = 0; i < at.size(); i++) {
                    ResultRow r = at.get(i);
                    w += r.wins();
                    d += r.draws();
                    l += r.losses();
                    gd[i] = r.goalDifferencePerMatch();
                }
                int firstBlock = -1;
                int firstMatches = -1;
                for (int b = 0; b <= last && firstBlock < 0; b++) {
                    final int block = b;
                    List<ResultRow> inBlock = of.stream().filter(r -> r.block() == block).toList();
                    int bw = inBlock.stream().mapToInt(ResultRow::wins).sum();
                    int bl = inBlock.stream().mapToInt(ResultRow::losses).sum();
                    if (!inBlock.isEmpty() && bw > bl) {
                        firstBlock = b;
                        firstMatches = inBlock.get(0).trainingMatches();
                    }
                }
                out.add(new Cell(team, level, w, d, l, Stats.meanInterval(gd), firstBlock, firstMatches, last));
            }
        }
        return out;
    }

    /** The ladder's markdown: a table team x level, then when each learning team first won more than it lost. */
    public static String markdown(List<ResultRow> rows, List<String> variants, List<String> references,
                                  List<String> levels, ExperimentConfig c) {
        List<String> teams = new ArrayList<>(variants);
        teams.addAll(references);
        List<Cell> cells = cells(rows, teams, levels);
        StringBuilder sb = new StringBuilder();
        sb.append("## Ladder: against each level of the rule team\n\n");
        sb.append(String.format(Locale.ROOT, "Each team at its last block against each level (%s; `rule` is the full "
                + "team), %d evaluation matches per seed: goal difference per match with its 95 %% t interval over "
                + "seeds, then won/drawn/lost pooled over seeds.%n%n", levelNote(levels), c.evalMatches()));
        sb.append("| team |");
        for (String level : levels) {
            sb.append(' ').append(level).append(" |");
        }
        sb.append('\n').append("|---|").append("---|".repeat(levels.size())).append('\n');
        for (String team : teams) {
            sb.append("| ").append(team).append(" |");
            for (String level : levels) {
                Cell cell = find(cells, team, level);
                sb.append(' ').append(cell == null ? "-" : String.format(Locale.ROOT, "%s, %d/%d/%d",
                        Summary.goalDifference(cell.goalDiff(), c.seeds()), cell.wins(), cell.draws(), cell.losses()))
                        .append(" |");
            }
            sb.append('\n');
        }
        sb.append("\nThe first block after which each learning team won more than it lost against a level "
                + "(pooled over seeds):\n\n");
        for (String v : variants) {
            List<String> parts = new ArrayList<>();
            for (String level : levels) {
                Cell cell = find(cells, v, level);
                if (cell == null) {
                    continue;
                }
                parts.add(level + ": " + (cell.firstWinningBlock() < 0
                        ? "not within " + c.trainingMatches() + " training matches"
                        : "block " + cell.firstWinningBlock() + " (" + cell.firstWinningMatches()
                                + " training matches)"));
            }
            sb.append("- ").append(v).append(": ").append(String.join("; ", parts)).append('\n');
        }
        return sb.toString();
    }

    private static String levelNote(List<String> levels) {
        List<String> notes = new ArrayList<>();
        for (String level : levels) {
            double p = qsoccer.policy.RuleLevel.parse(level).noise();
            if (p > 0) {
                notes.add(String.format(Locale.ROOT, "`%s` makes %.0f %% of its outfield decisions at random", level,
                        100 * p));
            }
        }
        return String.join(", ", notes);
    }

    static Cell find(List<Cell> cells, String team, String level) {
        return cells.stream().filter(x -> x.team().equals(team) && x.level().equals(level)).findFirst().orElse(null);
    }
}
