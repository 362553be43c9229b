#include "physics/tackle_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

// The server treats a reach at or below this as "no tackle in that direction".
constexpr double kMinTackleDist = 1.0e-5;

}  // namespace

TackleModel::TackleModel(const ServerParam& sp, const PlayerType& type, TeamSide side)
    : tackle_dist_(sp.tackle_dist),
      tackle_back_dist_(sp.tackle_back_dist),
      tackle_width_(sp.tackle_width),
      exponent_(sp.tackle_exponent),
      foul_exponent_(sp.foul_exponent),
      power_rate_(sp.tackle_power_rate),
      max_power_(sp.max_tackle_power),
      max_back_power_(sp.max_back_tackle_power),
      min_moment_(sp.minmoment),
      max_moment_(sp.maxmoment),
      noise_rand_(type.kick_rand *
                  (sp.team_actuator_noise
                       ? (side == TeamSide::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r)
                       : 1.0) *
                  sp.tackle_rand_factor),
      ball_speed_max_(sp.ball_speed_max),
      ball_decay_(sp.ball_decay) {}

double TackleModel::failProbability(const Vector2D& rel, bool foul) const {
    if (!rel.isValid()) return 1.0;
    const double dist = rel.x > 0.0 ? tackle_dist_ : tackle_back_dist_;
    if (std::fabs(dist) <= kMinTackleDist || !(tackle_width_ > 0.0)) return 1.0;
    const double e = foul ? foul_exponent_ : exponent_;
    return std::pow(std::fabs(rel.x) / dist, e) + std::pow(std::fabs(rel.y) / tackle_width_, e);
}

double TackleModel::successProbability(const Vector2D& rel, bool foul) const {
    const double fail = failProbability(rel, foul);
    if (!(fail < 1.0)) return 0.0;
    return std::clamp(1.0 - fail, 0.0, 1.0);
}

double TackleModel::normalizeDir(double dir) const {
    if (!std::isfinite(dir)) return 0.0;
    return std::clamp(dir, min_moment_, max_moment_);
}

double TackleModel::effectivePower(double dir, const Vector2D& rel) const {
    const double angle = normalizeDir(dir);
    const double power =
        (max_back_power_ + (max_power_ - max_back_power_) * (1.0 - std::fabs(angle) / 180.0)) *
        power_rate_;
    return power * (1.0 - 0.5 * rel.th().abs() / 180.0);
}

double TackleModel::noiseMax(const Vector2D& rel, double ball_speed, bool foul) const {
    const double fail = failProbability(rel, foul);
    const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
    const double speed_rate = 0.5 + 0.5 * ball_speed / (ball_speed_max_ * ball_decay_);
    return noise_rand_ * (pos_rate + speed_rate);
}

}  // namespace ss2d
