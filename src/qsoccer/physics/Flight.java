package qsoccer.physics;

/**
 * The airborne equations of motion (gravity, quadratic drag, Magnus, spin decay) and a classic
 * fourth-order Runge-Kutta step over them. States are double[7] slots laid out as below, owned
 * by the caller, so nothing is allocated per step.
 */
final class Flight {
    static final int X = 0;
    static final int Y = 1;
    static final int Z = 2;
    static final int VX = 3;
    static final int VY = 4;
    static final int VZ = 5;
    static final int SPIN = 6;
    static final int SIZE = 7;

    private final double gravity;
    private final double drag;
    private final double magnus;
    private final double spinDecay;

    // Output of accel(); fields rather than an array so the four stages stay in registers.
    private double ax;
    private double ay;
    private double az;

    Flight(BallParameters p) {
        this.gravity = p.gravity();
        this.drag = p.drag();
        this.magnus = p.magnus();
        this.spinDecay = p.spinDecay();
    }

    /** Advances state a by h seconds of free flight into out (out must not be a). */
    void rk4(double[] a, double h, double[] out) {
        double vx = a[VX];
        double vy = a[VY];
        double vz = a[VZ];
        double w = a[SPIN];
        double hh = 0.5 * h;

        accel(vx, vy, vz, w);
        double k1x = ax, k1y = ay, k1z = az, k1w = -spinDecay * w;

        double v2x = vx + hh * k1x, v2y = vy + hh * k1y, v2z = vz + hh * k1z, w2 = w + hh * k1w;
        accel(v2x, v2y, v2z, w2);
        double k2x = ax, k2y = ay, k2z = az, k2w = -spinDecay * w2;

        double v3x = vx + hh * k2x, v3y = vy + hh * k2y, v3z = vz + hh * k2z, w3 = w + hh * k2w;
        accel(v3x, v3y, v3z, w3);
        double k3x = ax, k3y = ay, k3z = az, k3w = -spinDecay * w3;

        double v4x = vx + h * k3x, v4y = vy + h * k3y, v4z = vz + h * k3z, w4 = w + h * k3w;
        accel(v4x, v4y, v4z, w4);

        double h6 = h / 6;
        // Position derivatives are the stage velocities, so positions need no stage of their own.
        out[X] = a[X] + h6 * (vx + 2 * v2x + 2 * v3x + v4x);
        out[Y] = a[Y] + h6 * (vy + 2 * v2y + 2 * v3y + v4y);
        out[Z] = a[Z] + h6 * (vz + 2 * v2z + 2 * v3z + v4z);
        out[VX] = vx + h6 * (k1x + 2 * k2x + 2 * k3x + ax);
        out[VY] = vy + h6 * (k1y + 2 * k2y + 2 * k3y + ay);
        out[VZ] = vz + h6 * (k1z + 2 * k2z + 2 * k3z + az);
        out[SPIN] = w + h6 * (k1w + 2 * k2w + 2 * k3w - spinDecay * w4);
    }

    /**
     * An upper bound on the acceleration magnitude at speeds up to v with spin w; bounds how far
     * the path strays from its chord within a step.
     */
    double maxAccel(double v, double w) {
        return gravity + drag * v * v + magnus * Math.abs(w) * v;
    }

    private void accel(double vx, double vy, double vz, double w) {
        double kd = drag * Math.sqrt(vx * vx + vy * vy + vz * vz);
        double m = magnus * w;
        // Spin about z times v is (-w vy, w vx, 0): the curl is horizontal and leaves speed alone.
        ax = -kd * vx - m * vy;
        ay = -kd * vy + m * vx;
        az = -gravity - kd * vz;
    }

    static void copy(double[] from, double[] to) {
        System.arraycopy(from, 0, to, 0, SIZE);
    }
}
