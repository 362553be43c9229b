#pragma once

#include "chain_action/chain_state.h"
#include "world/world_model.h"

namespace ss2d::chain {

// An opponent this close to the ball leaves time for a single kick (the player's execution
// uses the same distance).
constexpr double kOneKickPressDist = 3.0;
// Whether a recently seen opponent is that close to the ball now (or a player of unknown team,
// seen this cycle or the last).
bool oneKickPressed(const WorldModel& wm);

// A player of unknown team (Side::Neutral) within this distance of the ball, seen in the last
// kUnknownMaxCount cycles, is planned against as an opponent. Most are felt within
// visible_distance outside the view cone, which the server reports without team or number:
// the opponent at the holder's back. Left out, he was a free way through for every plan.
constexpr double kUnknownNearBall = 15.0;
constexpr int kUnknownMaxCount = 3;

// Their goalie, when the model carries no track of him, is planned against where goalies stand: on
// the line from their goal centre to the ball, kUnseenGoalieOut metres out (half as far for a
// ball nearer than twice that). Helios-base's stood 6.3-6.9 m out, within 10 degrees of that
// line, half the time. Left out, every shot was as good as one at an empty goal: all of ours
// in two games were taken with him unseen, from the byline as readily as from the middle, and
// of our 24 shots from under 16 m in 40 games with passes into their area (the risky pass),
// 18 were taken with him (in the .rcg) at the ball's path a cycle or more before it.
constexpr double kUnseenGoalieOut = 6.5;
Vector2D unseenGoaliePosition(const Vector2D& ball);

// The type an opponent of unknown type is planned as: the quickest of the session's types
// (only the coach can infer their types, and their coach picks the quick ones).
const PlayerType* unknownOpponentType(const GameState& g);

// The planner's root state from the world model: the ball, us as the holder, the teammates
// seen within max_pos_count cycles (the receivers), every opponent the model still carries
// where it carries him (their goalie, untracked, where he stands), and the unknown players
// near the ball as opponents. Opponents seen 11-30 cycles ago count: replanned beside the true
// opponents, four games against helios-base had 100 of the 393 passes planned short of their
// third cut out by a true one with only those seen within 10 cycles, 77 of 376 with all;
// over 60 games (seeds 41-52) 15.3 balls lost a game in our third (16.8), 0.60 goals for and
// 1.30 against (0.65, 1.37).
State rootState(const WorldModel& wm, int max_pos_count = 10);

// The same picture with a teammate `holder` on the ball at `ball` (what he may do, for the
// unmark search). The root's kick limits and looked-at lanes are self's, so they are left out:
// self's kick speeds away from the ball are 0, and with them every pass of a pressed holder
// was out.
State teammateRootState(const WorldModel& wm, int holder, const Vector2D& ball);

}  // namespace ss2d::chain
