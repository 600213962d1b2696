package qsoccer.cli;

import java.math.BigInteger;
import java.nio.file.Path;

import qsoccer.io.BadInputException;
import qsoccer.io.Numbers;
import qsoccer.match.Side;
import qsoccer.replay.MatchInfo;
import qsoccer.replay.Replay;
import qsoccer.replay.ReplayReader;

/** What the replay commands share: the one positional replay file, and naming a player. */
final class ReplayFiles {
    private ReplayFiles() {}

    /** Loads the single positional {@code F.qsr} of a command. */
    static Replay positional(Options o, String command) {
        requireOne(o, command);
        return ReplayReader.read(Options.path("the replay", o.positional().get(0)));
    }

    /** Refuses a command line without exactly one positional replay file, before other checks. */
    static void requireOne(Options o, String command) {
        if (o.positional().isEmpty()) {
            throw new BadInputException("which replay? (usage: " + command + " F.qsr ...)");
        }
        if (o.positional().size() > 1) {
            throw new BadInputException("unexpected argument \"" + o.positional().get(1)
                    + "\" (see " + command + " --help)");
        }
    }

    /** The player index of a label like {@code home-7}, as export writes it. */
    static int player(MatchInfo info, String option, String label) {
        String[] parts = label.split("-", 2);
        if (parts.length == 2 && (parts[0].equals("home") || parts[0].equals("away"))) {
            BigInteger number = null;
            try {
                number = Numbers.whole(parts[1]);
            } catch (NumberFormatException e) {
                // Falls through to the general message.
            }
            if (number != null) {
                // A shirt number too large for any sheet is still a number, just no player's.
                int i = number.bitLength() < 32 ? info.indexOf(parts[0].equals("home") ? Side.HOME : Side.AWAY,
                        number.intValue()) : -1;
                if (i >= 0) {
                    return i;
                }
                throw new BadInputException("--" + option + ": " + label + ": no number " + number + " in the "
                        + parts[0] + " team");
            }
        }
        throw new BadInputException("--" + option + ": expected a player like home-7 or away-1, got \"" + label + "\"");
    }
}
