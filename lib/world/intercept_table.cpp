#include "world/intercept_table.h"

#include <algorithm>
#include <cmath>

#include "geom/angle_deg.h"

namespace ss2d {

int InterceptTable::reachCycles(const ServerParam& sp, const Interceptor& who,
                                const Vector2D& target, int after_cycles,
                                const DashDistanceTable& dash) {
    const PlayerType& type = *who.type;
    // Where inertia alone takes him by then.
    const double decay = type.player_decay;
    const double carry = (1.0 - std::pow(decay, after_cycles)) / (1.0 - decay);
    const Vector2D drift = who.pos + who.vel * carry;
    const Vector2D rel = target - drift;
    const double dist = rel.r() - who.control_radius;
    if (dist <= 0.0) return 0;

    int turns = 0;
    if (!who.body) {
        turns = 1;
    } else {
        // No turn needed if the target lies within the control radius of the body line.
        const double diff = std::fabs(AngleDeg::normalize(rel.th().degree() - *who.body));
        const double allowed =
            std::max(12.0, AngleDeg::asin_deg(std::min(1.0, who.control_radius / rel.r())));
        if (diff > allowed) {
            // Short distances behind: a back dash beats turning round.
            if (diff > 140.0 && dist < 2.5) {
                return static_cast<int>(
                    std::ceil(dist / (type.dashAccelMax(sp) * sp.back_dash_rate + 1e-9)));
            }
            double speed = who.vel.r();
            double left = diff;
            while (left > allowed && turns < 4) {
                left -= type.effectiveTurn(sp.maxmoment, speed);
                speed *= decay;
                ++turns;
            }
        }
    }
    const int dashes = dash.cyclesToCover(dist);
    if (dashes == DashDistanceTable::kNever) return 1000;
    return turns + dashes;
}

void InterceptTable::compute(const ServerParam& sp, const Vector2D& ball_pos,
                             const Vector2D& ball_vel,
                             const std::vector<Interceptor>& interceptors) {
    const BallModel ball(sp);
    path_.resize(kHorizon + 1);
    BallState s{ball_pos, ball_vel};
    for (int k = 0; k <= kHorizon; ++k) {
        path_[static_cast<std::size_t>(k)] = s.pos;
        s = ball.step(s);
    }
    results_.clear();
    dash_tables_.clear();
    dash_tables_.reserve(interceptors.size());  // keeps the pointers below stable
    for (const Interceptor& who : interceptors) {
        InterceptResult r{who.id, -1, Vector2D()};
        if (!who.type) {
            results_.push_back(r);
            continue;
        }
        const DashDistanceTable* dash = nullptr;
        for (const auto& [t, table] : dash_tables_) {
            if (t == who.type) dash = &table;
        }
        if (!dash) {
            dash_tables_.emplace_back(who.type, who.type->dashDistanceTable(sp));
            dash = &dash_tables_.back().second;
        }
        const int credit = std::min(who.pos_count, kStaleCredit);
        for (int k = 0; k <= kHorizon; ++k) {
            const Vector2D& b = path_[static_cast<std::size_t>(k)];
            if (!ServerParam::inPitch(b.x, b.y, -3.0)) {
                break;  // out of the field: nobody gets it in play
            }
            if (reachCycles(sp, who, b, k, *dash) - credit <= k) {
                r.cycle = k;
                r.point = b;
                break;
            }
        }
        results_.push_back(r);
    }
}

}  // namespace ss2d
