package qsoccer.match;

/** The kinds of things the referee reports on the event stream. */
public enum EventType {
    /** Play starts or restarts from the centre spot. */
    KICK_OFF,
    /** A player took the ball under control (first touch succeeded). */
    CONTROL,
    /** A passing action (15-19) kicked the ball. */
    PASS,
    /** The next player to control a pass was a teammate of the passer. */
    PASS_COMPLETED,
    /** A shooting action (20-25) kicked the ball. */
    SHOT,
    /** A goalkeeper caught or parried a shot. */
    SAVE,
    /** A tackling action (26-27) reached the ball carrier; {@code success} says if the tackler's side won the ball. */
    TACKLE,
    /** The whole ball crossed a goal line between the posts and under the bar. */
    GOAL,
    /** The first half ended. */
    HALF_TIME,
    /** The match ended. */
    FULL_TIME
}
