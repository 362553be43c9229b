#include "unmark.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

std::optional<UnmarkSpot> unmarkSpot(const chain::State& s, const chain::Context& ctx, int me,
                                     const Vector2D& home, const UnmarkOptions& o) {
    const chain::Player* self = s.teammate(me);
    if (!self || me == s.holder) return std::nullopt;
    const BallModel& ball = ctx.ball();
    constexpr double kPassSpeed = 2.5;  // a firm pass, under what one good kick gives
    std::vector<Vector2D> spots{home};
    if (o.previous && o.previous->dist(home) <= o.max_from_home + 1.0) spots.push_back(*o.previous);
    for (double r : {0.5 * o.max_from_home, o.max_from_home}) {
        for (int i = 0; i < o.directions; ++i) {
            spots.push_back(home + Vector2D::polar2vector(r, AngleDeg(360.0 * i / o.directions)));
        }
    }
    std::optional<UnmarkSpot> best;
    for (const Vector2D& p : spots) {
        if (!ServerParam::inPitch(p.x, p.y, 2.0)) {
            continue;
        }
        if (p.x > s.offside_x - 0.5 && p.x > s.ball.x) continue;  // he would be offside
        const double dist = s.ball.dist(p);
        if (dist < o.min_pass || dist > o.max_pass) continue;
        const int n = ball.cyclesToTravel(kPassSpeed, dist);
        if (n == BallModel::kNever) continue;
        const auto v0 = ball.firstSpeedFor(dist, n);
        if (!v0) continue;
        const int opp = ctx.opponentReach(s, s.ball, p, *v0, n);
        const int margin = opp - n;
        if (margin < 1) continue;
        // Upfield and toward their goal, a safe margin (up to 4 cycles counts), not far to run.
        const double run = ctx.reachCycles(*self, p);
        const double score = 0.4 * (p.x - home.x) + 1.5 * std::min(margin, 4) - 0.3 * p.dist(home) -
                             0.2 * run +
                             (o.previous && p.dist(*o.previous) < 0.5 ? o.keep_bonus : 0.0);
        if (!best || score > best->score) best = UnmarkSpot{p, margin, score};
    }
    return best;
}

}  // namespace ss2d
