#include "chain_action/field_evaluator.h"

#include <algorithm>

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

double FieldEvaluator::evaluate(const State& s, const std::vector<Action>& path,
                                const Context& ctx) const {
    const bool shot = !path.empty() && path.back().kind == Kind::Shoot;
    if (shot) {
        const double p = path.back().success;
        return w_.goal_value * p + w_.missed_shot_value * (1.0 - p) -
               w_.per_action * static_cast<double>(path.size());
    }
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    double v = s.ball.x + std::max(0.0, w_.goal_bonus_radius - s.ball.dist(goal));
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
