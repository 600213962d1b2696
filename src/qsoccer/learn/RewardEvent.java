package qsoccer.learn;

/** The things that can earn a learner a reward (thesis Figure 5-1 and the global goal). */
public enum RewardEvent {
    /** He scored. */
    SCORE,
    /** He got the ball into the opponent penalty area (carried it in, or a pass of his was taken there). */
    BALL_INTO_BOX,
    /** A pass of his reached a teammate. */
    PASS_COMPLETED,
    /** He lost the ball: the next player to control it after him was an opponent. */
    LOST_BALL,
    /** He put the ball into his own goal. */
    OWN_GOAL,
    /** He won the ball while his team did not have it. */
    WON_BALL,
    /** He reached his formation zone while his team did not have the ball. */
    RIGHT_ZONE,
    /** His team scored (the global goal, for every learner of the team). */
    TEAM_SCORED,
    /** His team conceded (the global goal, for every learner of the team). */
    TEAM_CONCEDED,
    /** His team won the match (for every learner of the team, at the final whistle). */
    TEAM_WIN
}
