package qsoccer.match;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import qsoccer.geom.Num;
import qsoccer.geom.Planar;
import qsoccer.physics.Ball;
import qsoccer.physics.BallParameters;
import qsoccer.physics.BallPhysics;
import qsoccer.physics.Pitch;

/**
 * The match world and its referee: 22 bodies and a ball stepped at a fixed time step, the clock
 * and its two halves, kick-offs, goals, possession, ball control, tackles and the keepers' saves.
 * It makes no decisions: behaviours steer players and ask for kicks and tackles; it resolves them
 * by physics and by the players' skills, drawing luck from its own seeded stream.
 */
public final class Match {
    /** The fixed time step in seconds. */
    public static final double DT = 0.05;
    /** Players per side. */
    public static final int TEAM_SIZE = 11;
    /** Players on the pitch. */
    public static final int PLAYERS = 2 * TEAM_SIZE;

    // Ball control. A ball above this height cannot be taken with feet or chest.
    static final double CONTROL_HEIGHT = 1.0;
    // How far in front of the body centre a controlled ball sits.
    static final double CARRY_OFFSET = Player.BODY_RADIUS + 0.11 + 0.12;
    // After a kick or a fumble the player cannot touch the ball again for this long.
    static final double NO_TOUCH_AFTER_KICK = 0.3;
    static final double NO_TOUCH_AFTER_FUMBLE = 0.5;
    // Tackle reach (true distance from body centre to ball) for standing and sliding tackles.
    public static final double TACKLE_REACH = 1.4;
    public static final double SLIDE_REACH = 2.4;
    static final double DOWN_AFTER_SLIDE = 1.2;
    static final double NO_TOUCH_AFTER_FAILED_TACKLE = 0.8;
    // A tackler who lost the duel is off balance for this long.
    static final double BEATEN_PAUSE = 0.4;
    // Teammates of a pass's receiver leave it alone while it moves faster than this.
    static final double LET_RUN_SPEED = 4.0;
    /** Below this height a pass in flight counts as rolling, and its path is read from its motion. */
    static final double PASS_ROLLING_HEIGHT = 0.3;
    /** A rolling pass slower than this (m/s) is over: the receiver stops running to its path. */
    static final double PASS_DEAD_SPEED = 1.0;

    private final Player[] players = new Player[PLAYERS];
    private final TeamSheet[] sheets = new TeamSheet[2];
    /** Each side's kick-off taker (slot in the team), fixed by the sheet. */
    private final int[] kickers = new int[2];
    private final Formation[] formations = new Formation[2];
    private final int[] keepers = new int[2];
    private final Ball ball = new Ball();
    private final BallParameters ballParams;
    private final BallPhysics physics;
    private final Ball scratch = new Ball();
    private final SplittableRandom rng;
    private final List<MatchListener> listeners = new ArrayList<>();

    private final double halfLength;
    private long tick;
    private int half = 1;
    private boolean over;

    private int controller = -1;
    private Side lastControl;
    private int lastToucher = -1;
    private final int[] score = new int[2];
    private final double[] possessionTime = new double[2];

    // Bookkeeping for the statistics' rules (SPEC Command line, match).
    private int pendingPasser = -1;
    private int shooter = -1;
    private double shotTime;
    // The pass in flight: its intended receiver and where the ball will land or stop.
    private int passReceiver = -1;
    private double passEndX;
    private double passEndY;
    private final Ball landed = new Ball();
    private int pendingTackler = -1;
    private int pendingTackleAction;

    // Ball position at the start of the current step, for swept pick-up tests.
    private double prevBallX;
    private double prevBallY;
    private double prevBallZ;

