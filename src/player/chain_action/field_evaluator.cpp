#include "chain_action/field_evaluator.h"

#include <algorithm>
#include <cmath>

namespace ss2d::chain {

double FieldEvaluator::offensiveRisk(const State& s, const Context& ctx) const {
    int fastest = 1000;
    for (const Player& o : s.theirs) {
        fastest = std::min(fastest, ctx.reachCycles(o, s.ball) - o.staleCredit());
    }
    fastest = std::max(fastest, 0);
    return fastest < static_cast<int>(w_.ore.size()) ? w_.ore[static_cast<std::size_t>(fastest)]
                                                     : 0.0;
}

double FieldEvaluator::goalBonus(const Vector2D& ball) const {
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    const double bonus = std::max(0.0, w_.goal_bonus_radius - ball.dist(goal));
    if (bonus <= 0.0) return 0.0;
    // The value's shape, not physics: the default goal mouth (the evaluator has no parameters).
    const double half = 0.5 * ServerParam::DEFAULT_GOAL_WIDTH;
    const double dx = ServerParam::PITCH_HALF_LENGTH - ball.x;
    const double opening =
        std::fabs(AngleDeg::atan2_deg(half - ball.y, dx) - AngleDeg::atan2_deg(-half - ball.y, dx));
    return bonus * std::min(1.0, opening / w_.full_bonus_angle);
}

double FieldEvaluator::evaluate(const State& s, const std::vector<Action>& path,
                                const Context& ctx) const {
    // A chain with actions that may fail (Action::success < 1) is worth what it leads to as
    // often as it comes off, and, each time it fails, a ball of theirs where it failed.
    const bool shot = !path.empty() && path.back().kind == Kind::Shoot;
    double reach = 1.0;
    double lost = 0.0;
    for (std::size_t i = 0; i + (shot ? 1 : 0) < path.size(); ++i) {
        const Action& a = path[i];
        if (a.success >= 1.0) continue;
        lost += reach * (1.0 - a.success) * (a.target.x - w_.lost_ball_penalty);
        reach *= a.success;
    }
    return reach * evaluateSure(s, path, ctx) + lost;
}

double FieldEvaluator::evaluateSure(const State& s, const std::vector<Action>& path,
                                    const Context& ctx) const {
    const bool shot = !path.empty() && path.back().kind == Kind::Shoot;
    if (shot) {
        const double p = path.back().success;
        return w_.goal_value * p + w_.missed_shot_value * (1.0 - p) -
               w_.per_action * static_cast<double>(path.size());
    }
    double v = s.ball.x + goalBonus(s.ball);
    if (s.holder == 0) {
        v -= w_.lost_ball_penalty;
    } else {
        v -= offensiveRisk(s, ctx);
    }
    if (!path.empty() && path.front().kind == Kind::Hold) v -= ctx.holdPenalty();
    for (const Action& a : path) v -= a.cost;
    return v - w_.per_action * static_cast<double>(path.size());
}

}  // namespace ss2d::chain
