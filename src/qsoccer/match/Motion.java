package qsoccer.match;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.physics.Pitch;

/** How players move in one step of the world: running, turning and body contact. */
final class Motion {
    private static final double MIN_D = 2 * Player.BODY_RADIUS;
    private static final double MIN_D2 = MIN_D * MIN_D;

    private Motion() {}

    /**
     * One step of a player's running: toward his target at the speed he wants, no faster than
     * his top speed (less with the ball), braking to stop at the target, slower other than
     * forward, within his acceleration, turning no faster than his turning rate toward where he
     * must face; a player on the ground after a slide only slows down. The field is closed.
     */
    static void move(Player p, double now, boolean withBall) {
        double dt = Match.DT;
        p.stepStartX = p.x;
        p.stepStartY = p.y;
        if (now < p.downUntil) {
            // On the ground after a slide: friction stops him quickly.
            double s = p.speed();
            double ns = Num.max(0, s - 12.0 * dt);
            double f = s > 1e-9 ? ns / s : 0;
            p.vx *= f;
            p.vy *= f;
        } else {
            double dx = p.targetX - p.x;
            double dy = p.targetY - p.y;
            double dist = Math.sqrt(dx * dx + dy * dy);
            double max = p.topSpeed;
            if (withBall) {
                // Running with the ball costs speed; Dribble wins some of it back.
                max *= 0.65 + 0.15 * p.skills.fraction(Skill.DRIBBLE);
            }
            double want = Num.min(p.targetSpeed, max);
            // Arrive: slow down so as to stop at the target.
            double brake = Math.sqrt(2.0 * p.acceleration * Num.max(0, dist - 0.05));
            if (brake < want) {
                want = brake;
            }
            double wvx = 0;
            double wvy = 0;
            if (dist > 0.05 && want > 0) {
                wvx = dx / dist * want;
                wvy = dy / dist * want;
            }
            // Running other than forward is slower: backwards at 55 % of full speed.
            double ch = p.cosHeading();
            double sh = p.sinHeading();
            double wSpeed = Math.sqrt(wvx * wvx + wvy * wvy);
            if (wSpeed > 1e-9) {
                double c = (wvx * ch + wvy * sh) / wSpeed;
                double limit = max * (0.55 + 0.45 * Num.max(0.0, c));
                if (wSpeed > limit) {
                    wvx *= limit / wSpeed;
                    wvy *= limit / wSpeed;
                }
            }
            double ddx = wvx - p.vx;
            double ddy = wvy - p.vy;
            double dv = Math.sqrt(ddx * ddx + ddy * ddy);
            // 1.5 times the acceleration for changes of velocity (starts and turns); the arrival
            // above plans its stop with the plain rate, which leaves a margin for that.
            double maxDv = p.acceleration * 1.5 * dt;
            if (dv > maxDv) {
                ddx *= maxDv / dv;
                ddy *= maxDv / dv;
            }
            p.vx += ddx;
            p.vy += ddy;
            double maxTurn = p.turnRate * dt;
            double turn;
            if (p.facePoint) {
                turn = turnToward(p.faceX - p.x, p.faceY - p.y, ch, sh, maxTurn, p.cosTurnPerStep);
            } else if (p.faceFixed) {
                turn = Angles.diff(p.faceHeading, p.heading);
            } else if (wSpeed > 0.3) {
                turn = turnToward(wvx, wvy, ch, sh, maxTurn, p.cosTurnPerStep);
            } else {
                turn = 0;
            }
            if (turn > maxTurn) {
                turn = maxTurn;
            } else if (turn < -maxTurn) {
                turn = -maxTurn;
            }
            p.heading = Angles.wrap(p.heading + turn);
        }
        p.x += p.vx * dt;
        p.y += p.vy * dt;
        // Players may step a little over the lines, never far: the field is closed.
        double mx = Pitch.HALF_LENGTH + 1.0;
        double my = Pitch.HALF_WIDTH + 1.0;
        if (p.x > mx) { p.x = mx; p.vx = Num.min(0, p.vx); }
        if (p.x < -mx) { p.x = -mx; p.vx = Num.max(0, p.vx); }
        if (p.y > my) { p.y = my; p.vy = Num.min(0, p.vy); }
        if (p.y < -my) { p.y = -my; p.vy = Num.max(0, p.vy); }
    }

