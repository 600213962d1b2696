package qsoccer.match;

import qsoccer.geom.Angles;

/**
 * One player's body on the pitch: fixed abilities derived from his skills, and mutable state that
 * the match steps. Behaviours steer him by setting a movement target and a facing; the match moves
 * him within his abilities (top speed, acceleration, turning rate) and keeps bodies apart.
 */
public final class Player {
    /** Radius of the upright body in metres. */
    public static final double BODY_RADIUS = 0.35;

    public final int index;
    public final Side side;
    public final PlayerSheet sheet;
    public final Role role;
    public final Skills skills;
    /** Position in the team's formation (index within the team, 0-10). */
    public final int slot;

    // Abilities derived from skills (see the constructor for each rule).
    public final double topSpeed;
    public final double acceleration;
    public final double turnRate;
    /** {@code Math.cos(turnRate * Match.DT)}: the cosine of the most he can turn in one step. */
    final double cosTurnPerStep;
    public final double footReach;
    public final double headReachHeight;
    public final double decisionInterval;
    public final double viewRange;
    /** Multiplies every execution noise: 0.8 for the most consistent player, 1.4 for the least. */
    public final double noiseScale;

    // State.
    public double x;
    public double y;
    public double vx;
    public double vy;
    /** Facing, radians counter-clockwise from +x. */
    public double heading;
    // Where the body stood when this step began: body contact follows the path, not just its end.
    double stepStartX;
    double stepStartY;

    // Movement command, written by behaviours.
    public double targetX;
    public double targetY;
    /** Wanted speed toward the target in m/s; 0 means stand. */
    public double targetSpeed;
    /** When true the player turns to {@link #faceHeading} instead of facing where he runs. */
    public boolean faceFixed;
    public double faceHeading;
    /** When true the player turns to face the point (faceX, faceY) instead. */
    public boolean facePoint;
    public double faceX;
    public double faceY;

    /** Until this time the player lies on the ground after a failed sliding tackle. */
    public double downUntil;
    /** Until this time the player cannot take the ball (he just kicked it or fumbled it). */
    public double noTouchUntil;

    // Action state, written by the action layer.
    public int action;
    public double actionStart;
    public int actionPhase;
    public int actionTarget = -1;
    public double actionX;
    public double actionY;
    public double nextDecision;

    public Player(int index, Side side, int slot, PlayerSheet sheet) {
        this.index = index;
        this.side = side;
        this.slot = slot;
        this.sheet = sheet;
        this.role = sheet.role();
        this.skills = sheet.skills();
        double pace = skills.fraction(Skill.PACE);
        // Pace: a slow player tops out at 6 m/s, the fastest at 9 m/s. Motion lets the velocity
        // change by 1.5 times this acceleration per second (a sprint start: 1.1-1.3 s from a
        // standstill to top speed, 1.15 s for the default sheet's player), and brakes at the
        // plain rate so that he stops on his target.
        topSpeed = 6.0 + 3.0 * pace;
        acceleration = 3.0 + 2.0 * pace + 0.5 * skills.fraction(Skill.STRENGTH);
        // Balance: 300-600 degrees per second.
        turnRate = Angles.rad(300 + 300 * skills.fraction(Skill.BALANCE));
        // Accept Ball widens the radius within which a ball at the feet can be taken.
        footReach = 0.75 + 0.25 * skills.fraction(Skill.ACCEPT_BALL);
        // Jumping raises the highest ball he can head, from 2.0 m to 2.7 m.
        headReachHeight = 2.0 + 0.7 * skills.fraction(Skill.JUMPING);
        // Respond: a decision every 0.5 s for the slowest, every 0.2 s for the quickest.
        decisionInterval = 0.5 - 0.3 * skills.fraction(Skill.RESPOND);
        // Flair: sees 40 m to 70 m ahead.
        viewRange = 40.0 + 30.0 * skills.fraction(Skill.FLAIR);
        noiseScale = 1.4 - 0.6 * skills.fraction(Skill.CONSISTENCE);
        cosTurnPerStep = Math.cos(turnRate * Match.DT);
    }

    /** The unit vector of the heading, x part: {@code Math.cos(heading)}. */
    public double cosHeading() {
        return Math.cos(heading);
    }

    /** The unit vector of the heading, y part: {@code Math.sin(heading)}. */
    public double sinHeading() {
        return Math.sin(heading);
    }

    /** Speed over the ground. */
    public double speed() {
        return Math.sqrt(vx * vx + vy * vy);
    }

    /** This player's x in his own team's frame (attacking +x'). */
    public double ownX() {
        return side.attackSign() * x;
    }

    /** This player's y in his own team's frame. */
    public double ownY() {
        return side.attackSign() * y;
    }

    /** Asks to run to a point at a speed (m/s), facing where he runs. */
    public void runTo(double tx, double ty, double speed) {
        targetX = tx;
        targetY = ty;
        targetSpeed = speed;
        faceFixed = false;
        facePoint = false;
    }

    /** Asks to run to a point at a speed (m/s) while facing another point (side-steps and backpedals are slower). */
    public void runToFacing(double tx, double ty, double speed, double px, double py) {
        runTo(tx, ty, speed);
        facePoint = true;
        faceX = px;
        faceY = py;
    }

    /** Asks to stand where he is, turning to a heading. */
    public void standFacing(double headingRad) {
        targetX = x;
        targetY = y;
        targetSpeed = 0;
        faceFixed = true;
        facePoint = false;
        faceHeading = headingRad;
    }

    /** Asks to stand where he is, turning to face a point. */
    public void standFacingPoint(double px, double py) {
        targetX = x;
        targetY = y;
        targetSpeed = 0;
        faceFixed = false;
        facePoint = true;
        faceX = px;
        faceY = py;
    }

    @Override
    public String toString() {
        return side.label() + "-" + sheet.number();
    }
}
