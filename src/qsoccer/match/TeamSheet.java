package qsoccer.match;

import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.IOException;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/** A team's name and its 11 players in file order; formations are assigned by role and that order. */
public record TeamSheet(String name, List<PlayerSheet> players) {
    /** Players on a team sheet. */
    public static final int SIZE = 11;

    /** Classpath folder of the shipped sheets; the jar must run from any folder, so they live inside it. */
    static final String RESOURCE_DIR = "/qsoccer/teams/";

    /** Copies the list and checks the invariants; user files get friendlier messages from TeamSheetReader. */
    public TeamSheet {
        Objects.requireNonNull(name, "name");
        players = List.copyOf(players);
        if (players.size() != SIZE) {
            throw new IllegalArgumentException(players.size() + " players, a team sheet has exactly " + SIZE);
        }
        long keepers = players.stream().filter(p -> p.role() == Role.GK).count();
        if (keepers != 1) {
            throw new IllegalArgumentException(keepers + " goalkeepers, a team has exactly one");
        }
        Set<Integer> numbers = new HashSet<>();
        for (PlayerSheet p : players) {
            if (!numbers.add(p.number())) {
                throw new IllegalArgumentException("shirt number " + p.number() + " used twice");
            }
        }
    }

    /** Reads a team sheet CSV; the team's name is the file name without its extension. */
    public static TeamSheet load(Path file) {
        return TeamSheetReader.read(file);
    }

    /** The shipped home side, read from the classpath. */
    public static TeamSheet defaultHome() {
        return fromResource("home");
    }

    /** The shipped away side, read from the classpath; same skills as {@link #defaultHome()}. */
    public static TeamSheet defaultAway() {
        return fromResource("away");
    }

    /** A shipped sheet by team name; a missing resource is a packaging bug, not a user error. */
    static TeamSheet fromResource(String team) {
        String resource = RESOURCE_DIR + team + ".csv";
        InputStream in = TeamSheet.class.getResourceAsStream(resource);
        if (in == null) {
            throw new IllegalStateException("classpath resource " + resource
                    + " is missing; the build must copy data/teams/*.csv into qsoccer/teams/");
        }
        try (Reader r = new InputStreamReader(in, StandardCharsets.UTF_8)) {
            return TeamSheetReader.read(r, "classpath:" + resource, team);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The one goalkeeper. */
    public PlayerSheet goalkeeper() {
        return byRole(Role.GK).get(0);
    }

    /** The players with this role, in file order. */
    public List<PlayerSheet> byRole(Role role) {
        return players.stream().filter(p -> p.role() == role).toList();
    }
}