    /**
     * The signed angle from the heading (cos ch, sin sh) to the direction (dx, dy), or just its
     * sign times {@code maxTurn} when it is larger than this step's turn can take (the caller
     * clamps to that anyway). Within about 11 degrees the sine stands in for the angle (0.7 % off
     * at most). Both spare the arc tangent on almost every step.
     */
    private static double turnToward(double dx, double dy, double ch, double sh, double maxTurn, double cosMaxTurn) {
        double along = dx * ch + dy * sh;
        double across = ch * dy - sh * dx;
        double len = Math.sqrt(dx * dx + dy * dy);
        if (len < 1e-9) {
            return 0;
        }
        if (along > 0 && Math.abs(across) < 0.2 * len) {
            return across / len;
        }
        // Beyond maxTurn (< pi/2 at any turning rate here) whenever the direction is not within
        // maxTurn of the heading: along < len cos(maxTurn) on that side.
        if (maxTurn < Math.PI / 2 && along < len * cosMaxTurn) {
            return across >= 0 ? maxTurn : -maxTurn;
        }
        return Math.atan2(across, along);
    }

    /**
     * Pushes overlapping bodies apart, the stronger player yielding less. Most contacts are pushed
     * apart along the line between the centres at the end of the step. That line is the wrong one
     * when two players close so fast (above two radii per step) that their centres pass each other
     * within the step: pushing along it would complete the crossing. Such a pair is pushed back
     * along the line between the centres at the moment of first contact instead, so their centres
     * never pass each other through the bodies whatever their speed. (Two who only brush past,
     * their centres not crossing the contact's tangent, and end apart are left alone: they may
     * overlap by a few centimetres in the middle of the step.) One pass over the pairs: a push
     * can leave a small overlap with a third body until the next step (a second pass cost about
     * 8 % of a random match's time for overlaps of a few centimetres).
     */
    static void separate(Player[] players) {
        for (int i = 0; i < players.length; i++) {
            Player a = players[i];
            for (int j = i + 1; j < players.length; j++) {
                Player b = players[j];
                double dx = b.x - a.x;
                double dy = b.y - a.y;
                // Untouched unless they overlap now or d0 . d1 < (2 radii)^2 for the pair's offsets
                // d0 at the start and d1 at the end of the step: if the straight path from d0 to
                // d1 enters the circle of two radii with both ends outside it, its closest point
                // lies between them, at h < 2 radii from the centre, with d0 a distance u before
                // it and d1 a distance w past it, so d0 . d1 = h^2 - u w. This one product
                // dismisses most pairs.
                if (dx * dx + dy * dy >= MIN_D2
                        && (b.stepStartX - a.stepStartX) * dx + (b.stepStartY - a.stepStartY) * dy >= MIN_D2) {
                    continue;
                }
                resolvePair(a, b, dx, dy);
            }
        }
    }

    /**
     * Pushes a and b apart if they touch or crossed within this step, and takes out their closing
     * speed. (dx, dy) is b's position less a's.
     */
    private static void resolvePair(Player a, Player b, double dx, double dy) {
        double d2 = dx * dx + dy * dy;
        // The contact normal if they touched within the step, else NaN.
        double cnx = Double.NaN;
        double cny = 0;
        double d0x = b.stepStartX - a.stepStartX;
        double d0y = b.stepStartY - a.stepStartY;
        double d02 = d0x * d0x + d0y * d0y;
        if (d02 < MIN_D2) {
            // Touching already when the step began: that line is the contact normal.
            if (d02 > 1e-18) {
                double d0 = Math.sqrt(d02);
                cnx = d0x / d0;
                cny = d0y / d0;
            }
        } else {
            double t = Planar.firstContact(d0x, d0y, dx - d0x, dy - d0y, MIN_D);
            if (t == t) {
                cnx = (d0x + (dx - d0x) * t) / MIN_D;
                cny = (d0y + (dy - d0y) * t) / MIN_D;
            }
        }
        double nx;
        double ny;
        double overlap;
        if (cnx == cnx && dx * cnx + dy * cny < 0) {
            // The centres crossed the contact's tangent: push back to the side they met on.
            nx = cnx;
            ny = cny;
            overlap = MIN_D - (dx * nx + dy * ny);
        } else if (d2 >= MIN_D2) {
            return;
        } else {
            double d = Math.sqrt(d2);
            if (d < 1e-9) {
                // Exactly on top of each other: separate along the line between indices.
                nx = 1;
                ny = 0;
            } else {
                nx = dx / d;
                ny = dy / d;
            }
            overlap = MIN_D - d;
        }
        double sa = 1.0 + a.skills.fraction(Skill.STRENGTH);
        double sb = 1.0 + b.skills.fraction(Skill.STRENGTH);
        double wa = sb / (sa + sb);
        a.x -= nx * overlap * wa;
        a.y -= ny * overlap * wa;
        b.x += nx * overlap * (1 - wa);
        b.y += ny * overlap * (1 - wa);
        // Remove the closing part of their relative velocity.
        double rv = (b.vx - a.vx) * nx + (b.vy - a.vy) * ny;
        if (rv < 0) {
            a.vx += nx * rv * wa;
            a.vy += ny * rv * wa;
            b.vx -= nx * rv * (1 - wa);
            b.vy -= ny * rv * (1 - wa);
        }
    }
}
