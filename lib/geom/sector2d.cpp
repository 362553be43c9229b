#include "geom/sector2d.h"

namespace ss2d {

bool Sector2D::contains(const Vector2D& p) const {
    if (!isValid() || !p.isValid()) return false;
    const Vector2D rel = p - center_;
    const double r = rel.r();
    if (r < min_r_ - kGeomEps || r > max_r_ + kGeomEps) return false;
    if (r <= kGeomEps) return true;  // the apex has no direction of its own
    // Widen the arc by a hair so points on the straight edges survive atan2 rounding.
    constexpr double kTolDeg = 1e-9;
    if (spanDeg() + 2.0 * kTolDeg >= 360.0) return true;
    return rel.th().isWithin(left_ - kTolDeg, right_ + kTolDeg);
}

double Sector2D::area() const {
    if (!isValid()) return 0.0;
    return AngleDeg::kPi * (max_r_ * max_r_ - min_r_ * min_r_) * spanDeg() / 360.0;
}

}  // namespace ss2d
