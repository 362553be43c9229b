// Kick skills on the kick table: smart kick, hold the ball, stop it, clear it.
// All need the ball within the kickable area (execute returns false otherwise) and a kick
// table built for our player type (build it once; rebuild when the type changes).
#pragma once

#include <optional>

#include "action/action_context.h"
#include "action/kick_table.h"
#include "geom/vector2d.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d {

// Sends the kick command of a KickSolution.
void sendKick(const KickSolution& k, CommandBuffer& commands);

// Give the ball a moved velocity toward `target` of `speed` in 1 to max_kicks kicks (this
// cycle's kick of the sequence; call again next cycle). Fails when the ball is not kickable,
// or when it cannot be made at least `min_speed` fast.
struct SmartKick {
    const KickTable* table = nullptr;
    Vector2D target;
    double speed = 3.0;
    int max_kicks = 3;
    double min_speed = 0.0;

    std::optional<KickSequence> plan(const ActionContext& ctx) const;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Keep the ball away from opponents: move it to the keep-away position (one kick) that is
// furthest from their reach, preferring one where it stays within reach for another cycle.
struct HoldBall {
    const KickTable* table = nullptr;
    // Prefer positions toward this point (our attack direction if unset).
    std::optional<Vector2D> face;

    // The keep-away position (absolute, next cycle) and its kick; nullopt if none.
    std::optional<std::pair<Vector2D, KickSolution>> plan(const ActionContext& ctx) const;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Stop the ball (or slow it as much as one kick can).
struct StopBall {
    // The kick; nullopt if not kickable.
    static std::optional<KickSolution> plan(const ActionContext& ctx);
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Clear the ball: the fastest kick in a direction away from our goal that keeps clear of
// opponents and does not roll out over a touchline.
struct ClearBall {
    // Chosen direction and kick, among the absolute directions from `min_dir` to `max_dir`
    // degrees (within +-kMaxDir: never back toward our goal line); nullopt if not kickable.
    static constexpr double kMaxDir = 85.0;
    static std::optional<std::pair<AngleDeg, KickSolution>> plan(const ActionContext& ctx,
                                                                 double min_dir = -kMaxDir,
                                                                 double max_dir = kMaxDir);
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
    // Whether a ball kicked from `from` toward `dir` passes in front of our goal within
    // `length` metres (the chain's passes use it too).
    static bool crossesOurGoalMouth(const Vector2D& from, const AngleDeg& dir,
                                    double length = 30.0);
    // Whether a ball kicked from `from` toward `dir`, rolling `roll` metres in all, crosses a
    // touchline before it stops; from within kOnLineMargin of a touchline, unless it goes at
    // least kMinInward degrees into the field.
    static bool leavesOverTouchline(const Vector2D& from, const AngleDeg& dir, double roll);
    static constexpr double kOnLineMargin = 1.0;  // metres
    static constexpr double kMinInward = 10.0;    // degrees
    // A direction's score is about its speed (up to 2.7) plus at most 0.3 for going forward.
    static constexpr double kOverTouchlinePenalty = 2.0;
    // A direction not looked at lately may hold a man we do not know: over kUnseenFrom cycles
    // (averaged over +-10 degrees) it blocks like one, up to kUnseenBlock 5 cycles later.
    // Against helios-base our kicks toward a player unseen for 6+ cycles were lost 57% of
    // the time, 12% when seen within 5 (wm_accuracy, one game).
    static constexpr double kUnseenFrom = 3.0;
    static constexpr double kUnseenBlock = 0.6;
};

}  // namespace ss2d
