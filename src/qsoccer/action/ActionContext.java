package qsoccer.action;

import java.util.SplittableRandom;

import qsoccer.geom.Angles;
import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.match.EventType;
import qsoccer.match.Formation;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.Role;
import qsoccer.match.Skill;
import qsoccer.perception.Memory;
import qsoccer.physics.Pitch;

/**
 * What a behaviour may use: the match (to move its own player and to ask for kicks and
 * tackles), the player's memory (for where everything else is), and the execution-noise stream.
 * Every query about other objects reads the memory, never the true positions.
 */
public final class ActionContext {
    /** Extrapolating a remembered ball's motion stops after this long. */
    static final double BALL_EXTRAPOLATION_LIMIT = 1.5;
    /** The fastest any kick leaves the foot, for the strongest shooter. */
    static final double MAX_KICK_SPEED = 34.0;
    /** A known opponent this near puts a kicker under pressure. */
    static final double PRESSURE_DISTANCE = 2.5;

    final Match match;
    final Memory[] memories;
    final SplittableRandom rng;

    /**
     * @param match    the match being played
     * @param memories one memory per player, indexed like the match's players
     * @param rng      the stream for execution noise (kick direction and power)
     */
    public ActionContext(Match match, Memory[] memories, SplittableRandom rng) {
        this.match = match;
        this.memories = memories;
        this.rng = rng;
    }

    /** The match. */
    public Match match() {
        return match;
    }

    /** Player i's memory. */
    public Memory memory(int i) {
        return memories[i];
    }

    double now() {
        return match.time();
    }

    boolean hasBall(Player p) {
        return match.controller() == p.index;
    }

    /** Where p believes the ball is now: the truth at his feet, else his memory moved on by its estimated velocity. */
    double ballX(Player p) {
        if (hasBall(p)) {
            return match.ball().x;
        }
        Memory m = memories[p.index];
        return clampX(m.x(Memory.BALL) + m.ballVx() * sinceBallSeen(m) * 0.8);
    }

    double ballY(Player p) {
        if (hasBall(p)) {
            return match.ball().y;
        }
        Memory m = memories[p.index];
        return clampY(m.y(Memory.BALL) + m.ballVy() * sinceBallSeen(m) * 0.8);
    }

    /** How long the remembered ball has rolled on since it was seen, up to the extrapolation limit. */
    private double sinceBallSeen(Memory m) {
        return Num.min(BALL_EXTRAPOLATION_LIMIT, Num.max(0, now() - m.seenAt(Memory.BALL)));
    }

    /** Whether p knows where the ball is (memory younger than 3 s, or at his feet). */
    boolean ballKnown(Player p) {
        return hasBall(p) || memories[p.index].known(Memory.BALL, now());
    }

    // Comparisons rather than Math.max/min, which cost two to three times as much here (they sort
    // out NaN and signed zeros); the result is the same for every input, NaN and -0.0 included.
    static double clampX(double x) {
        return x < -Pitch.HALF_LENGTH ? -Pitch.HALF_LENGTH : x > Pitch.HALF_LENGTH ? Pitch.HALF_LENGTH : x;
    }

    static double clampY(double y) {
        return y < -Pitch.HALF_WIDTH ? -Pitch.HALF_WIDTH : y > Pitch.HALF_WIDTH ? Pitch.HALF_WIDTH : y;
    }

    /** World x of an own-frame x' for p's side. */
    static double wx(Player p, double ownX) {
        return p.side.attackSign() * ownX;
    }

    /** World y of an own-frame y' for p's side. */
    static double wy(Player p, double ownY) {
        return p.side.attackSign() * ownY;
    }

    /** x of the goal p attacks. */
    static double oppGoalX(Player p) {
        return p.side.attackSign() * Pitch.HALF_LENGTH;
    }

    /** x of the goal p defends. */
    static double ownGoalX(Player p) {
        return -p.side.attackSign() * Pitch.HALF_LENGTH;
    }

