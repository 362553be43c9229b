#include "geom/rect2d.h"

#include <limits>

namespace ss2d {

bool Rect2D::onBoundary(const Vector2D& p) const {
    if (!contains(p)) return false;
    const double m = std::min(std::min(std::fabs(p.x - left()), std::fabs(p.x - right())),
                              std::min(std::fabs(p.y - top()), std::fabs(p.y - bottom())));
    return m <= kGeomEps;
}

// Liang-Barsky: shrink [t0, t1] of origin + t*dir to the part inside the rectangle, then
// keep the ends of that part that lie on the boundary.
Intersections Rect2D::clipLine(const Vector2D& origin, const Vector2D& dir, double t0,
                               double t1) const {
    Intersections res;
    const double o[2] = {origin.x, origin.y};
    const double d[2] = {dir.x, dir.y};
    const double lo[2] = {left(), top()};
    const double hi[2] = {right(), bottom()};
    // Components this small relative to the direction are treated as exactly zero, so a
    // line along an edge is not thrown out by the 6e-17 that cos(90 deg) returns.
    const double tiny = 1e-12 * dir.r();
    for (int i = 0; i < 2; ++i) {
        if (std::fabs(d[i]) <= tiny) {
            if (o[i] < lo[i] - kGeomEps || o[i] > hi[i] + kGeomEps) return res;
            continue;
        }
        double ta = (lo[i] - o[i]) / d[i];
        double tb = (hi[i] - o[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    const double scale = std::max(1.0, dir.r());
    if (t0 > t1 + kGeomEps / scale) return res;
    const Vector2D a = origin + dir * t0;
    if (onBoundary(a)) res.add(a);
    if (t1 > t0) {
        const Vector2D b = origin + dir * t1;
        if (onBoundary(b) && !(res.count == 1 && b.equalsWeakly(a, kGeomEps))) res.add(b);
    }
    return res;
}

Intersections Rect2D::intersection(const Segment2D& s) const {
    if (!isValid() || !s.isValid()) return {};
    return clipLine(s.origin(), s.terminal() - s.origin(), 0.0, 1.0);
}

Intersections Rect2D::intersection(const Ray2D& r) const {
    if (!isValid() || !r.isValid()) return {};
    return clipLine(r.origin(), r.unitVector(), 0.0, std::numeric_limits<double>::infinity());
}

}  // namespace ss2d
