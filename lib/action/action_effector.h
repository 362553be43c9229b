// The action effector: what the commands sent this cycle do to self and ball, so the next
// cycle's picture can be predicted (and skills can check their own effect). Noise free, with
// the one physics model; our frame. The ball is accelerated by our kick or tackle only if it
// is within reach now; a successful catch (probability taken as 1 inside the reliable area)
// stops it at the goalie's hands. Ball-self collisions are resolved like the server does.
#pragma once

#include <vector>

#include "physics/ball_model.h"
#include "physics/player_model.h"
#include "protocol/command_buffer.h"
#include "protocol/player_command.h"
#include "world/world_model.h"

namespace ss2d {

struct EffectPrediction {
    PlayerState self;  // after this cycle (neck included)
    BallState ball;
    bool kicked = false;    // our kick or tackle accelerated the ball
    bool caught = false;    // our catch takes the ball
    bool collided = false;  // self and ball overlap after moving
    double turn = 0.0;      // body rotation this cycle, degrees
};

// From the parsed commands (as read back from the datagram).
EffectPrediction predictEffect(const WorldModel& world, const std::vector<PlayerCommand>& commands);
// From the buffer the skills filled (it is composed and read back the same way).
EffectPrediction predictEffect(const WorldModel& world, const CommandBuffer& commands);
// Nothing commanded: where inertia alone takes self and ball.
EffectPrediction predictIdle(const WorldModel& world);

}  // namespace ss2d