    /**
     * p's formation position (world frame) given where he believes the ball is. When the
     * opponents have the ball (the referee's call) the team drops into a deeper, compact block:
     * defenders and midfielders 8 m, forwards 4 m.
     */
    double homeX(Player p) {
        Formation f = match.formation(p.side);
        int s = p.side.attackSign();
        double x = f.homeX(p.slot, s * ballX(p), s * ballY(p));
        if (match.lastControl() == p.side.opponent() && p.role != Role.GK) {
            x = Num.max(-Pitch.HALF_LENGTH + 8.0, x - (p.role == Role.ATT ? DROP_FORWARD : DROP_BLOCK));
        }
        return s * x;
    }

    /** How far the block drops without the ball, in metres. */
    static final double DROP_BLOCK = 8.0;
    static final double DROP_FORWARD = 4.0;

    double homeY(Player p) {
        Formation f = match.formation(p.side);
        int s = p.side.attackSign();
        return s * f.homeY(p.slot, s * ballX(p), s * ballY(p));
    }

    /** First index of p's opponents. */
    static int oppFirst(Player p) {
        return Match.first(p.side.opponent());
    }

    /** First index of p's teammates. */
    static int mateFirst(Player p) {
        return Match.first(p.side);
    }

    /** The known opponent nearest to (x, y), or -1. */
    int nearestKnownOpponent(Player p, double x, double y) {
        return nearestKnown(p, oppFirst(p), x, y, false);
    }

    /** The known teammate (not p) nearest to (x, y), or -1. */
    int nearestKnownTeammate(Player p, double x, double y) {
        return nearestKnown(p, mateFirst(p), x, y, false);
    }

    /** The known outfield opponent nearest to (x, y), or -1. */
    int nearestKnownOutfieldOpponent(Player p, double x, double y) {
        return nearestKnown(p, oppFirst(p), x, y, true);
    }

    private int nearestKnown(Player p, int first, double x, double y, boolean outfieldOnly) {
        Memory m = memories[p.index];
        double now = now();
        int best = -1;
        double bestD2 = Double.MAX_VALUE;
        for (int j = first; j < first + Match.TEAM_SIZE; j++) {
            if (j == p.index || !m.known(j, now) || (outfieldOnly && match.player(j).role == Role.GK)) {
                continue;
            }
            double d2 = Planar.dist2(m.x(j), m.y(j), x, y);
            if (d2 < bestD2) {
                bestD2 = d2;
                best = j;
            }
        }
        return best;
    }

    /** Distance from (x, y) to the nearest known opponent of p, or a large number if none is known. */
    double opponentGap(Player p, double x, double y) {
        int j = nearestKnownOpponent(p, x, y);
        if (j < 0) {
            return 100.0;
        }
        Memory m = memories[p.index];
        return Planar.dist(m.x(j), m.y(j), x, y);
    }

