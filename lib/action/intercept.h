// Intercept: go where the ball can first be controlled.
//
// The ball's path comes from the world model's intercept table (the one ball model). For each
// cycle k along it, GoToPoint decides whether self can be within the control radius (minus a
// noise margin) of the ball's position at k within k cycles, by the best of its strategies
// (turn and dash, back dash, side dash). The first such k is the reach point. If inertia
// alone gets there, self turns toward the ball instead (ready to kick); otherwise the plan's
// first command is sent (which may be a turn first, or a dash that stops short).
#pragma once

#include <vector>

#include "action/body_move.h"
#include "geom/vector2d.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d {

struct InterceptOptions {
    double margin = 0.15;  // kept inside the control radius against noise
    double max_power = 100.0;
    double stamina_floor = -1.0;  // see GoToOptions
    bool catch_area = false;      // goalie in his penalty area: the catchable area counts
};

struct InterceptPlan {
    int cycle = -1;  // -1: not within the ball path's horizon
    Vector2D point;
    GoPlan move;
    bool wait = false;  // inertia alone gets there: no dash needed
};

class Intercept {
  public:
    explicit Intercept(InterceptOptions options = {}) : opt_(options) {}

    // Reach point on `ball_path` (ball_path[k]: the ball at cycle k) for control radius
    // `control`. Cycle 0 means the ball is within reach now.
    InterceptPlan plan(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                       const std::vector<Vector2D>& ball_path, double control) const;
    // From the world model (its intercept table's ball path).
    InterceptPlan plan(const WorldModel& world) const;

    // False when the ball is already within reach or out of reach within the horizon.
    bool execute(const WorldModel& world, CommandBuffer& commands) const;

  private:
    InterceptOptions opt_;
};

// The world model's ball path over the intercept horizon.
std::vector<Vector2D> ballPath(const WorldModel& world);

}  // namespace ss2d
