#pragma once

// Axis-aligned rectangle.
//
// Convention: rcssserver's y axis points down on the monitor, so the "top-left" corner
// is the one with the SMALLEST x and the SMALLEST y: left() = min x, top() = min y,
// right() = max x, bottom() = max y. The pitch is
// Rect2D(Vector2D(-52.5, -34.0), 105.0, 68.0) == Rect2D::fromCenter({0, 0}, 105.0, 68.0).

#include <algorithm>

#include "geom/intersections.h"
#include "geom/ray2d.h"
#include "geom/segment2d.h"
#include "geom/vector2d.h"

namespace ss2d {

class Rect2D {
  public:
    constexpr Rect2D() = default;
    // Negative or non-finite sizes give an invalid rectangle (see isValid()).
    constexpr Rect2D(const Vector2D& top_left, double width, double height)
        : top_left_(top_left), width_(width), height_(height) {}

    static constexpr Rect2D fromCenter(const Vector2D& center, double width, double height) {
        return Rect2D(Vector2D(center.x - width * 0.5, center.y - height * 0.5), width, height);
    }
    // Any two opposite corners, in any order.
    static Rect2D fromCorners(const Vector2D& a, const Vector2D& b) {
        return Rect2D(Vector2D(std::min(a.x, b.x), std::min(a.y, b.y)), std::fabs(a.x - b.x),
                      std::fabs(a.y - b.y));
    }

    bool isValid() const {
        return top_left_.isValid() && std::isfinite(width_) && std::isfinite(height_) &&
               width_ >= 0.0 && height_ >= 0.0;
    }
    constexpr double left() const { return top_left_.x; }
    constexpr double right() const { return top_left_.x + width_; }
    constexpr double top() const { return top_left_.y; }
    constexpr double bottom() const { return top_left_.y + height_; }
    constexpr double width() const { return width_; }
    constexpr double height() const { return height_; }
    constexpr const Vector2D& topLeft() const { return top_left_; }
    constexpr Vector2D bottomRight() const { return {right(), bottom()}; }
    constexpr Vector2D center() const {
        return {top_left_.x + width_ * 0.5, top_left_.y + height_ * 0.5};
    }
    constexpr double area() const { return width_ * height_; }

    // Boundary included (within eps).
    bool contains(const Vector2D& p, double eps = kGeomEps) const {
        return isValid() && p.x >= left() - eps && p.x <= right() + eps && p.y >= top() - eps &&
               p.y <= bottom() + eps;
    }
    // Closest point of the (closed) rectangle: p clamped into it. Invalid if the rect is.
    Vector2D nearestPoint(const Vector2D& p) const {
        if (!isValid()) return Vector2D::invalid();
        return {std::clamp(p.x, left(), right()), std::clamp(p.y, top(), bottom())};
    }

    // Points where the segment/ray meets the boundary, nearest to its origin first.
    // A piece lying along an edge reports both ends of the shared stretch.
    Intersections intersection(const Segment2D& s) const;
    Intersections intersection(const Ray2D& r) const;

  private:
    Intersections clipLine(const Vector2D& origin, const Vector2D& dir, double t0, double t1) const;
    bool onBoundary(const Vector2D& p) const;

    Vector2D top_left_;
    double width_ = 0.0;
    double height_ = 0.0;
};

}  // namespace ss2d
