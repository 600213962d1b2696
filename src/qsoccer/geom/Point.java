package qsoccer.geom;

/** A point or vector on the pitch plane, in metres; for values that leave the hot loop. */
public record Point(double x, double y) {
    /** Distance to another point. */
    public double distanceTo(Point o) {
        return Planar.dist(x, y, o.x, o.y);
    }
}