    /**
     * @param home    the home team (attacks +x)
     * @param away    the away team
     * @param minutes simulated match length in minutes, split in two halves
     * @param rng     the engine's own stream: control, tackles, saves
     */
    public Match(TeamSheet home, TeamSheet away, double minutes, SplittableRandom rng) {
        if (!(minutes > 0)) {
            throw new IllegalArgumentException("minutes must be positive");
        }
        this.halfLength = minutes * 60.0 / 2.0;
        this.rng = rng;
        this.ballParams = BallParameters.STANDARD;
        this.physics = new BallPhysics(ballParams);
        sheets[0] = home;
        sheets[1] = away;
        for (int s = 0; s < 2; s++) {
            formations[s] = new Formation(sheets[s].players());
            kickers[s] = KickOff.kickerSlot(sheets[s].players());
            Side side = s == 0 ? Side.HOME : Side.AWAY;
            for (int k = 0; k < TEAM_SIZE; k++) {
                int i = s * TEAM_SIZE + k;
                players[i] = new Player(i, side, k, sheets[s].players().get(k));
                if (players[i].role == Role.GK) {
                    keepers[s] = i;
                }
            }
        }
        kickOff(Side.HOME);
    }

    /** Adds a receiver of the event stream. */
    public void addListener(MatchListener l) {
        listeners.add(l);
    }

    // ---- Read access -------------------------------------------------------------------------

    /** Player by index: 0-10 home, 11-21 away, each in sheet order. */
    public Player player(int i) {
        return players[i];
    }

    /** The ball (read it; only the match moves it). */
    public Ball ball() {
        return ball;
    }

    /** The ball's constants. */
    public BallParameters ballParameters() {
        return ballParams;
    }

    /** The physics helpers, for behaviours that plan kicks. */
    public BallPhysics physics() {
        return physics;
    }

    /** The formation of a side. */
    public Formation formation(Side side) {
        return formations[side.ordinal()];
    }

    /** The team sheet of a side. */
    public TeamSheet sheet(Side side) {
        return sheets[side.ordinal()];
    }

    /** Match time in seconds since the start, counting both halves. */
    public double time() {
        return tick * DT;
    }

    /** Number of steps taken. */
    public long ticks() {
        return tick;
    }

    /** Length of one half in seconds. */
    public double halfLength() {
        return halfLength;
    }

    /** 1 or 2. */
    public int half() {
        return half;
    }

    /** Whether the final whistle has gone. */
    public boolean isOver() {
        return over;
    }

    /** Index of the player who controls the ball now, or -1 when it is loose. */
    public int controller() {
        return controller;
    }

    /** The side that last controlled the ball (the referee's call), or null before the first touch after a kick-off. */
    public Side lastControl() {
        return lastControl;
    }

    /** Goals of a side. */
    public int goals(Side side) {
        return score[side.ordinal()];
    }

    /** Seconds of play in which the side was the last to control the ball. */
    public double possessionSeconds(Side side) {
        return possessionTime[side.ordinal()];
    }

    /** Index of a side's goalkeeper (everyone can tell him by his shirt). */
    public int keeper(Side side) {
        return keepers[side.ordinal()];
    }

    /** First index of a side's players. */
    public static int first(Side side) {
        return side == Side.HOME ? 0 : TEAM_SIZE;
    }

    // ---- Stepping ------------------------------------------------------------------------------

    /** Advances the world by one time step. */
    public void step() {
        if (over) {
            return;
        }
        double now = time();
        if (shooter >= 0) {
            Player k = players[keepers[players[shooter].side.opponent().ordinal()]];
            Goalkeeping.reflex(k, ball, now, now - shotTime);
        } else if (controller < 0) {
            Goalkeeping.coverLooseBall(ball, now, players[keepers[Side.HOME.ordinal()]],
                    players[keepers[Side.AWAY.ordinal()]]);
        }
        if (passReceiver >= 0) {
            receiverReflex();
        }
        for (Player p : players) {
            Motion.move(p, now, controller == p.index);
        }
        Motion.separate(players);
        if (controller >= 0) {
            carryBall(players[controller]);
        } else {
            prevBallX = ball.x;
            prevBallY = ball.y;
            prevBallZ = ball.z;
            int flags = physics.step(ball, DT);
            boolean scored = (flags & (BallPhysics.GOAL_PLUS_X | BallPhysics.GOAL_MINUS_X)) != 0;
            // A touch on the way comes before a goal in the same step (taken, caught, parried or
            // fumbled, the goal is void): only strictly before the whole ball is over the line.
            if (!resolvePickUp(now, scored ? goalLineT() : 1.0, scored) && scored) {
                goal((flags & BallPhysics.GOAL_PLUS_X) != 0 ? Side.HOME : Side.AWAY);
                advanceClock();
                return;
            }
        }
        if (lastControl != null) {
            possessionTime[lastControl.ordinal()] += DT;
        }
        advanceClock();
    }

