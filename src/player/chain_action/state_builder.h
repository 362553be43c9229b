#pragma once

#include "chain_action/chain_state.h"
#include "world/world_model.h"

namespace ss2d::chain {

// An opponent this close to the ball leaves time for a single kick (the player's execution
// uses the same distance).
constexpr double kOneKickPressDist = 3.0;
// Whether a recently seen opponent is that close to the ball now.
bool oneKickPressed(const WorldModel& wm);

// The planner's root state from the world model: the ball, us as the holder, the teammates and
// opponents the model has seen recently.
State rootState(const WorldModel& wm, int max_pos_count = 10);

}  // namespace ss2d::chain
