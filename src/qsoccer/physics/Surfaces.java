package qsoccer.physics;

import static qsoccer.physics.Flight.SPIN;
import static qsoccer.physics.Flight.VX;
import static qsoccer.physics.Flight.VY;
import static qsoccer.physics.Flight.VZ;
import static qsoccer.physics.Flight.X;
import static qsoccer.physics.Flight.Y;
import static qsoccer.physics.Flight.Z;

import qsoccer.geom.Num;

/**
 * Every surface of the closed field, written as a contact function of the ball's centre that is
 * positive while the ball is clear of it and crosses zero at the touch: the ground, the side
 * walls, the end walls outside the goal mouth, each net's back, sides and roof, and the posts and
 * crossbar (as capsules around their axes). Also how each surface sends the ball back, and a last
 * clamp for states that rounding left outside.
 *
 * <p>The end wall stands in the goal-line plane except for the mouth, which it leaves open up to
 * the post and bar axes; whatever passes the wall plane inside that opening but overlaps the
 * frame has already met a post or the bar, because the capsules reach exactly that far.
 */
final class Surfaces {
    static final int GROUND = 0;
    static final int SIDE_POS = 1;
    static final int SIDE_NEG = 2;
    /** First surface of the goal at x = +55; the goal at x = -55 follows with the same layout. */
    static final int GOAL_BASE = 3;
    static final int PER_GOAL = 8;
    static final int COUNT = GOAL_BASE + 2 * PER_GOAL;

    // Offsets within one goal's block.
    static final int END_WALL = 0;
    static final int NET_BACK = 1;
    static final int NET_SIDE_POS = 2;
    static final int NET_SIDE_NEG = 3;
    static final int NET_ROOF = 4;
    static final int POST_POS = 5;
    static final int POST_NEG = 6;
    static final int BAR = 7;

    static final int GROUND_MASK = 1 << GROUND;
    static final int SIDE_POS_MASK = 1 << SIDE_POS;
    static final int SIDE_NEG_MASK = 1 << SIDE_NEG;
    static final int GOAL_PLUS_MASK = ((1 << PER_GOAL) - 1) << GOAL_BASE;
    static final int GOAL_MINUS_MASK = GOAL_PLUS_MASK << PER_GOAL;
    private static final int FRAME_BITS = (1 << POST_POS) | (1 << POST_NEG) | (1 << BAR);
    static final int CAPSULE_MASK = (FRAME_BITS << GOAL_BASE) | (FRAME_BITS << (GOAL_BASE + PER_GOAL));

    /** Below this a contact function counts as touching: absorbs the rounding of a snap. */
    static final double TOLERANCE = 1e-9;

    final double r;
    /** Ball radius plus post radius: centre distance from a post or bar axis at contact. */
    final double reach;
    final double sideY;
    final double lineX;
    final double backX;
    final double netY;
    final double roofZ;
    final double postAxisY;
    final double barAxisZ;

    private final double groundRestitution;
    private final double tangentialRetention;
    private final double bounceFriction;
    private final double settleSpeed;
    private final double wallRestitution;
    private final double postRestitution;
    private final double netRestitution;
    private final double netTangential;

    // Closest point on the last capsule axis measured; read by the response right after.
    private double cx;
    private double cy;
    private double cz;

    Surfaces(BallParameters p) {
        r = p.radius();
        reach = r + Pitch.POST_RADIUS;
        sideY = Pitch.HALF_WIDTH - r;
        lineX = Pitch.HALF_LENGTH - r;
        backX = Pitch.HALF_LENGTH + Pitch.GOAL_DEPTH - r;
        netY = Pitch.GOAL_HALF_WIDTH - r;
        roofZ = Pitch.GOAL_HEIGHT - r;
        postAxisY = Pitch.GOAL_HALF_WIDTH + Pitch.POST_RADIUS;
        barAxisZ = Pitch.GOAL_HEIGHT + Pitch.POST_RADIUS;
        groundRestitution = p.groundRestitution();
        tangentialRetention = p.groundTangentialRetention();
        bounceFriction = p.bounceFriction();
        settleSpeed = p.settleSpeed();
        wallRestitution = p.wallRestitution();
        postRestitution = p.postRestitution();
        netRestitution = p.netRestitution();
        netTangential = p.netTangentialRetention();
    }

