package qsoccer.sim;

/** Called after every time step of a simulation, for recorders and live views. */
@FunctionalInterface
public interface TickListener {
    /** The world has just advanced one step; read it through {@code sim.match()}. */
    void afterTick(Simulation sim);
}