    private void advanceClock() {
        tick++;
        double t = time();
        if (half == 1 && t >= halfLength - 1e-9) {
            emit(EventType.HALF_TIME, null, -1, -1, 0, true);
            half = 2;
            kickOff(Side.AWAY);
        } else if (half == 2 && t >= 2 * halfLength - 1e-9) {
            over = true;
            emit(EventType.FULL_TIME, null, -1, -1, 0, true);
        }
    }

    private void carryBall(Player p) {
        ball.x = p.x + p.cosHeading() * CARRY_OFFSET;
        ball.y = p.y + p.sinHeading() * CARRY_OFFSET;
        ball.z = ballParams.radius();
        ball.vx = p.vx;
        ball.vy = p.vy;
        ball.vz = 0;
        ball.spin = 0;
        // A carried ball stays on the pitch even when the carrier leans over a line.
        double lx = Pitch.HALF_LENGTH - ballParams.radius();
        double ly = Pitch.HALF_WIDTH - ballParams.radius();
        ball.x = Num.max(-lx, Num.min(lx, ball.x));
        ball.y = Num.max(-ly, Num.min(ly, ball.y));
    }

    /**
     * The player who can take a loose ball this step, if any, and whether his touch holds; returns
     * whether anyone touched it. With {@code beforeGoal} the ball crossed a goal line this step:
     * only the part of its path strictly before {@code tMax}, where the whole ball is over, is
     * open, and a touch first puts the ball back where he met it.
     */
    private boolean resolvePickUp(double now, double tMax, boolean beforeGoal) {
        if (beforeGoal && tMax <= 0) {
            return false;
        }
        int best = -1;
        double bestT = 2;
        double bestZ = 0;
        for (Player p : players) {
            if (now < p.downUntil || now < p.noTouchUntil) {
                continue;
            }
            boolean keeperHands = isKeeperInOwnArea(p);
            if (passReceiver >= 0 && p.index != passReceiver && p.side == players[passReceiver].side
                    && ball.speed() > LET_RUN_SPEED && !keeperHands) {
                // A pass meant for a teammate: let it run (never past one's own keeper, though).
                continue;
            }
            // The intended receiver expects the ball and meets it with his full reach; anyone
            // else has to react to it, which a fast ball does not allow.
            double reach = keeperHands ? keeperHandsReach(p, now) : p.index == passReceiver ? p.footReach : interceptReach(p);
            double t = Planar.closestT(p.x, p.y, prevBallX, prevBallY, ball.x, ball.y);
            if (beforeGoal && t >= tMax) {
                // His nearest point is over the line already; just before it he may still reach.
                t = Num.max(0, tMax - 1e-9);
            }
            double bx = prevBallX + t * (ball.x - prevBallX);
            double by = prevBallY + t * (ball.y - prevBallY);
            double bz = prevBallZ + t * (ball.z - prevBallZ);
            double maxZ = keeperHands ? p.headReachHeight + 0.2 : CONTROL_HEIGHT;
            if (bz > maxZ) {
                continue;
            }
            if (Planar.dist2(p.x, p.y, bx, by) > reach * reach) {
                continue;
            }
            if (t < bestT) {
                bestT = t;
                best = p.index;
                bestZ = bz;
            }
        }
        if (best < 0) {
            return false;
        }
        if (beforeGoal) {
            ball.x = prevBallX + bestT * (ball.x - prevBallX);
            ball.y = prevBallY + bestT * (ball.y - prevBallY);
            ball.z = Num.max(ballParams.radius(), prevBallZ + bestT * (ball.z - prevBallZ));
        }
        Player p = players[best];
        best = settleContest(p);
        p = players[best];
        if (isKeeperInOwnArea(p) && shooter >= 0 && players[shooter].side != p.side) {
            keeperMeetsShot(p);
            return true;
        }
        firstTouch(p, bestZ, now);
        return true;
    }