    static boolean isCapsule(int e) {
        if (e < GOAL_BASE) {
            return false;
        }
        int kind = (e - GOAL_BASE) % PER_GOAL;
        return kind >= POST_POS;
    }

    /** +1 for the goal at x = +55, -1 for the one at x = -55. */
    private static double goalSign(int e) {
        return e < GOAL_BASE + PER_GOAL ? 1 : -1;
    }

    /**
     * Surfaces of goal gi (0 at x = +55, 1 at x = -55) that a path inside the given box can
     * touch, as bits over surface numbers; xs is x times the goal's sign, so "toward the goal"
     * is +xs for both.
     */
    int goalSurfaces(int gi, double xsMin, double xsMax, double minY, double maxY, double minZ, double maxZ) {
        double line = Pitch.HALF_LENGTH;
        if (xsMax <= line - reach) {
            return 0;
        }
        int m = 0;
        if (xsMax > lineX) {
            m |= 1 << END_WALL;
        }
        if (xsMax > backX) {
            m |= 1 << NET_BACK;
        }
        if (xsMax > line) {
            if (maxY > netY) {
                m |= 1 << NET_SIDE_POS;
            }
            if (minY < -netY) {
                m |= 1 << NET_SIDE_NEG;
            }
            if (maxZ > roofZ) {
                m |= 1 << NET_ROOF;
            }
        }
        if (xsMin < line + reach && minZ < barAxisZ + reach) {
            if (maxY > postAxisY - reach && minY < postAxisY + reach) {
                m |= 1 << POST_POS;
            }
            if (minY < -postAxisY + reach && maxY > -postAxisY - reach) {
                m |= 1 << POST_NEG;
            }
            if (maxZ > barAxisZ - reach && minY < postAxisY + reach && maxY > -postAxisY - reach) {
                m |= 1 << BAR;
            }
        }
        return m << (GOAL_BASE + gi * PER_GOAL);
    }

    /** Contact function of surface e for a ball centred at (x, y, z). */
    double value(int e, double x, double y, double z) {
        switch (e) {
            case GROUND:
                return z - r;
            case SIDE_POS:
                return sideY - y;
            case SIDE_NEG:
                return sideY + y;
            default:
                break;
        }
        double sg = goalSign(e);
        double xs = sg * x;
        switch ((e - GOAL_BASE) % PER_GOAL) {
            case END_WALL:
                return lineX - xs;
            case NET_BACK:
                return backX - xs;
            case NET_SIDE_POS:
                return netY - y;
            case NET_SIDE_NEG:
                return netY + y;
            case NET_ROOF:
                return roofZ - z;
            default:
                return capsuleDistance(e, x, y, z) - reach;
        }
    }

    /**
     * Whether a crossing of surface e at (x, y, z) is a real contact. The end wall is open in the
     * goal mouth; the net's sides and roof only exist behind the goal line.
     */
    boolean accepts(int e, double x, double y, double z) {
        if (e < GOAL_BASE) {
            return true;
        }
        int kind = (e - GOAL_BASE) % PER_GOAL;
        switch (kind) {
            case END_WALL:
                return Math.abs(y) >= postAxisY || z >= barAxisZ;
            case NET_SIDE_POS:
            case NET_SIDE_NEG:
            case NET_ROOF:
                return goalSign(e) * x > Pitch.HALF_LENGTH;
            default:
                return true;
        }
    }

