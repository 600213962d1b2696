package qsoccer.geom;

/** Plane geometry on primitive coordinates, so the hot loop allocates nothing. */
public final class Planar {
    private Planar() {}

    /** Squared distance between two points. */
    public static double dist2(double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        return dx * dx + dy * dy;
    }

    /** Distance between two points. */
    public static double dist(double ax, double ay, double bx, double by) {
        return Math.sqrt(dist2(ax, ay, bx, by));
    }

    /** Parameter in [0,1] of the point of segment a-b closest to p. */
    public static double closestT(double px, double py, double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        double len2 = dx * dx + dy * dy;
        if (len2 <= 1e-18) {
            return 0;
        }
        double t = ((px - ax) * dx + (py - ay) * dy) / len2;
        return t < 0 ? 0 : (t > 1 ? 1 : t);
    }

    /** Squared distance from point p to the segment a-b. */
    public static double segmentDist2(double px, double py, double ax, double ay, double bx, double by) {
        double t = closestT(px, py, ax, ay, bx, by);
        return dist2(px, py, ax + t * (bx - ax), ay + t * (by - ay));
    }

    /**
     * The first time t in [0, 1] at which the moving offset d0 + t e comes within {@code radius} of
     * the origin, starting outside it (|d0| >= radius); NaN if it does not within the step. This is
     * where two round bodies first touch when d0 is one's offset from the other at the start of a
     * step and e how that offset changes over the step.
     */
    public static double firstContact(double d0x, double d0y, double ex, double ey, double radius) {
        double de = d0x * ex + d0y * ey;
        if (de >= 0) {
            return Double.NaN;
        }
        double ee = ex * ex + ey * ey;
        double disc = de * de - ee * (d0x * d0x + d0y * d0y - radius * radius);
        if (disc < 0) {
            return Double.NaN;
        }
        double t = (-de - Math.sqrt(disc)) / ee;
        return t <= 1 ? Num.max(0, t) : Double.NaN;
    }

    /** Whether p lies inside (or on) the triangle a-b-c, whatever its orientation. */
    public static boolean inTriangle(double px, double py, double ax, double ay,
                                     double bx, double by, double cx, double cy) {
        double d1 = cross(px, py, ax, ay, bx, by);
        double d2 = cross(px, py, bx, by, cx, cy);
        double d3 = cross(px, py, cx, cy, ax, ay);
        boolean neg = d1 < 0 || d2 < 0 || d3 < 0;
        boolean pos = d1 > 0 || d2 > 0 || d3 > 0;
        return !(neg && pos);
    }

    private static double cross(double px, double py, double ax, double ay, double bx, double by) {
        return (px - bx) * (ay - by) - (ax - bx) * (py - by);
    }
}