    /** The fraction of this step's path (taken straight) at which the whole ball is over a goal line. */
    private double goalLineT() {
        double line = Math.copySign(Pitch.HALF_LENGTH + ballParams.radius(), ball.x);
        double dx = ball.x - prevBallX;
        if (Math.abs(dx) < 1e-12) {
            return 0;
        }
        return Num.max(0, Num.min(1, (line - prevBallX) / dx));
    }

    /**
     * How far from his body a player can stop a loose ball at his feet: his full reach for a
     * slow ball, shrinking for a fast one that gives him no time to step across (half at 18 m/s).
     */
    private double interceptReach(Player p) {
        double rvx = ball.vx - p.vx;
        double rvy = ball.vy - p.vy;
        double rel = Math.sqrt(rvx * rvx + rvy * rvy);
        return p.footReach / (1.0 + Num.max(0.0, rel - 6.0) / 12.0);
    }

    /** When an opponent is also within reach of the ball, the stronger challenge is likelier to win it. */
    private int settleContest(Player p) {
        Player rival = null;
        double bestD2 = Double.MAX_VALUE;
        for (Player q : players) {
            if (q.side == p.side || time() < q.downUntil || time() < q.noTouchUntil) {
                continue;
            }
            double d2 = Planar.dist2(q.x, q.y, ball.x, ball.y);
            if (d2 <= q.footReach * q.footReach && d2 < bestD2) {
                bestD2 = d2;
                rival = q;
            }
        }
        if (rival == null) {
            return p.index;
        }
        double wp = Odds.duelStrength(p);
        double wq = Odds.duelStrength(rival);
        return rng.nextDouble() * (wp + wq) < wp ? p.index : rival.index;
    }

    private void firstTouch(Player p, double height, double now) {
        double rvx = ball.vx - p.vx;
        double rvy = ball.vy - p.vy;
        double rel = Math.sqrt(rvx * rvx + rvy * rvy + ball.vz * ball.vz);
        if (rng.nextDouble() >= Odds.firstTouchFailure(p, rel, height)) {
            takeControl(p);
        } else {
            fumble(p, now);
        }
    }

    private void fumble(Player p, double now) {
        // The ball squirms off the body: slower, in a new direction.
        double speed = ball.speed() * (0.3 + 0.3 * rng.nextDouble()) + 1.0;
        double dir = Math.atan2(ball.vy, ball.vx) + Math.PI + (rng.nextDouble() - 0.5) * Math.PI * 1.4;
        ball.vx = Math.cos(dir) * speed;
        ball.vy = Math.sin(dir) * speed;
        ball.vz = Num.max(0, ball.vz) * 0.3;
        ball.spin = 0;
        p.noTouchUntil = now + NO_TOUCH_AFTER_FUMBLE;
        lastToucher = p.index;
        shooter = -1;
    }

    private void takeControl(Player p) {
        passReceiver = -1;
        controller = p.index;
        lastToucher = p.index;
        lastControl = p.side;
        shooter = -1;
        emit(EventType.CONTROL, p.side, p.index, -1, 0, true);
        if (pendingPasser >= 0) {
            Player passer = players[pendingPasser];
            if (passer.side == p.side && passer.index != p.index) {
                emit(EventType.PASS_COMPLETED, p.side, passer.index, p.index, passer.action, true);
            }
            pendingPasser = -1;
        }
        if (pendingTackler >= 0) {
            Player t = players[pendingTackler];
            emit(EventType.TACKLE, t.side, t.index, -1, pendingTackleAction, t.side == p.side);
            pendingTackler = -1;
        }
        carryBall(p);
    }

