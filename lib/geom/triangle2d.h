#pragma once

// Triangle a, b, c. signedArea() > 0 when a -> b -> c turns towards larger angles,
// i.e. counter-clockwise in the usual math frame but CLOCKWISE as drawn by the monitor
// (y down). Degenerate (zero-area) triangles contain nothing and have no circumcentre,
// incentre or barycentric coordinates.

#include <optional>

#include "geom/circle2d.h"
#include "geom/vector2d.h"

namespace ss2d {

// Weights of a, b, c; they sum to 1 and p = wa*a + wb*b + wc*c. All in [0, 1] iff the
// point is inside the triangle.
struct Barycentric {
    double wa = 0.0;
    double wb = 0.0;
    double wc = 0.0;
};

class Triangle2D {
  public:
    constexpr Triangle2D(const Vector2D& a, const Vector2D& b, const Vector2D& c)
        : a_(a), b_(b), c_(c) {}

    constexpr const Vector2D& a() const { return a_; }
    constexpr const Vector2D& b() const { return b_; }
    constexpr const Vector2D& c() const { return c_; }

    constexpr double signedArea() const { return 0.5 * (b_ - a_).outerProduct(c_ - a_); }
    double area() const { return std::fabs(signedArea()); }
    // Zero area within a tolerance scaled by the side lengths.
    bool isDegenerate() const;

    constexpr Vector2D centroid() const { return (a_ + b_ + c_) / 3.0; }
    Vector2D circumcentre() const { return Circle2D::circumcircle(a_, b_, c_).center(); }
    Circle2D circumcircle() const { return Circle2D::circumcircle(a_, b_, c_); }
    Vector2D incentre() const;

    std::optional<Barycentric> barycentric(const Vector2D& p) const;
    // Edges and corners count as inside (within kGeomEps in weight terms).
    bool contains(const Vector2D& p) const;

  private:
    Vector2D a_;
    Vector2D b_;
    Vector2D c_;
};

}  // namespace ss2d
