#pragma once

// Annular sector: points whose distance from center is in [min_r, max_r] and whose
// direction from center lies on the arc from left_angle rightwards (increasing angle,
// see AngleDeg::isWithin) to right_angle. left == right is a zero-width sector.

#include "geom/angle_deg.h"
#include "geom/vector2d.h"

namespace ss2d {

class Sector2D {
  public:
    Sector2D(const Vector2D& center, double min_r, double max_r, AngleDeg left, AngleDeg right)
        : center_(center), min_r_(min_r), max_r_(max_r), left_(left), right_(right) {}

    const Vector2D& center() const { return center_; }
    double minRadius() const { return min_r_; }
    double maxRadius() const { return max_r_; }
    AngleDeg leftAngle() const { return left_; }
    AngleDeg rightAngle() const { return right_; }
    // Requires a valid centre and 0 <= min_r <= max_r (finite); otherwise contains() is
    // always false and area() is 0.
    bool isValid() const {
        return center_.isValid() && std::isfinite(max_r_) && min_r_ >= 0.0 && min_r_ <= max_r_ &&
               left_.isFinite() && right_.isFinite();
    }
    // Arc width in [0, 360).
    double spanDeg() const {
        const double d = (right_ - left_).degree();
        if (d >= 0.0) return d;
        return d + 360.0 >= 360.0 ? 0.0 : d + 360.0;
    }

    // Boundary included; the centre is inside only when min_r == 0.
    bool contains(const Vector2D& p) const;
    double area() const;

  private:
    Vector2D center_;
    double min_r_;
    double max_r_;
    AngleDeg left_;
    AngleDeg right_;
};

}  // namespace ss2d
