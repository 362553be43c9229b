#include "geom/circle2d.h"

#include <algorithm>

namespace ss2d {

namespace {
// Intersections of the line origin + t*dir (dir unit) with the circle, as parameters t.
// Returns the number of roots (0..2) in t[0] <= t[1].
int lineParams(const Vector2D& center, double radius, const Vector2D& origin, const Vector2D& dir,
               double t[2]) {
    const double foot = (center - origin).innerProduct(dir);
    const Vector2D f = origin + dir * foot;
    const double h = f.dist(center);
    if (h > radius + kGeomEps) return 0;
    if (h >= radius - kGeomEps) {
        t[0] = foot;
        return 1;
    }
    const double half = std::sqrt(radius * radius - h * h);
    t[0] = foot - half;
    t[1] = foot + half;
    return 2;
}
}  // namespace

Intersections Circle2D::intersection(const Line2D& l) const {
    Intersections res;
    if (!isValid() || !l.isValid()) return res;
    const Vector2D dir = l.direction();
    const Vector2D origin = l.projection(center_);
    double t[2];
    const int n = lineParams(center_, radius_, origin, dir, t);
    for (int i = 0; i < n; ++i) res.add(origin + dir * t[i]);
    return res;
}

Intersections Circle2D::intersection(const Ray2D& r) const {
    Intersections res;
    if (!isValid() || !r.isValid()) return res;
    const Vector2D dir = r.unitVector();
    double t[2];
    const int n = lineParams(center_, radius_, r.origin(), dir, t);
    for (int i = 0; i < n; ++i) {
        if (t[i] >= -kGeomEps) res.add(r.origin() + dir * std::max(t[i], 0.0));
    }
    return res;
}

Intersections Circle2D::intersection(const Segment2D& s) const {
    Intersections res;
    if (!isValid() || !s.isValid()) return res;
    const double len = s.length();
    if (len <= kGeomEps) {
        // A point segment meets the circle only if it sits on the boundary.
        if (std::fabs(s.origin().dist(center_) - radius_) <= kGeomEps) res.add(s.origin());
        return res;
    }
    const Vector2D dir = (s.terminal() - s.origin()) / len;
    double t[2];
    const int n = lineParams(center_, radius_, s.origin(), dir, t);
    for (int i = 0; i < n; ++i) {
        if (t[i] >= -kGeomEps && t[i] <= len + kGeomEps) {
            res.add(s.origin() + dir * std::clamp(t[i], 0.0, len));
        }
    }
    return res;
}

Intersections Circle2D::intersection(const Circle2D& o) const {
    Intersections res;
    if (!isValid() || !o.isValid()) return res;
    const Vector2D d = o.center_ - center_;
    const double dist = d.r();
    if (dist <= kGeomEps) return res;
    const double sum = radius_ + o.radius_;
    const double diff = std::fabs(radius_ - o.radius_);
    if (dist > sum + kGeomEps || dist < diff - kGeomEps) return res;
    const Vector2D u = d / dist;
    if (dist >= sum - kGeomEps || dist <= diff + kGeomEps) {
        // Tangent: the touching point lies on the centre line, on the side of the
        // bigger circle's boundary.
        const double along =
            (radius_ * radius_ - o.radius_ * o.radius_ + dist * dist) / (2.0 * dist);
        res.add(center_ + u * along);
        return res;
    }
    const double a = (radius_ * radius_ - o.radius_ * o.radius_ + dist * dist) / (2.0 * dist);
    const double h = std::sqrt(std::max(0.0, radius_ * radius_ - a * a));
    const Vector2D m = center_ + u * a;
    // (u.y, -u.x) is u turned towards smaller angles: the left side in the y-down frame.
    const Vector2D left(u.y, -u.x);
    res.add(m + left * h);
    res.add(m - left * h);
    return res;
}

Circle2D Circle2D::circumcircle(const Vector2D& a, const Vector2D& b, const Vector2D& c) {
    // Solve relative to a to keep precision for points far from the origin.
    const Vector2D ab = b - a;
    const Vector2D ac = c - a;
    const double d = 2.0 * ab.outerProduct(ac);
    const double scale = std::max(1.0, ab.r2() + ac.r2());
    if (!(std::fabs(d) > kGeomEps * scale)) return Circle2D(Vector2D::invalid(), -1.0);
    const double ab2 = ab.r2();
    const double ac2 = ac.r2();
    const Vector2D rel((ac.y * ab2 - ab.y * ac2) / d, (ab.x * ac2 - ac.x * ab2) / d);
    return Circle2D(a + rel, rel.r());
}

}  // namespace ss2d