    /**
     * The intended receiver of a pass in flight comes to meet it, as any footballer does once
     * the ball is played to him: he runs to the nearest point of its path between where it is and
     * where it will land or stop.
     */
    private void receiverReflex() {
        if (controller >= 0) {
            passReceiver = -1;
            return;
        }
        Player r = players[passReceiver];
        if (time() < r.downUntil) {
            return;
        }
        double endX = passEndX;
        double endY = passEndY;
        if (ball.z < PASS_ROLLING_HEIGHT) {
            // On the ground the path is where the ball now rolls, which a bounce off a wall or a
            // deflection may have changed; a ball that has all but stopped is no pass any more,
            // just a loose ball for whoever goes for it.
            double h = Math.sqrt(ball.vx * ball.vx + ball.vy * ball.vy);
            if (h < PASS_DEAD_SPEED) {
                passReceiver = -1;
                return;
            }
            double d = physics.rollingDistance(h);
            endX = Num.max(-Pitch.HALF_LENGTH, Num.min(Pitch.HALF_LENGTH, ball.x + ball.vx / h * d));
            endY = Num.max(-Pitch.HALF_WIDTH, Num.min(Pitch.HALF_WIDTH, ball.y + ball.vy / h * d));
        }
        double t = Planar.closestT(r.x, r.y, ball.x, ball.y, endX, endY);
        double tx = ball.x + t * (endX - ball.x);
        double ty = ball.y + t * (endY - ball.y);
        r.runTo(tx, ty, r.topSpeed);
    }

    /** Whether p is a goalkeeper standing in his own penalty area, where he may use his hands. */
    public boolean isKeeperInOwnArea(Player p) {
        return Goalkeeping.inOwnArea(p);
    }

    /**
     * A keeper's reach with his hands now: against an opponent's shot it depends on the time since
     * it was struck; otherwise (a loose ball, a pass, his own side's shot) it is his full reach.
     */
    double keeperHandsReach(Player k, double now) {
        if (shooter < 0 || players[shooter].side == k.side) {
            return Goalkeeping.reach(k);
        }
        return Goalkeeping.handsReach(k, now - shotTime);
    }

    private void keeperMeetsShot(Player k) {
        Player s = players[shooter];
        scratch.set(prevBallX, prevBallY, prevBallZ, ball.vx, ball.vy, ball.vz);
        scratch.spin = ball.spin;
        boolean onTarget = physics.wouldScore(scratch, s.side.attackSign(), 4.0, DT);
        double accept = k.skills.fraction(Skill.ACCEPT_BALL);
        double balance = k.skills.fraction(Skill.BALANCE);
        double dist = Planar.dist(k.x, k.y, ball.x, ball.y);
        double speed = ball.speed();
        // Catching: sure hands (Accept Ball, Balance) against a fast shot at full stretch.
        double pCatch = 0.75 + 0.2 * (accept + balance) / 2 - 0.025 * Num.max(0, speed - 12)
                - 0.25 * Num.max(0, dist - 0.8);
        pCatch = Num.max(0.05, Num.min(0.97, pCatch / k.noiseScale));
        emit(EventType.SAVE, k.side, k.index, s.index, 0, onTarget);
        shooter = -1;
        if (rng.nextDouble() < pCatch) {
            takeControl(k);
            return;
        }
        // Parry: the ball comes off the hands away from goal, slower, often up.
        double out = k.side.attackSign();
        double sp = speed * (0.25 + 0.25 * rng.nextDouble());
        double dir = (out > 0 ? 0 : Math.PI) + (rng.nextDouble() - 0.5) * Math.PI * 0.9;
        ball.vx = Math.cos(dir) * sp;
        ball.vy = Math.sin(dir) * sp;
        ball.vz = Math.abs(ball.vz) * 0.3 + rng.nextDouble() * 3.0;
        ball.spin = 0;
        lastToucher = k.index;
        k.noTouchUntil = time() + NO_TOUCH_AFTER_FUMBLE;
    }

    // ---- Requests from behaviours ---------------------------------------------------------------