    /** Distance from the centre to the axis of post or bar e; leaves the closest axis point. */
    private double capsuleDistance(int e, double x, double y, double z) {
        double sg = goalSign(e);
        cx = sg * Pitch.HALF_LENGTH;
        int kind = (e - GOAL_BASE) % PER_GOAL;
        if (kind == BAR) {
            cy = Num.max(-postAxisY, Num.min(postAxisY, y));
            cz = barAxisZ;
        } else {
            cy = kind == POST_POS ? postAxisY : -postAxisY;
            cz = Num.max(0, Num.min(barAxisZ, z));
        }
        double dx = x - cx;
        double dy = y - cy;
        double dz = z - cz;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * Puts the ball exactly on surface e and sends it back; returns the event flag. Only the
     * normal velocity toward the surface is reversed, so a ball already leaving is left alone.
     */
    int respond(int e, double[] s) {
        if (e == GROUND) {
            bounceOnGround(s);
            return BallPhysics.GROUND_BOUNCE;
        }
        // Friction at a wall, net or post acts right against sidespin, so the ball loses it.
        // It matters too: spin left on would let the Magnus force press the ball back into the
        // surface it just left, an endless chatter of ever smaller bounces.
        s[SPIN] = 0;
        switch (e) {
            case SIDE_POS:
                s[Y] = sideY;
                reflect(s, VY, 1, wallRestitution);
                return BallPhysics.WALL;
            case SIDE_NEG:
                s[Y] = -sideY;
                reflect(s, VY, -1, wallRestitution);
                return BallPhysics.WALL;
            default:
                break;
        }
        double sg = goalSign(e);
        switch ((e - GOAL_BASE) % PER_GOAL) {
            case END_WALL:
                s[X] = sg * lineX;
                reflect(s, VX, sg, wallRestitution);
                return BallPhysics.WALL;
            case NET_BACK:
                s[X] = sg * backX;
                catchInNet(s, VX, sg, VY, VZ);
                return BallPhysics.NET;
            case NET_SIDE_POS:
                s[Y] = netY;
                catchInNet(s, VY, 1, VX, VZ);
                return BallPhysics.NET;
            case NET_SIDE_NEG:
                s[Y] = -netY;
                catchInNet(s, VY, -1, VX, VZ);
                return BallPhysics.NET;
            case NET_ROOF:
                s[Z] = roofZ;
                catchInNet(s, VZ, 1, VX, VY);
                return BallPhysics.NET;
            default:
                bounceOffCapsule(e, s);
                return BallPhysics.POST;
        }
    }

    private void bounceOnGround(double[] s) {
        s[Z] = r;
        double vzIn = s[VZ];
        if (vzIn >= 0) {
            return;
        }
        double vh = Math.sqrt(s[VX] * s[VX] + s[VY] * s[VY]);
        if (vh > 0) {
            // Friction at the impact can take no more than mu times the normal impulse.
            double loss = Num.min((1 - tangentialRetention) * vh,
                    bounceFriction * (1 + groundRestitution) * -vzIn);
            double scale = (vh - loss) / vh;
            s[VX] *= scale;
            s[VY] *= scale;
        }
        double vzOut = -groundRestitution * vzIn;
        // Tiny hops would otherwise go on forever in ever shorter steps: let the ball roll.
        s[VZ] = vzOut < settleSpeed ? 0 : vzOut;
    }

    /** Reverses velocity component v if it points toward +dir, keeping fraction e of it. */
    private static void reflect(double[] s, int v, double dir, double e) {
        if (s[v] * dir > 0) {
            s[v] = -e * s[v];
        }
    }

    private void catchInNet(double[] s, int normal, double dir, int t1, int t2) {
        if (s[normal] * dir > 0) {
            s[normal] = -netRestitution * s[normal];
            // The mesh gives and drags along the ball as well as stopping it.
            s[t1] *= netTangential;
            s[t2] *= netTangential;
        }
    }

    private void bounceOffCapsule(int e, double[] s) {
        double d = capsuleDistance(e, s[X], s[Y], s[Z]);
        double nx;
        double ny;
        double nz;
        if (d > 1e-12) {
            nx = (s[X] - cx) / d;
            ny = (s[Y] - cy) / d;
            nz = (s[Z] - cz) / d;
        } else {
            // Centre on the axis cannot happen from outside; push back toward the field.
            nx = -goalSign(e);
            ny = 0;
            nz = 0;
        }
        s[X] = cx + nx * reach;
        s[Y] = cy + ny * reach;
        s[Z] = cz + nz * reach;
        double vn = s[VX] * nx + s[VY] * ny + s[VZ] * nz;
        if (vn < 0) {
            double j = (1 + postRestitution) * vn;
            s[VX] -= j * nx;
            s[VY] -= j * ny;
            s[VZ] -= j * nz;
        }
        if (s[Z] < r) {
            s[Z] = r;
        }
    }

    /**
     * Clamps a state that rounding left outside the closed field back onto the nearest surface,
     * with that surface's bounce. Returns whether anything had to move; with the contact handling
     * in BallPhysics this is a safety net that should practically never fire.
     */
    boolean confine(double[] s) {
        boolean moved = false;
        if (s[Z] < r - TOLERANCE) {
            bounceOnGround(s);
            moved = true;
        }
        if (s[Y] > sideY + TOLERANCE) {
            s[Y] = sideY;
            reflect(s, VY, 1, wallRestitution);
            moved = true;
        } else if (s[Y] < -sideY - TOLERANCE) {
            s[Y] = -sideY;
            reflect(s, VY, -1, wallRestitution);
            moved = true;
        }
        for (int gi = 0; gi < 2; gi++) {
            double sg = gi == 0 ? 1 : -1;
            if (sg * s[X] > Pitch.HALF_LENGTH - reach - TOLERANCE) {
                moved |= confineAtGoal(s, sg, GOAL_BASE + gi * PER_GOAL);
            }
        }
        if (moved && s[Z] > r) {
            // As in respond(): a wall, net or post takes the sidespin.
            s[SPIN] = 0;
        }
        return moved;
    }

    private boolean confineAtGoal(double[] s, double sg, int base) {
        boolean moved = false;
        boolean inMouth = Math.abs(s[Y]) < postAxisY && s[Z] < barAxisZ;
        double xs = sg * s[X];
        if (!inMouth) {
            if (xs > lineX + TOLERANCE) {
                s[X] = sg * lineX;
                reflect(s, VX, sg, wallRestitution);
                moved = true;
            }
        } else {
            if (xs > backX + TOLERANCE) {
                s[X] = sg * backX;
                catchInNet(s, VX, sg, VY, VZ);
                moved = true;
            }
            if (sg * s[X] > Pitch.HALF_LENGTH) {
                if (s[Y] > netY + TOLERANCE) {
                    s[Y] = netY;
                    catchInNet(s, VY, 1, VX, VZ);
                    moved = true;
                } else if (s[Y] < -netY - TOLERANCE) {
                    s[Y] = -netY;
                    catchInNet(s, VY, -1, VX, VZ);
                    moved = true;
                }
                if (s[Z] > roofZ + TOLERANCE) {
                    s[Z] = roofZ;
                    catchInNet(s, VZ, 1, VX, VY);
                    moved = true;
                }
            }
        }
        for (int k = POST_POS; k <= BAR; k++) {
            int e = base + k;
            if (value(e, s[X], s[Y], s[Z]) < -TOLERANCE) {
                bounceOffCapsule(e, s);
                moved = true;
            }
        }
        return moved;
    }

    /** Whether a centre at (x, y, z) is inside the closed field (a net counts as inside). */
    boolean contains(double x, double y, double z, double tol) {
        if (z < r - tol || Math.abs(y) > sideY + tol) {
            return false;
        }
        double ax = Math.abs(x);
        if (ax <= lineX + tol) {
            return true;
        }
        if (ax > backX + tol || Math.abs(y) >= postAxisY || z >= barAxisZ) {
            return false;
        }
        return ax <= Pitch.HALF_LENGTH || (Math.abs(y) <= netY + tol && z <= roofZ + tol);
    }
}
