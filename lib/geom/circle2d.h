#pragma once

// Circle with centre and radius. Tangency (one point) is decided with kGeomEps.

#include "geom/intersections.h"
#include "geom/line2d.h"
#include "geom/ray2d.h"
#include "geom/segment2d.h"
#include "geom/vector2d.h"

namespace ss2d {

class Circle2D {
  public:
    constexpr Circle2D() = default;
    constexpr Circle2D(const Vector2D& center, double radius) : center_(center), radius_(radius) {}

    constexpr const Vector2D& center() const { return center_; }
    constexpr double radius() const { return radius_; }
    // A negative or non-finite radius, or an invalid centre, is invalid.
    bool isValid() const { return center_.isValid() && std::isfinite(radius_) && radius_ >= 0.0; }
    double area() const { return AngleDeg::kPi * radius_ * radius_; }

    // Boundary included.
    bool contains(const Vector2D& p) const {
        return isValid() && p.dist2(center_) <= radius_ * radius_ + kGeomEps;
    }

    // Points are ordered along the line's direction().
    Intersections intersection(const Line2D& l) const;
    // Points are ordered by distance from the ray's origin.
    Intersections intersection(const Ray2D& r) const;
    // Points are ordered by distance from the segment's origin.
    Intersections intersection(const Segment2D& s) const;
    // Concentric circles give 0 (no points, or infinitely many if equal). With two points,
    // p1 is the one on the left of the line from this centre to the other centre.
    Intersections intersection(const Circle2D& o) const;

    // Circle through three points; invalid (NaN centre, radius -1) if they are collinear.
    static Circle2D circumcircle(const Vector2D& a, const Vector2D& b, const Vector2D& c);

  private:
    Vector2D center_;
    double radius_ = 0.0;
};

}  // namespace ss2d