    /**
     * Whether no known opponent could step into a ground pass from p to (tx, ty): the room he
     * needs grows along the lane, 1.5 m at the passer's feet plus 0.12 m per metre of travel,
     * since the farther the ball has to roll the longer a defender has to reach it.
     */
    boolean laneSafe(Player p, double tx, double ty) {
        Memory m = memories[p.index];
        double now = now();
        double lx = tx - p.x;
        double ly = ty - p.y;
        double len2 = Num.max(1e-9, lx * lx + ly * ly);
        int first = oppFirst(p);
        for (int j = first; j < first + Match.TEAM_SIZE; j++) {
            if (!m.known(j, now)) {
                continue;
            }
            double ox = m.x(j) - p.x;
            double oy = m.y(j) - p.y;
            double t = Num.max(0, Num.min(1, (ox * lx + oy * ly) / len2));
            double along = t * Math.sqrt(len2);
            double room = 1.5 + 0.12 * along;
            if (Planar.dist2(ox, oy, t * lx, t * ly) < room * room) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether a known opponent stands in the first 6 m of the line from p toward (tx, ty),
     * within 1.5 m of it: a lofted ball is still low there and hits him.
     */
    boolean blockedAtTheFoot(Player p, double tx, double ty) {
        Memory m = memories[p.index];
        double now = now();
        double lx = tx - p.x;
        double ly = ty - p.y;
        double len = Num.max(1e-9, Math.sqrt(lx * lx + ly * ly));
        double ux = lx / len;
        double uy = ly / len;
        int first = oppFirst(p);
        for (int j = first; j < first + Match.TEAM_SIZE; j++) {
            if (!m.known(j, now)) {
                continue;
            }
            double ox = m.x(j) - p.x;
            double oy = m.y(j) - p.y;
            double along = ox * ux + oy * uy;
            if (along > 0 && along < 6.0 && Math.abs(ox * uy - oy * ux) < 1.5) {
                return true;
            }
        }
        return false;
    }

    /**
     * Whether a ball played from p toward (tx, ty) and running on past it would cross p's own
     * goal line near the goal mouth (within 2 m of a post): a miscontrolled back pass that way
     * is an own goal, so passers avoid it.
     */
    static boolean towardOwnGoal(Player p, double tx, double ty) {
        double gx = ownGoalX(p);
        double dx = tx - p.x;
        double dy = ty - p.y;
        if (dx * (gx - p.x) <= 0 || Math.abs(dx) < 1e-9) {
            return false;
        }
        double t = (gx - p.x) / dx;
        double y = p.y + dy * t;
        return Math.abs(y) < Pitch.GOAL_HALF_WIDTH + 2.0 && Math.abs(gx - p.x) < 40.0;
    }

    // ---- Kicking ------------------------------------------------------------------------------

    /** Gaussian noise of standard deviation one. */
    double gauss() {
        return rng.nextGaussian();
    }

    /**
     * Kicks the ball toward a bearing with a speed and elevation, after adding the execution noise
     * that the two skills shrink: direction (0.6 to 7 degrees), power (3 % to 13 %), scaled by
     * Consistence, worse the further the kick is from where the player faces and the nearer it
     * is struck to his hardest (0.6 to 1.4 times).
     */
    boolean kick(Player p, double bearing, double speed, double elevation, double spin,
                 Skill accuracy, Skill power, Action action, EventType type) {
        double acc = p.skills.fraction(accuracy);
        double pow = p.skills.fraction(power);
        double off = Math.abs(Angles.diff(bearing, p.heading));
        // Kicking across the body, on the run, or with an opponent at one's back is harder.
        double awkward = (1.0 + off / Math.PI * 1.5) * (1.0 + 0.5 * p.speed() / p.topSpeed)
                * (opponentGap(p, p.x, p.y) < PRESSURE_DISTANCE ? 1.5 : 1.0);
        // Power costs accuracy: a ball struck near one's hardest strays more than a firm pass.
        double effort = 0.6 + 0.8 * Num.min(1.0, speed / maxKickSpeed(p));
        double dirSigma = Angles.rad(0.6 + 6.4 * (1 - acc)) * p.noiseScale * awkward * effort;
        double powSigma = (0.03 + 0.10 * (1 - pow)) * p.noiseScale;
        double dir = bearing + gauss() * dirSigma;
        double el = Num.max(0, elevation + gauss() * dirSigma * 0.6);
        double sp = speed * (1 + gauss() * powSigma);
        double cap = maxKickSpeed(p);
        sp = Num.max(0.5, Num.min(cap, sp));
        double h = sp * Math.cos(el);
        int receiver = type == EventType.PASS ? p.actionTarget : -1;
        return match.kick(p.index, h * Math.cos(dir), h * Math.sin(dir), sp * Math.sin(el), spin,
                action.id(), type, receiver);
    }

    /** The hardest p can kick: Shoot Power lifts it from 22 m/s to 34 m/s. */
    static double maxKickSpeed(Player p) {
        return MAX_KICK_SPEED - 12.0 * (1 - p.skills.fraction(Skill.SHOOT_POWER));
    }

    /** Speed for a ground pass to arrive at distance d still rolling at a receivable pace. */
    double groundPassSpeed(double d) {
        double arrival = 7.0 + 0.15 * d;
        return match.physics().groundSpeedToReach(d, arrival);
    }

    /** Speed for a lofted ball at an elevation to land at distance d. */
    double loftedSpeed(double d, double elevation) {
        return match.physics().launchSpeedForCarry(Num.max(1.0, d), elevation);
    }

    /** Bearing from p to (x, y). */
    static double bearing(Player p, double x, double y) {
        return Math.atan2(y - p.y, x - p.x);
    }
}