    /** Whether player i could kick the ball now: he controls it, or it is loose within his reach and height. */
    public boolean canPlayBall(int i) {
        Player p = players[i];
        double now = time();
        if (controller == i) {
            return true;
        }
        if (controller >= 0 || now < p.downUntil || now < p.noTouchUntil) {
            return false;
        }
        double reach = p.footReach + 0.25;
        return Planar.dist2(p.x, p.y, ball.x, ball.y) <= reach * reach && ball.z <= p.headReachHeight;
    }

    /**
     * Kicks (or heads) the ball with a velocity the behaviour computed, noise included.
     *
     * @param type {@link EventType#PASS}, {@link EventType#SHOT} or null for other touches
     * @return false when the player cannot play the ball now
     */
    public boolean kick(int i, double vx, double vy, double vz, double spin, int actionId, EventType type) {
        return kick(i, vx, vy, vz, spin, actionId, type, -1);
    }

    /**
     * Kicks the ball as {@link #kick(int, double, double, double, double, int, EventType)} does; a
     * pass names its intended {@code receiver} (or -1), who then moves to meet it, while his
     * teammates let a moving pass run past them.
     */
    public boolean kick(int i, double vx, double vy, double vz, double spin, int actionId, EventType type,
                        int receiver) {
        if (!canPlayBall(i)) {
            return false;
        }
        Player p = players[i];
        // A first-time kick is a touch, as a controlled touch is in takeControl: it completes a
        // teammate's pass (a volley or a header played on) and settles a tackle that knocked the
        // ball loose. (After a controlled touch both are settled already.)
        if (pendingPasser >= 0) {
            Player passer = players[pendingPasser];
            if (passer.side == p.side && passer.index != i) {
                emit(EventType.PASS_COMPLETED, p.side, passer.index, i, passer.action, true);
            }
        }
        if (pendingTackler >= 0) {
            Player t = players[pendingTackler];
            emit(EventType.TACKLE, t.side, t.index, -1, pendingTackleAction, t.side == p.side);
        }
        if (controller == i) {
            // The ball leaves from in front of the feet.
            carryBall(p);
        }
        controller = -1;
        ball.vx = vx;
        ball.vy = vy;
        ball.vz = vz;
        ball.spin = spin;
        lastToucher = i;
        lastControl = p.side;
        p.noTouchUntil = time() + NO_TOUCH_AFTER_KICK;
        pendingTackler = -1;
        pendingPasser = type == EventType.PASS ? i : -1;
        shooter = type == EventType.SHOT ? i : -1;
        shotTime = time();
        passReceiver = -1;
        if (type == EventType.PASS && receiver >= 0 && receiver != i && players[receiver].side == p.side) {
            passReceiver = receiver;
            if (vz > 1.0) {
                physics.landing(ball, DT, landed);
                passEndX = landed.x;
                passEndY = landed.y;
            } else {
                double h = Math.sqrt(vx * vx + vy * vy);
                double d = h > 1e-9 ? physics.rollingDistance(h) : 0;
                passEndX = ball.x + (h > 1e-9 ? vx / h * d : 0);
                passEndY = ball.y + (h > 1e-9 ? vy / h * d : 0);
            }
        }
        if (type != null) {
            emit(type, p.side, i, -1, actionId, true);
        }
        return true;
    }

