// What a seen distance or direction tells about the truth, under rcssserver 19's quantisation
// (the default, non-Gaussian observation model): a distance d is reported as
//   q = round0.1( exp( round_s( ln(d + eps) ) ) )
// with step s = quantize_step (0.1) for players and the ball, quantize_step_l (0.01) for
// landmarks and lines; directions are rounded to whole degrees. Inverting those roundings gives
// the interval of true values each report is consistent with: the basis of localisation and
// of every observation's error model.
#pragma once

#include <cmath>

namespace ss2d {

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
    double mid() const { return 0.5 * (lo + hi); }
    double width() const { return hi - lo; }
    bool contains(double v) const { return lo <= v && v <= hi; }
};

// The true distances that the server reports as `q` with log-quantisation step `qstep`.
inline Interval seenDistanceRange(double q, double qstep) {
    // Before the final 0.1 rounding the value lay in [q - 0.05, q + 0.05]; that value was
    // exp(k * qstep) for some integer k, and ln(d) lay within half a step of k * qstep.
    const double lo_exp = std::max(q - 0.05, 1e-6);
    const double hi_exp = q + 0.05;
    const double k_lo = std::ceil(std::log(lo_exp) / qstep - 1e-9);
    const double k_hi = std::floor(std::log(hi_exp) / qstep + 1e-9);
    if (k_hi < k_lo) {
        // No lattice point inside: take the nearest one (reports this close to a boundary
        // arise from floating point in the server); widen by half a step.
        const double k = std::round(std::log(std::max(q, 1e-6)) / qstep);
        return {std::exp((k - 0.5) * qstep), std::exp((k + 0.5) * qstep)};
    }
    return {std::exp((k_lo - 0.5) * qstep), std::exp((k_hi + 0.5) * qstep)};
}

// The true directions (degrees) that the server reports as the integer `dir`.
inline Interval seenDirectionRange(double dir) {
    return {dir - 0.5, dir + 0.5};
}

// Standard deviation of a value known only to lie uniformly in an interval.
inline double uniformStdDev(const Interval& i) {
    return i.width() / std::sqrt(12.0);
}

}  // namespace ss2d
