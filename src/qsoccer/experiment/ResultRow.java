package qsoccer.experiment;

import java.util.Locale;

import qsoccer.io.Numbers;

/**
 * One row of results.csv: a variant's greedy team after a block of training, evaluated against
 * an opponent (the experiment's, or a ladder level). Reference rows (variant {@code rule} or
 * {@code random}) have block 0 and no learning figures. Knowledge and training set are counts;
 * MAE and agreement are empty without a network.
 */
public record ResultRow(String variant, String opponent, int seed, int block, int trainingMatches, int wins,
                        int draws, int losses, int goalsFor, int goalsAgainst, int shotsFor, int shotsAgainst,
                        int knowledge, int trainingSet, double mae, double agreement) {
    /** The CSV header. */
    public static final String HEADER = "variant,opponent,seed,block,training_matches,wins,draws,losses,goals_for,"
            + "goals_against,shots_for,shots_against,knowledge,training_set,mae,agreement";
    private static final int COLUMNS = HEADER.split(",").length;

    /** Matches evaluated. */
    public int matches() {
        return wins + draws + losses;
    }

    /** Share of evaluation matches won. */
    public double winRate() {
        return matches() == 0 ? 0 : (double) wins / matches();
    }

    /** Goals for minus goals against, per match (0 with no matches). */
    public double goalDifferencePerMatch() {
        return matches() == 0 ? 0 : (double) (goalsFor - goalsAgainst) / matches();
    }

    /** The row as CSV. */
    public String csv() {
        return variant + "," + opponent + "," + seed + "," + block + "," + trainingMatches + "," + wins + "," + draws
                + "," + losses + "," + goalsFor + "," + goalsAgainst + "," + shotsFor + "," + shotsAgainst + ","
                + knowledge + "," + trainingSet + "," + num(mae) + "," + num(agreement);
    }

    private static String num(double d) {
        return Double.isNaN(d) ? "" : String.format(Locale.ROOT, "%.4f", d);
    }

    /** Parses a row written by {@link #csv}; returns null if it is not one. */
    public static ResultRow parse(String line) {
        String[] f = line.split(",", -1);
        if (f.length != COLUMNS) {
            return null;
        }
        try {
            return new ResultRow(f[0], f[1], Integer.parseInt(f[2]), Integer.parseInt(f[3]), Integer.parseInt(f[4]),
                    Integer.parseInt(f[5]), Integer.parseInt(f[6]), Integer.parseInt(f[7]), Integer.parseInt(f[8]),
                    Integer.parseInt(f[9]), Integer.parseInt(f[10]), Integer.parseInt(f[11]), Integer.parseInt(f[12]),
                    Integer.parseInt(f[13]), dbl(f[14]), dbl(f[15]));
        } catch (NumberFormatException e) {
            return null;
        }
    }

    private static double dbl(String s) {
        return s.isEmpty() ? Double.NaN : Numbers.decimal(s);
    }
}
