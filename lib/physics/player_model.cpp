#include "physics/player_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

// The server skips a dash whose summed stamina need is below this.
constexpr double kMinDashNeed = 1.0e-5;
// Slack when deciding whether a computed command is within its range.
constexpr double kRangeEps = 1e-9;

}  // namespace

PlayerModel::PlayerModel(const ServerParam& sp, const PlayerType& type, TeamSide side)
    : stamina_(sp, type),
      decay_(type.player_decay),
      speed_max_(type.player_speed_max),
      accel_max_(sp.player_accel_max),
      size_(type.player_size),
      inertia_(type.inertia_moment),
      dash_power_rate_(type.dash_power_rate),
      rand_(sp.player_rand * (sp.team_actuator_noise
                                  ? (side == TeamSide::Left ? sp.prand_factor_l : sp.prand_factor_r)
                                  : 1.0)),
      slow_(side == TeamSide::Left ? sp.slowness_on_top_for_left_team
                                   : sp.slowness_on_top_for_right_team),
      min_dash_power_(sp.min_dash_power),
      max_dash_power_(sp.max_dash_power),
      min_dash_angle_(sp.min_dash_angle),
      max_dash_angle_(sp.max_dash_angle),
      dash_angle_step_(sp.dash_angle_step),
      side_rate_(sp.side_dash_rate),
      back_rate_(sp.back_dash_rate),
      min_moment_(sp.minmoment),
      max_moment_(sp.maxmoment),
      min_neck_moment_(sp.minneckmoment),
      max_neck_moment_(sp.maxneckmoment),
      min_neck_angle_(sp.minneckang),
      max_neck_angle_(sp.maxneckang) {}

// ---------------------------------------------------------------- dash

double PlayerModel::normalizeDashPower(double power) const {
    if (!std::isfinite(power)) return 0.0;
    return std::clamp(power, min_dash_power_, max_dash_power_);
}

double PlayerModel::normalizeDashDir(double dir) const {
    if (!std::isfinite(dir)) return 0.0;
    double d = std::clamp(dir, min_dash_angle_, max_dash_angle_);
    if (dash_angle_step_ >= kServerEps) d = dash_angle_step_ * std::rint(d / dash_angle_step_);
    return d;
}

double PlayerModel::dashDirRate(double dir) const {
    const double a = std::fabs(dir);
    const double rate = a > 90.0
                            ? back_rate_ - (back_rate_ - side_rate_) * (1.0 - (a - 90.0) / 90.0)
                            : side_rate_ + (1.0 - side_rate_) * (1.0 - a / 90.0);
    return std::clamp(rate, 0.0, 1.0);
}

double PlayerModel::dashStaminaNeed(double power) const {
    const double p = normalizeDashPower(power);
    return p < 0.0 ? -2.0 * p : p;
}

double PlayerModel::dashAccelMagnitude(double power, double dir, double effort) const {
    const double p = normalizeDashPower(power);
    const double d = normalizeDashDir(dir);
    return std::fabs(effort * p * dashDirRate(d) * dash_power_rate_);
}

std::optional<double> PlayerModel::dashPowerFor(double accel, double dir, double effort) const {
    if (!std::isfinite(accel) || accel < 0.0) return std::nullopt;
    const double rate = effort * dashDirRate(normalizeDashDir(dir)) * dash_power_rate_;
    if (!(rate > 0.0)) return std::nullopt;
    const double p = accel / rate;
    if (p > max_dash_power_ + kRangeEps) return std::nullopt;
    return std::min(p, max_dash_power_);
}

Vector2D PlayerModel::legAccel(const PlayerState& s, double cmd_power, double dir,
                               double leg_used) const {
    // The leg's power is rebuilt from the stamina it was granted.
    const double power = normalizeDashPower(cmd_power < 0.0 ? -leg_used : leg_used * 2.0);
    double mag = std::fabs(s.effort * power * dashDirRate(dir) * dash_power_rate_);
    if (s.pos.y < 0.0) mag /= slow_;
    const Vector2D a = Vector2D::polar2vector(mag, s.body + AngleDeg(dir));
    return power < 0.0 ? -a : a;
}

