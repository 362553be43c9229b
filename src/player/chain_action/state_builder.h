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

// The planner's root state from the world model: the ball, us as the holder, the teammates and
// opponents the model has seen recently, and the unknown players near the ball as opponents.
State rootState(const WorldModel& wm, int max_pos_count = 10);

// The same picture with a teammate `holder` on the ball at `ball` (what he may do, for the
// unmark search). The root's kick limits and looked-at lanes are self's, so they are left out:
// self's kick speeds away from the ball are 0, and with them every pass of a pressed holder
// was out.
State teammateRootState(const WorldModel& wm, int holder, const Vector2D& ball);

}  // namespace ss2d::chain
