// Body movement skills: turn to an angle or a point, and go to a point.
//
// Go to a point compares three ways of getting there, each simulated with the physics model
// (noise free) until self is within the tolerance:
//   Forward  turn toward the target when it is more than kDashDirLimit off the body line,
//            otherwise dash with a small dash direction straight at it;
//   Back     the same with the back toward the target (dash direction 180, back_dash_rate);
//   Omni     never turn: dash with the direction of the target (side dashes, dash_angle_step).
// The fastest wins (ties: Forward, then Back, then Omni); its first command is sent and its
// cycle count is the prediction. Dash powers stop short of overshooting, are capped by
// max_power, and fall to what the recovery replaces when the stamina nears the floor.
#pragma once

#include "action/action_context.h"
#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d {

// Moment that turns the body by `angle` at the current speed (clamped to the moment range).
double turnMomentFor(const PlayerModel& pm, const PlayerState& s, double angle);

// Turn the body toward a global direction; false when already within `tolerance` degrees.
struct TurnToAngle {
    AngleDeg target;
    double tolerance = 1.0;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Turn the body toward a point, seen from where inertia takes us next cycle.
struct TurnToPoint {
    Vector2D point;
    double tolerance = 1.0;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

struct GoToOptions {
    double tolerance = 0.5;    // arrived within this distance
    double max_power = 100.0;  // dash power cap
    bool back_dash = true;
    bool omni_dash = true;
    double omni_max_dist = 4.0;  // side dashes only for short distances
    // Dash only what the recovery replaces below this stamina; < 0: recover_dec_thr
    // * stamina_max plus a margin, so that recovery is never lost; 0: no reserve.
    double stamina_floor = -1.0;
};

enum class GoStrategy { Forward, Back, Omni };

// One cycle's body command of a movement (None: within tolerance; Drift: inertia alone gets
// there this cycle, no command needed).
struct MoveStep {
    enum Kind { None, Drift, Turn, Dash } kind = None;
    double power = 0.0;
    double dir = 0.0;     // dash direction relative to the body
    double moment = 0.0;  // turn moment
};

struct GoPlan {
    MoveStep first;
    GoStrategy strategy = GoStrategy::Forward;
    int cycles = -1;  // cycles until within tolerance; -1: not within the limit
};

class GoToPoint {
  public:
    static constexpr double kDashDirLimit = 20.0;  // larger errors are turned away first
    static constexpr int kMaxCycles = 100;

    explicit GoToPoint(const Vector2D& target, GoToOptions options = {})
        : target_(target), opt_(options) {}

    const Vector2D& target() const { return target_; }
    const GoToOptions& options() const { return opt_; }

    // Best strategy from state s; `max_cycles` bounds the simulations.
    GoPlan plan(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                int max_cycles = kMaxCycles) const;
    // Cycles a fixed strategy needs (-1: more than max_cycles).
    int simulate(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                 GoStrategy strategy, int max_cycles) const;
    // One step of a fixed strategy.
    MoveStep step(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                  GoStrategy strategy) const;

    // Sends the first command of the plan; false when arrived (or inertia arrives).
    bool execute(const WorldModel& world, CommandBuffer& commands) const;

  private:
    double powerCap(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s) const;

    Vector2D target_;
    GoToOptions opt_;
};

// The state after one MoveStep (noise free).
PlayerState applyMove(const PlayerModel& pm, const PlayerState& s, const MoveStep& m);
// Writes the command of a MoveStep; false for None and Drift.
bool sendMove(const MoveStep& m, CommandBuffer& commands);

}  // namespace ss2d
