#include "geom/segment2d.h"

#include <algorithm>

namespace ss2d {

namespace {
// Sign of the turn a -> b -> c with a tolerance scaled by the lengths involved, so that
// nearly collinear points count as collinear regardless of coordinate magnitude.
int orientation(const Vector2D& a, const Vector2D& b, const Vector2D& c) {
    const Vector2D ab = b - a;
    const Vector2D ac = c - a;
    const double cross = ab.outerProduct(ac);
    const double tol = kGeomEps * std::max(1.0, ab.r() * ac.r());
    if (cross > tol) return 1;
    if (cross < -tol) return -1;
    return 0;
}
}  // namespace

Vector2D Segment2D::projection(const Vector2D& p) const {
    const Vector2D d = terminal_ - origin_;
    const double len2 = d.r2();
    if (len2 <= 0.0) return p.dist2(origin_) <= kGeomEps * kGeomEps ? origin_ : Vector2D::invalid();
    const double t = (p - origin_).innerProduct(d) / len2;
    const double teps = kGeomEps / std::sqrt(len2);
    if (t < -teps || t > 1.0 + teps) return Vector2D::invalid();
    return origin_ + d * std::clamp(t, 0.0, 1.0);
}

Vector2D Segment2D::nearestPoint(const Vector2D& p) const {
    const Vector2D d = terminal_ - origin_;
    const double len2 = d.r2();
    if (len2 <= 0.0) return origin_;
    const double t = std::clamp((p - origin_).innerProduct(d) / len2, 0.0, 1.0);
    return origin_ + d * t;
}

bool Segment2D::intersects(const Segment2D& o) const {
    if (!isValid() || !o.isValid()) return false;
    const int o1 = orientation(origin_, terminal_, o.origin_);
    const int o2 = orientation(origin_, terminal_, o.terminal_);
    const int o3 = orientation(o.origin_, o.terminal_, origin_);
    const int o4 = orientation(o.origin_, o.terminal_, terminal_);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
    // Touching or collinear cases: some end point lies on the other segment.
    return onSegment(o.origin_) || onSegment(o.terminal_) || o.onSegment(origin_) ||
           o.onSegment(terminal_);
}

Vector2D Segment2D::intersection(const Segment2D& o) const {
    if (!intersects(o)) return Vector2D::invalid();
    const Vector2D d1 = terminal_ - origin_;
    const Vector2D d2 = o.terminal_ - o.origin_;
    const double cross = d1.outerProduct(d2);
    if (std::fabs(cross) > kGeomEps * std::max(1.0, d1.r() * d2.r())) {
        const double t = (o.origin_ - origin_).outerProduct(d2) / cross;
        return origin_ + d1 * std::clamp(t, 0.0, 1.0);
    }
    // Parallel and touching: a unique common point exists only if they meet end to end
    // (or one of them is a single point).
    Vector2D pts[4];
    int n = 0;
    auto add = [&](const Vector2D& p) {
        for (int i = 0; i < n; ++i) {
            if (pts[i].equalsWeakly(p, kGeomEps)) return;
        }
        pts[n++] = p;
    };
    for (const Vector2D& p : {origin_, terminal_}) {
        if (o.onSegment(p)) add(p);
    }
    for (const Vector2D& p : {o.origin_, o.terminal_}) {
        if (onSegment(p)) add(p);
    }
    return n == 1 ? pts[0] : Vector2D::invalid();
}

Vector2D Segment2D::intersection(const Line2D& l) const {
    if (!isValid() || !l.isValid()) return Vector2D::invalid();
    const double s0 = l.signedDist(origin_);
    const double s1 = l.signedDist(terminal_);
    const bool on0 = std::fabs(s0) <= kGeomEps;
    const bool on1 = std::fabs(s1) <= kGeomEps;
    if (on0 && on1) return isDegenerate() ? origin_ : Vector2D::invalid();
    if (on0) return origin_;
    if (on1) return terminal_;
    if ((s0 > 0.0) == (s1 > 0.0)) return Vector2D::invalid();
    return origin_ + (terminal_ - origin_) * (s0 / (s0 - s1));
}

}  // namespace ss2d
