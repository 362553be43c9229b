#pragma once

#include <optional>
#include <vector>

#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/ball_model.h"

namespace ss2d {

// Someone who may go for the ball.
struct Interceptor {
    int id = 0;  // caller's handle (index into its player list, or -1 for self)
    Vector2D pos;
    Vector2D vel;
    std::optional<double> body;  // unknown: assume one turn
    const PlayerType* type = nullptr;
    double control_radius = 1.085;  // kickable area (catchable area for a goalie in his box)
    int pos_count = 0;              // how stale the position is, in cycles
};

struct InterceptResult {
    int id = 0;
    int cycle = -1;  // first cycle the interceptor can control the ball; -1: not within the horizon
    Vector2D point;  // where
};

// For the ball's predicted path, the first cycle each interceptor can control it: the cycles to
// turn toward the ball's position at cycle k (inertia slows turning while moving), plus the
// dashes to cover the rest (the type's dash-distance table), must not exceed k. Uses the one
// ball model. Stale players get the benefit of the doubt: their staleness is credited to them,
// up to kStaleCredit cycles.
class InterceptTable {
  public:
    static constexpr int kHorizon = 60;
    // At 3, a player not seen for a few cycles was taken for 3 cycles nearer the ball than he
    // may be: balls were left to teammates and conceded to opponents who were not there.
    // Against helios-base, 1 gave 3.9 goals against a game over 30 games on three seeds (3:
    // 4.3), with the ball in our third 0.36 of play (0.39).
    static constexpr int kStaleCredit = 1;

    void compute(const ServerParam& sp, const Vector2D& ball_pos, const Vector2D& ball_vel,
                 const std::vector<Interceptor>& interceptors);

    const std::vector<InterceptResult>& results() const { return results_; }
    // The ball's position at cycle k (k <= horizon).
    const Vector2D& ballAt(int k) const { return path_[static_cast<std::size_t>(k)]; }
    // The fastest of the results whose id passes `pick`, or nullptr.
    template <class Pick>
    const InterceptResult* fastest(Pick pick) const {
        const InterceptResult* best = nullptr;
        for (const auto& r : results_) {
            if (r.cycle < 0 || !pick(r.id)) continue;
            if (!best || r.cycle < best->cycle) best = &r;
        }
        return best;
    }

    // Cycles for one interceptor to reach `target` (turn + dash), exposed for tests and skills.
    // `dash` is the interceptor type's dash-distance table.
    static int reachCycles(const ServerParam& sp, const Interceptor& who, const Vector2D& target,
                           int after_cycles, const DashDistanceTable& dash);

  private:
    // Dash tables of the types seen in the last compute(), built once each.
    std::vector<std::pair<const PlayerType*, DashDistanceTable>> dash_tables_;
    std::vector<Vector2D> path_;
    std::vector<InterceptResult> results_;
};

}  // namespace ss2d
