package qsoccer.match;

/**
 * One thing that happened in a match.
 *
 * @param time      match time in seconds when it happened
 * @param type      what happened
 * @param side      the side it is credited to (the scoring side for a goal, the kicker's for a kick)
 * @param player    the acting player's index (0-21), or -1 when none
 * @param other     a second player (the receiver of a pass, the carrier in a tackle), or -1
 * @param actionId  the action (1-28) behind a kick or tackle, or 0
 * @param success   for a tackle: won; for a shot's save: the shot was on target; otherwise true
 */
public record MatchEvent(double time, EventType type, Side side, int player, int other, int actionId,
                         boolean success) {
}
