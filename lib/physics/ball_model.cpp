#include "physics/ball_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

// Below this |1 - decay| the geometric series is summed as n terms of 1.
constexpr double kUnitDecayEps = 1e-12;
// Slack for "has the ball covered dist" against accumulated rounding.
constexpr double kDistEps = 1e-9;
// Search limit for cyclesToTravel when the closed form cannot be used.
constexpr int kMaxTravelCycles = 100000;

}  // namespace

BallModel::BallModel(const ServerParam& sp)
    : decay_(sp.ball_decay),
      speed_max_(sp.ball_speed_max),
      accel_max_(sp.ball_accel_max),
      rand_(sp.ball_rand),
      size_(sp.ball_size) {}

double BallModel::travelFactor(int n) const {
    if (n <= 0) return 0.0;
    if (std::fabs(1.0 - decay_) < kUnitDecayEps) return static_cast<double>(n);
    return (1.0 - std::pow(decay_, n)) / (1.0 - decay_);
}

double BallModel::stopDistance(double speed) const {
    if (speed <= 0.0) return 0.0;
    if (decay_ >= 1.0) return std::numeric_limits<double>::infinity();
    return speed / (1.0 - decay_);
}

Vector2D BallModel::stopPoint(const Vector2D& pos, const Vector2D& vel) const {
    if (decay_ >= 1.0) return vel.r2() > 0.0 ? Vector2D::invalid() : pos;
    return pos + vel / (1.0 - decay_);
}

int BallModel::cyclesToTravel(double first_speed, double dist) const {
    if (!std::isfinite(first_speed) || !std::isfinite(dist)) return kNever;
    if (dist <= 0.0) return 0;
    if (first_speed <= 0.0) return kNever;
    if (dist >= stopDistance(first_speed) - kDistEps) return kNever;
    int n;
    if (std::fabs(1.0 - decay_) < kUnitDecayEps) {
        n = static_cast<int>(std::ceil(dist / first_speed));
    } else if (decay_ <= 0.0) {
        // Only the first step moves; stopDistance already handled the rest.
        return 1;
    } else {
        // d^n = 1 - dist (1 - d) / v  ->  n = log(.) / log(d)
        const double rest = 1.0 - dist * (1.0 - decay_) / first_speed;
        const double x = std::log(rest) / std::log(decay_);
        if (!(x < kMaxTravelCycles)) return kNever;
        n = std::max(1, static_cast<int>(std::ceil(x)));
    }
    // The logarithm can be off by one at exact boundaries.
    while (n > 1 && distanceAfter(first_speed, n - 1) >= dist - kDistEps) --n;
    while (n < kMaxTravelCycles && distanceAfter(first_speed, n) < dist - kDistEps) ++n;
    return n < kMaxTravelCycles ? n : kNever;
}

std::optional<double> BallModel::firstSpeedFor(double dist, int n) const {
    if (n < 1 || !std::isfinite(dist) || dist < 0.0) return std::nullopt;
    const double f = travelFactor(n);
    if (!(f > 0.0)) return std::nullopt;
    return dist / f;
}

std::optional<double> BallModel::arrivalSpeed(double dist, int n) const {
    const auto v0 = firstSpeedFor(dist, n);
    if (!v0) return std::nullopt;
    return *v0 * decayPow(n);
}

NoiseBound BallModel::noiseBound(double first_speed, int n) const {
    NoiseBound b;
    if (n <= 0 || !(first_speed > 0.0)) return b;
    double nominal = first_speed;  // noise-free moved speed of this step
    double err = 0.0;              // deviation of the velocity entering this step
    for (int k = 0; k < n; ++k) {
        const double moved_err = err + rand_ * (nominal + err);
        b.pos += moved_err;
        err = moved_err * decay_;
        nominal *= decay_;
    }
    b.vel = err;
    return b;
}

}  // namespace ss2d
