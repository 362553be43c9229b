#include "geom/polygon2d.h"

#include <algorithm>

#include "geom/segment2d.h"

namespace ss2d {

double Polygon2D::signedArea() const {
    const std::size_t n = vertices_.size();
    if (n < 3) return 0.0;
    // Relative to the first vertex to keep precision far from the origin.
    const Vector2D o = vertices_[0];
    double twice = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        twice += (vertices_[i] - o).outerProduct(vertices_[i + 1] - o);
    }
    return 0.5 * twice;
}

bool Polygon2D::contains(const Vector2D& p) const {
    const std::size_t n = vertices_.size();
    if (n == 0 || !p.isValid()) return false;
    for (std::size_t i = 0; i < n; ++i) {
        if (Segment2D(vertices_[i], vertices_[(i + 1) % n]).onSegment(p)) return true;
    }
    if (n < 3) return false;
    // Even-odd crossing count of a ray from p towards +x. The half-open test on y makes
    // a vertex shared by two edges count once.
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vector2D& vi = vertices_[i];
        const Vector2D& vj = vertices_[j];
        if ((vi.y > p.y) != (vj.y > p.y)) {
            const double x = vj.x + (p.y - vj.y) * (vi.x - vj.x) / (vi.y - vj.y);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

Rect2D Polygon2D::boundingBox() const {
    if (vertices_.empty()) return Rect2D(Vector2D::invalid(), -1.0, -1.0);
    double min_x = vertices_[0].x;
    double max_x = min_x;
    double min_y = vertices_[0].y;
    double max_y = min_y;
    for (const Vector2D& v : vertices_) {
        min_x = std::min(min_x, v.x);
        max_x = std::max(max_x, v.x);
        min_y = std::min(min_y, v.y);
        max_y = std::max(max_y, v.y);
    }
    return Rect2D(Vector2D(min_x, min_y), max_x - min_x, max_y - min_y);
}

Vector2D Polygon2D::centroid() const {
    const std::size_t n = vertices_.size();
    if (n == 0) return Vector2D::invalid();
    const Vector2D o = vertices_[0];
    double twice = 0.0;
    Vector2D acc;
    // Sum of fan triangles from the first vertex, each weighted by its signed area.
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vector2D a = vertices_[i] - o;
        const Vector2D b = vertices_[i + 1] - o;
        const double cross = a.outerProduct(b);
        twice += cross;
        acc += (a + b) * cross;
    }
    const Rect2D box = boundingBox();
    const double diag2 = box.width() * box.width() + box.height() * box.height();
    if (std::fabs(twice) <= kGeomEps * std::max(1.0, diag2)) {
        Vector2D mean;
        for (const Vector2D& v : vertices_) mean += v;
        return mean / static_cast<double>(n);
    }
    return o + acc / (3.0 * twice);
}

}  // namespace ss2d
