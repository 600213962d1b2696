package qsoccer.experiment;

import java.nio.file.Path;

import qsoccer.sim.Simulation;

/**
 * Plays a match and keeps it in a file for the viewer: how an experiment saves its replays
 * without depending on the replay format, which sits above it (the command line passes the
 * replay package's recorder).
 */
@FunctionalInterface
public interface MatchKeeper {
    /**
     * Plays {@code sim}, which has not started, to the end and writes it to {@code file}.
     *
     * @param seed the seed the simulation was made with
     */
    void playAndKeep(Simulation sim, long seed, Path file);
}
