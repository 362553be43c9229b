#include "geom/triangle2d.h"

#include <algorithm>

namespace ss2d {

bool Triangle2D::isDegenerate() const {
    if (!a_.isValid() || !b_.isValid() || !c_.isValid()) return true;
    const double scale = std::max(1.0, (b_ - a_).r2() + (c_ - a_).r2());
    return !(std::fabs(2.0 * signedArea()) > kGeomEps * scale);
}

Vector2D Triangle2D::incentre() const {
    if (isDegenerate()) return Vector2D::invalid();
    // Each vertex is weighted by the length of the side opposite it.
    const double la = b_.dist(c_);
    const double lb = c_.dist(a_);
    const double lc = a_.dist(b_);
    return (a_ * la + b_ * lb + c_ * lc) / (la + lb + lc);
}

std::optional<Barycentric> Triangle2D::barycentric(const Vector2D& p) const {
    if (isDegenerate() || !p.isValid()) return std::nullopt;
    const double d = (b_ - a_).outerProduct(c_ - a_);
    Barycentric w;
    // Each weight is the signed area of the sub-triangle opposite its vertex.
    w.wa = (b_ - p).outerProduct(c_ - p) / d;
    w.wb = (c_ - p).outerProduct(a_ - p) / d;
    w.wc = 1.0 - w.wa - w.wb;
    return w;
}

bool Triangle2D::contains(const Vector2D& p) const {
    const auto w = barycentric(p);
    if (!w) return false;
    return w->wa >= -kGeomEps && w->wb >= -kGeomEps && w->wc >= -kGeomEps;
}

}  // namespace ss2d