    /**
     * A tackle on the ball carrier. A slide puts the tackler on the ground, won or lost; out of
     * reach it misses; within reach Tackle (or Sliding), Aggressive, Strength and Defensive meet
     * Dribble, Balance and Strength. A won standing tackle usually takes the ball; a slide knocks
     * it loose.
     *
     * @return whether the tackle reached the carrier (the duel was fought)
     */
    public boolean tackle(int i, boolean sliding, int actionId) {
        Player t = players[i];
        double now = time();
        // A beaten or just-robbed player needs his moment before he can challenge again.
        if (now < t.downUntil || now < t.noTouchUntil || controller < 0 || players[controller].side == t.side) {
            return false;
        }
        Player c = players[controller];
        double reach = sliding ? SLIDE_REACH : TACKLE_REACH;
        boolean inReach = Planar.dist2(t.x, t.y, ball.x, ball.y) <= reach * reach;
        if (sliding) {
            t.downUntil = now + DOWN_AFTER_SLIDE;
        }
        if (!inReach) {
            return false;
        }
        if (rng.nextDouble() >= Odds.tackleWin(t, c, sliding)) {
            // Beaten: he needs a moment to recover before he can turn and chase.
            t.noTouchUntil = now + NO_TOUCH_AFTER_FAILED_TACKLE;
            t.downUntil = Num.max(t.downUntil, now + BEATEN_PAUSE);
            emit(EventType.TACKLE, t.side, i, c.index, actionId, false);
            return true;
        }
        if (!sliding && rng.nextDouble() < 0.7) {
            controller = -1;
            // The robbed carrier is off balance: he cannot win it straight back.
            c.noTouchUntil = now + NO_TOUCH_AFTER_FAILED_TACKLE;
            takeControlAfterTackle(t, actionId);
            return true;
        }
        // The ball is knocked loose; whoever controls it next decides if the tackle was won.
        controller = -1;
        double dir = t.heading + (rng.nextDouble() - 0.5) * 1.6;
        double sp = sliding ? 5 + 4 * rng.nextDouble() : 3 + 3 * rng.nextDouble();
        ball.vx = Math.cos(dir) * sp;
        ball.vy = Math.sin(dir) * sp;
        ball.vz = 0;
        lastToucher = i;
        c.noTouchUntil = now + NO_TOUCH_AFTER_FUMBLE;
        pendingTackler = i;
        pendingTackleAction = actionId;
        return true;
    }

    private void takeControlAfterTackle(Player t, int actionId) {
        passReceiver = -1;
        emit(EventType.TACKLE, t.side, t.index, -1, actionId, true);
        pendingTackler = -1;
        pendingPasser = -1;
        controller = t.index;
        lastToucher = t.index;
        lastControl = t.side;
        shooter = -1;
        emit(EventType.CONTROL, t.side, t.index, -1, 0, true);
        carryBall(t);
    }

    // ---- Restarts --------------------------------------------------------------------------------

    private void goal(Side scorer) {
        score[scorer.ordinal()]++;
        boolean fromShot = shooter >= 0 && players[shooter].side == scorer;
        emit(EventType.GOAL, scorer, lastToucher, fromShot ? shooter : -1, 0, fromShot);
        kickOff(scorer.opponent());
    }

    /** Puts both teams in their halves and the ball on the centre spot, for {@code kicking} to start. */
    private void kickOff(Side kicking) {
        controller = -1;
        lastControl = null;
        lastToucher = -1;
        pendingPasser = -1;
        passReceiver = -1;
        shooter = -1;
        pendingTackler = -1;
        ball.set(0, 0, ballParams.radius(), 0, 0, 0);
        ball.spin = 0;
        KickOff.lineUp(players, formations, kickers, kicking, time());
        emit(EventType.KICK_OFF, kicking, first(kicking) + kickers[kicking.ordinal()], -1, 0, true);
    }

    private void emit(EventType type, Side side, int player, int other, int actionId, boolean success) {
        if (listeners.isEmpty()) {
            return;
        }
        MatchEvent e = new MatchEvent(time(), type, side, player, other, actionId, success);
        for (int i = 0; i < listeners.size(); i++) {
            listeners.get(i).onEvent(e);
        }
    }

    // ---- Test and tool support ------------------------------------------------------------------

    /** Places the ball (loose) for constructed situations in tests and tools. */
    public void placeBall(double x, double y, double z, double vx, double vy, double vz) {
        controller = -1;
        ball.set(x, y, z, vx, vy, vz);
        ball.spin = 0;
    }

    /** Gives the ball to a player, for constructed situations in tests and tools. */
    public void giveBall(int i) {
        controller = i;
        lastControl = players[i].side;
        lastToucher = i;
        carryBall(players[i]);
    }

    /** Sets the referee's call of who had the ball last, for constructed situations. */
    public void setLastControl(Side side) {
        lastControl = side;
    }
}
