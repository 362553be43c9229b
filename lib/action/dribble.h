// Dribble: kick the ball ahead and dash after it, toward a target at a given dash power.
//
// With the ball kickable and the body facing the target, one kick sends the ball so that
// after n dashes (n from kMaxDashes down to 1) it is just in front of self again; each
// candidate is simulated with the physics model (self must not run into the ball on the way,
// opponents must not reach it first) and the longest one is taken. Facing away, self turns
// if the ball stays within reach, otherwise holds it. Between the kicks the dribble is an
// intercept of our own ball, and a kicked ball still within reach the next cycle (a short
// dribble's, kicked from beside or behind us) is run after, not kicked again: the second kick,
// from a standing start, only slowed it down.
#pragma once

#include <optional>

#include "action/action_context.h"
#include "action/kick_table.h"
#include "geom/vector2d.h"
#include "physics/kick_model.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d {

struct DribblePlan {
    enum Kind { Kick, Turn, Dash, Hold } kind = Kick;
    KickSolution kick;    // Kick
    int dashes = 0;       // dashes planned after the kick (Kick), or left to meet it (Dash)
    Vector2D meet;        // where the ball is met again (Kick)
    double moment = 0.0;  // Turn
};

struct Dribble {
    static constexpr int kMaxDashes = 6;
    // A ball rolling at least this fast ahead of us along the body is one we kicked to run
    // onto: the run goes on (Dash) while it meets us again unhindered.
    static constexpr double kMinRollSpeed = 0.2;
    // A kick's ball stays in the field this many cycles past the planned meeting.
    static constexpr int kLateCycles = 3;

    const KickTable* table = nullptr;
    Vector2D target;
    double dash_power = 100.0;
    double front = 0.6;  // how far ahead of the body the ball is met
    double dir_tolerance = 12.0;
    // The longest run after one kick: kMaxDashes for a dribble, more for a self pass (the
    // ball kicked well ahead into space).
    int max_dashes = kMaxDashes;

    // What to do with the ball kickable now; nullopt if not kickable.
    std::optional<DribblePlan> plan(const ActionContext& ctx) const;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;

  private:
    // Dashes straight on until the rolling ball is ours to kick again (it no longer runs
    // away), 0 if it is not rolling ahead of us or that run would not get it back cleanly.
    int runAfter(const ActionContext& ctx, double collide) const;
};

}  // namespace ss2d
