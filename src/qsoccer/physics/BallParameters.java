package qsoccer.physics;

/**
 * The ball's physical constants; every value is per unit mass where a force is meant, so the
 * integrator works with accelerations directly.
 *
 * @param radius                    ball radius, m
 * @param mass                      ball mass, kg (not needed by the flight itself, since drag and
 *                                  Magnus are given per unit mass; kept for kick impulses)
 * @param gravity                   gravitational acceleration, m/s^2
 * @param drag                      quadratic drag as acceleration per speed squared, 1/m:
 *                                  a = -drag |v| v, drag = 0.5 rho Cd A / m
 * @param rollingFriction           rolling resistance coefficient mu, dimensionless: a rolling
 *                                  ball decelerates by mu g (plus drag)
 * @param groundRestitution         vertical speed kept (and reversed) at a bounce, 0..1
 * @param groundTangentialRetention fraction of horizontal speed kept at a bounce, 0..1
 * @param bounceFriction            Coulomb cap on that loss, dimensionless: a bounce takes at most
 *                                  bounceFriction (1 + e) |vz| of horizontal speed, so a grazing
 *                                  landing does not lose as much as a steep one
 * @param settleSpeed               a bounce leaving less vertical speed than this (m/s) settles
 *                                  into rolling
 * @param wallRestitution           normal speed kept off the closed field's walls, 0..1
 * @param postRestitution           normal speed kept off posts and crossbar, 0..1
 * @param netRestitution            normal speed kept off the net's back, sides and roof, 0..1
 * @param netTangentialRetention    fraction of the speed along the net kept when it catches the
 *                                  ball, 0..1
 * @param magnus                    lateral acceleration per spin per speed, 1/rad:
 *                                  a = magnus * spin (z x v)
 * @param spinDecay                 exponential decay rate of spin in flight, 1/s
 * @param groundSpinDecay           exponential decay rate of spin while rolling, 1/s
 */
public record BallParameters(
        double radius,
        double mass,
        double gravity,
        double drag,
        double rollingFriction,
        double groundRestitution,
        double groundTangentialRetention,
        double bounceFriction,
        double settleSpeed,
        double wallRestitution,
        double postRestitution,
        double netRestitution,
        double netTangentialRetention,
        double magnus,
        double spinDecay,
        double groundSpinDecay) {

    /** Air density, kg/m^3, used for the standard drag. */
    public static final double AIR_DENSITY = 1.2;
    /** Drag coefficient of a football at match speeds (post drag crisis). */
    public static final double DRAG_COEFFICIENT = 0.25;

    /**
     * A size-5 football on dry grass. mu = 0.09 makes a 10 m/s ground pass roll about 34.6 m
     * with drag (46.4 m without); magnus = 0.02 bends a 25 m/s shot with 8 rad/s of spin by about
     * 2 m over 25 m.
     */
    public static final BallParameters STANDARD = new BallParameters(
            0.11, 0.43, 9.81,
            aerodynamicDrag(AIR_DENSITY, DRAG_COEFFICIENT, 0.11, 0.43),
            0.09, 0.6, 0.8, 0.5, 0.6,
            0.5, 0.7, 0.15, 0.5,
            0.02, 0.3, 3.0);

    public BallParameters {
        if (!(radius > 0) || !(mass > 0) || !(gravity >= 0)) {
            throw new IllegalArgumentException("radius and mass must be positive, gravity not negative");
        }
        requireNonNegative(drag, "drag");
        requireNonNegative(rollingFriction, "rollingFriction");
        requireNonNegative(bounceFriction, "bounceFriction");
        requireNonNegative(settleSpeed, "settleSpeed");
        requireNonNegative(magnus, "magnus");
        requireNonNegative(spinDecay, "spinDecay");
        requireNonNegative(groundSpinDecay, "groundSpinDecay");
        requireFraction(groundRestitution, "groundRestitution");
        requireFraction(groundTangentialRetention, "groundTangentialRetention");
        requireFraction(wallRestitution, "wallRestitution");
        requireFraction(postRestitution, "postRestitution");
        requireFraction(netRestitution, "netRestitution");
        requireFraction(netTangentialRetention, "netTangentialRetention");
    }

    /** Quadratic drag per unit mass, 1/m: 0.5 rho Cd (pi r^2) / m. */
    public static double aerodynamicDrag(double airDensity, double dragCoefficient, double radius, double mass) {
        return 0.5 * airDensity * dragCoefficient * Math.PI * radius * radius / mass;
    }

    /** The same ball in a vacuum: no drag and no Magnus force (tests compare with textbook formulas). */
    public BallParameters withoutDrag() {
        return withAerodynamics(0, 0);
    }

    /** The same ball with other drag (1/m) and Magnus (1/rad) coefficients. */
    public BallParameters withAerodynamics(double newDrag, double newMagnus) {
        return new BallParameters(radius, mass, gravity, newDrag, rollingFriction, groundRestitution,
                groundTangentialRetention, bounceFriction, settleSpeed, wallRestitution, postRestitution,
                netRestitution, netTangentialRetention, newMagnus, spinDecay, groundSpinDecay);
    }

    /** Deceleration of a rolling ball from friction alone, m/s^2. */
    public double rollingDeceleration() {
        return rollingFriction * gravity;
    }

    private static void requireNonNegative(double v, String name) {
        if (!(v >= 0) || Double.isInfinite(v)) {
            throw new IllegalArgumentException(name + " must be finite and not negative: " + v);
        }
    }

    private static void requireFraction(double v, String name) {
        if (!(v >= 0 && v <= 1)) {
            throw new IllegalArgumentException(name + " must be in [0, 1]: " + v);
        }
    }
}