DashEffect PlayerModel::legDashEffect(const PlayerState& s, const std::optional<LegDash>& left,
                                      const std::optional<LegDash>& right) const {
    DashEffect e;
    const double lp = left ? normalizeDashPower(left->power) : 0.0;
    const double ld = left ? normalizeDashDir(left->dir) : 0.0;
    const double rp = right ? normalizeDashPower(right->power) : 0.0;
    const double rd = right ? normalizeDashDir(right->dir) : 0.0;
    const double lneed = lp < 0.0 ? -lp : lp * 0.5;
    const double rneed = rp < 0.0 ? -rp : rp * 0.5;
    const double need = lneed + rneed;
    if (need < kMinDashNeed) return e;

    const double used = std::min(need, stamina_.available(s));
    // Split exactly as the server does: the right share is computed with the
    // already rescaled left share, so a stamina-capped symmetric dash gives the
    // right leg more power than the left one (and the player turns left).
    const double lused = used * lneed / (lneed + rneed);
    const double rden = lused + rneed;
    const double rused = rden > 0.0 ? used * rneed / rden : 0.0;

    const Vector2D al = legAccel(s, lp, ld, lused);
    const Vector2D ar = legAccel(s, rp, rd, rused);
    const Vector2D vl = s.vel + al;
    const Vector2D vr = s.vel + ar;
    e.active = true;
    e.accel = (vl + vr) / 2.0 - s.vel;
    e.consumed = used;
    // The server checks only the left leg's command before turning the body.
    if (left && size_ > 0.0) {
        const Vector2D unit = Vector2D::polar2vector(1.0, s.body);
        const double omega = (vl.innerProduct(unit) - vr.innerProduct(unit)) / (size_ * 2.0);
        e.turn = AngleDeg::rad2deg(omega);
    }
    return e;
}

DashEffect PlayerModel::dashEffect(const PlayerState& s, double power, double dir) const {
    const LegDash leg{power, dir};
    return legDashEffect(s, leg, leg);
}

// ---------------------------------------------------------------- cycles

PlayerState PlayerModel::legDash(const PlayerState& s, const std::optional<LegDash>& left,
                                 const std::optional<LegDash>& right) const {
    const DashEffect e = legDashEffect(s, left, right);
    PlayerState r = s;
    if (e.active) {
        r.body = s.body + AngleDeg(e.turn);
        r.stamina = std::max(0.0, r.stamina - e.consumed);
    }
    move(r, e.accel);
    stamina_.recover(r);
    return r;
}

PlayerState PlayerModel::dash(const PlayerState& s, double power, double dir) const {
    const LegDash leg{power, dir};
    return legDash(s, leg, leg);
}

PlayerState PlayerModel::dashRepeated(const PlayerState& s, double power, double dir, int n) const {
    PlayerState r = s;
    for (int i = 0; i < n; ++i) r = dash(r, power, dir);
    return r;
}

PlayerState PlayerModel::turn(const PlayerState& s, double moment) const {
    PlayerState r = s;
    r.body = s.body + AngleDeg(effectiveTurn(moment, s.vel.r()));
    move(r, Vector2D());
    stamina_.recover(r);
    return r;
}

PlayerState PlayerModel::idle(const PlayerState& s) const {
    PlayerState r = s;
    move(r, Vector2D());
    stamina_.recover(r);
    return r;
}

// ---------------------------------------------------------------- turn, neck

double PlayerModel::normalizeMoment(double moment) const {
    if (!std::isfinite(moment)) return 0.0;
    return std::clamp(moment, min_moment_, max_moment_);
}

std::optional<double> PlayerModel::momentForTurn(double angle, double speed) const {
    if (!std::isfinite(angle) || !std::isfinite(speed)) return std::nullopt;
    const double m = angle * (1.0 + inertia_ * speed);
    if (m < min_moment_ - kRangeEps || m > max_moment_ + kRangeEps) return std::nullopt;
    return std::clamp(m, min_moment_, max_moment_);
}

double PlayerModel::normalizeNeckMoment(double moment) const {
    if (!std::isfinite(moment)) return 0.0;
    return std::clamp(moment, min_neck_moment_, max_neck_moment_);
}

double PlayerModel::turnNeck(double neck, double moment) const {
    return std::clamp(neck + normalizeNeckMoment(moment), min_neck_angle_, max_neck_angle_);
}

}  // namespace ss2d
