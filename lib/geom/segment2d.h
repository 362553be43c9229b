#pragma once

// Closed line segment from origin to terminal.

#include "geom/line2d.h"
#include "geom/vector2d.h"

namespace ss2d {

class Segment2D {
  public:
    constexpr Segment2D(const Vector2D& origin, const Vector2D& terminal)
        : origin_(origin), terminal_(terminal) {}

    constexpr const Vector2D& origin() const { return origin_; }
    constexpr const Vector2D& terminal() const { return terminal_; }
    constexpr bool isValid() const { return origin_.isValid() && terminal_.isValid(); }
    // Zero length: still usable (it behaves like its origin point), but has no line.
    bool isDegenerate(double eps = kGeomEps) const { return length() <= eps; }

    double length() const { return origin_.dist(terminal_); }
    Vector2D midPoint() const { return (origin_ + terminal_) * 0.5; }
    Line2D line() const { return Line2D(origin_, terminal_); }

    // Foot of the perpendicular from p if it falls on the segment, else invalid.
    Vector2D projection(const Vector2D& p) const;
    // Closest point of the segment to p (the projection clamped to the end points).
    Vector2D nearestPoint(const Vector2D& p) const;
    double dist(const Vector2D& p) const { return nearestPoint(p).dist(p); }
    bool onSegment(const Vector2D& p, double eps = kGeomEps) const { return dist(p) <= eps; }

    // True when the two closed segments share at least one point (touching counts).
    bool intersects(const Segment2D& o) const;
    // The single common point, or invalid when there is none or when collinear segments
    // overlap along a stretch (infinitely many points).
    Vector2D intersection(const Segment2D& o) const;
    // Crossing with an infinite line; invalid if none or if the segment lies on the line.
    Vector2D intersection(const Line2D& l) const;

  private:
    Vector2D origin_;
    Vector2D terminal_;
};

}  // namespace ss2d
