#pragma once

// Half line starting at origin and heading in direction dir.

#include "geom/line2d.h"
#include "geom/segment2d.h"
#include "geom/vector2d.h"

namespace ss2d {

class Ray2D {
  public:
    Ray2D(const Vector2D& origin, AngleDeg dir) : origin_(origin), dir_(dir) {}
    // Towards `through`; if through == origin the direction is 0 (see Vector2D::th()).
    Ray2D(const Vector2D& origin, const Vector2D& through)
        : origin_(origin), dir_((through - origin).th()) {}

    const Vector2D& origin() const { return origin_; }
    AngleDeg dir() const { return dir_; }
    Vector2D unitVector() const { return {dir_.cos(), dir_.sin()}; }
    bool isValid() const { return origin_.isValid() && dir_.isFinite(); }
    Line2D line() const { return Line2D(origin_, dir_); }

    // True when p is seen from the origin within tolerance_deg of the ray direction.
    // The origin itself counts as in the right direction.
    bool inRightDir(const Vector2D& p, double tolerance_deg = 10.0) const {
        if (p.dist2(origin_) <= kGeomEps * kGeomEps) return true;
        return ((p - origin_).th() - dir_).abs() <= tolerance_deg;
    }
    // Distance along the ray of p's projection (negative: behind the origin).
    double along(const Vector2D& p) const { return (p - origin_).innerProduct(unitVector()); }
    Vector2D nearestPoint(const Vector2D& p) const {
        const double t = along(p);
        return t <= 0.0 ? origin_ : origin_ + unitVector() * t;
    }
    double dist(const Vector2D& p) const { return nearestPoint(p).dist(p); }

    // Crossing point, or invalid when the ray misses or runs along the line/segment.
    Vector2D intersection(const Line2D& l) const;
    Vector2D intersection(const Segment2D& s) const;

  private:
    Vector2D origin_;
    AngleDeg dir_;
};

}  // namespace ss2d
