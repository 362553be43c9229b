#include "geom/ray2d.h"

namespace ss2d {

Vector2D Ray2D::intersection(const Line2D& l) const {
    if (!isValid() || !l.isValid()) return Vector2D::invalid();
    const Vector2D p = line().intersection(l);
    if (!p.isValid()) {
        // Parallel: only a line through the origin touches, and then along a stretch.
        return Vector2D::invalid();
    }
    return along(p) >= -kGeomEps ? p : Vector2D::invalid();
}

Vector2D Ray2D::intersection(const Segment2D& s) const {
    if (!isValid() || !s.isValid()) return Vector2D::invalid();
    if (s.isDegenerate()) {
        const Vector2D& q = s.origin();
        return line().dist(q) <= kGeomEps && along(q) >= -kGeomEps ? q : Vector2D::invalid();
    }
    const Vector2D p = line().intersection(s.line());
    if (!p.isValid()) return Vector2D::invalid();
    if (along(p) < -kGeomEps || !s.onSegment(p)) return Vector2D::invalid();
    return p;
}

}  // namespace ss2d
