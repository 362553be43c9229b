#pragma once

// Infinite line a*x + b*y + c = 0, stored with (a, b) of unit length so that
// a*x + b*y + c is the signed distance of (x, y) from the line.

#include "geom/vector2d.h"

namespace ss2d {

class Line2D {
  public:
    // Normalises (a, b); a == b == 0 gives an invalid line.
    Line2D(double a, double b, double c) { set(a, b, c); }
    // Through p1 towards p2 (direction() points from p1 to p2). p1 == p2 is invalid.
    Line2D(const Vector2D& p1, const Vector2D& p2) {
        const Vector2D d = p2 - p1;
        set(-d.y, d.x, d.y * p1.x - d.x * p1.y);
    }
    // Through p with direction dir.
    Line2D(const Vector2D& p, AngleDeg dir) {
        const double s = dir.sin();
        const double co = dir.cos();
        set(-s, co, s * p.x - co * p.y);
    }

    double a() const { return a_; }
    double b() const { return b_; }
    double c() const { return c_; }
    bool isValid() const { return std::isfinite(a_ + b_ + c_) && (a_ != 0.0 || b_ != 0.0); }

    // Unit vector along the line; for the two-point constructor it points p1 -> p2.
    Vector2D direction() const { return {b_, -a_}; }
    // Positive on the side of larger angle from direction() (right, in the y-down frame).
    double signedDist(const Vector2D& p) const { return a_ * p.x + b_ * p.y + c_; }
    double dist(const Vector2D& p) const { return std::fabs(signedDist(p)); }
    // Foot of the perpendicular from p.
    Vector2D projection(const Vector2D& p) const {
        const double d = signedDist(p);
        return {p.x - a_ * d, p.y - b_ * d};
    }

    bool isParallel(const Line2D& o, double eps = kGeomEps) const {
        return std::fabs(a_ * o.b_ - o.a_ * b_) <= eps;
    }
    // Single crossing point; invalid for parallel (or coincident) lines.
    Vector2D intersection(const Line2D& o) const {
        const double det = a_ * o.b_ - o.a_ * b_;
        if (!(std::fabs(det) > kGeomEps)) return Vector2D::invalid();
        return {(b_ * o.c_ - o.b_ * c_) / det, (o.a_ * c_ - a_ * o.c_) / det};
    }
    // Line through p perpendicular to this one.
    Line2D perpendicular(const Vector2D& p) const { return Line2D(b_, -a_, a_ * p.y - b_ * p.x); }
    // Points equidistant from p1 and p2; invalid if p1 == p2.
    static Line2D perpendicularBisector(const Vector2D& p1, const Vector2D& p2) {
        const Vector2D d = p2 - p1;
        const Vector2D m = (p1 + p2) * 0.5;
        return Line2D(d.x, d.y, -(d.x * m.x + d.y * m.y));
    }

  private:
    void set(double a, double b, double c) {
        const double n = std::sqrt(a * a + b * b);
        if (n > 0.0) {
            a_ = a / n;
            b_ = b / n;
            c_ = c / n;
        } else {
            a_ = b_ = 0.0;
            c_ = std::numeric_limits<double>::quiet_NaN();
        }
    }
    double a_ = 0.0;
    double b_ = 0.0;
    double c_ = 0.0;
};

}  // namespace ss2d
