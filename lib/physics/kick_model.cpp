#include "physics/kick_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

constexpr double kRangeEps = 1e-9;

// |angle| folded into [0, 180].
double foldDir(double deg) {
    return AngleDeg(deg).abs();
}

}  // namespace

KickModel::KickModel(const ServerParam& sp, const PlayerType& type, TeamSide side)
    : ball_(sp),
      player_size_(type.player_size),
      kickable_margin_(type.kickable_margin),
      kickable_area_(type.kickableArea(sp)),
      kick_power_rate_(type.kick_power_rate),
      kick_rand_(type.kick_rand *
                 (sp.team_actuator_noise
                      ? (side == TeamSide::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r)
                      : 1.0)),
      min_power_(sp.minpower),
      max_power_(sp.maxpower),
      min_moment_(sp.minmoment),
      max_moment_(sp.maxmoment) {}

double KickModel::kickRate(double center_dist, double dir_diff_deg) const {
    if (!std::isfinite(center_dist) || !std::isfinite(dir_diff_deg)) return 0.0;
    if (center_dist > kickable_area_ || !(kickable_margin_ > 0.0)) return 0.0;
    const double dist_ball = center_dist - player_size_ - ball_.size();
    return kick_power_rate_ *
           (1.0 - 0.25 * foldDir(dir_diff_deg) / 180.0 - 0.25 * dist_ball / kickable_margin_);
}

double KickModel::kickRate(const Vector2D& player_pos, AngleDeg body,
                           const Vector2D& ball_pos) const {
    const Vector2D rel = ball_pos - player_pos;
    return kickRate(rel.r(), (rel.th() - body).degree());
}

double KickModel::normalizePower(double power) const {
    if (!std::isfinite(power)) return 0.0;
    return std::clamp(power, min_power_, max_power_);
}

double KickModel::normalizeDir(double dir) const {
    if (!std::isfinite(dir)) return 0.0;
    return std::clamp(dir, min_moment_, max_moment_);
}

double KickModel::maxAccel(double rate) const {
    if (!(rate > 0.0)) return 0.0;
    return std::min(max_power_ * rate, ball_.accelMax());
}

double KickModel::noiseMax(double power, double center_dist, double dir_diff_deg,
                           double ball_speed) const {
    if (!std::isfinite(center_dist) || !std::isfinite(dir_diff_deg) || !std::isfinite(ball_speed))
        return 0.0;
    const double dist_ball = center_dist - player_size_ - ball_.size();
    const double pos_rate =
        0.5 + 0.25 * (foldDir(dir_diff_deg) / 180.0 + dist_ball / kickable_margin_);
    const double speed_rate = 0.5 + 0.5 * ball_speed / (ball_.speedMax() * ball_.decay());
    return kick_rand_ * std::fabs(normalizePower(power)) / max_power_ * (pos_rate + speed_rate);
}

double KickModel::noiseMax(double power, const Vector2D& player_pos, AngleDeg body,
                           const Vector2D& ball_pos, const Vector2D& ball_vel) const {
    const Vector2D rel = ball_pos - player_pos;
    return noiseMax(power, rel.r(), (rel.th() - body).degree(), ball_vel.r());
}

std::optional<KickSolution> KickModel::commandFor(const Vector2D& ball_vel,
                                                  const Vector2D& target_vel, AngleDeg body,
                                                  double rate) const {
    if (!(rate > 0.0) || !ball_vel.isValid() || !target_vel.isValid()) return std::nullopt;
    if (target_vel.r() > ball_.speedMax() + kRangeEps) return std::nullopt;
    const Vector2D a = target_vel - ball_vel;
    const double len = a.r();
    if (len > maxAccel(rate) + kRangeEps) return std::nullopt;
    KickSolution cmd;
    cmd.power = std::min(len / rate, max_power_);
    cmd.dir = len > 0.0 ? (a.th() - body).degree() : 0.0;
    return cmd;
}

std::optional<double> KickModel::maxSpeedToward(const Vector2D& ball_vel, AngleDeg dir,
                                                double rate) const {
    const double amax = maxAccel(rate);
    if (!(amax > 0.0) || !ball_vel.isValid()) return std::nullopt;
    const Vector2D unit = Vector2D::polar2vector(1.0, dir);
    // Largest s with |s * unit - ball_vel| <= amax.
    const double along = ball_vel.innerProduct(unit);
    const double across = unit.outerProduct(ball_vel);
    const double disc = amax * amax - across * across;
    if (disc < 0.0) return std::nullopt;
    const double s = along + std::sqrt(disc);
    if (s < 0.0) return std::nullopt;
    return std::min(s, ball_.speedMax());
}

}  // namespace ss2d
