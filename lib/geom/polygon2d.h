#pragma once

// Simple polygon given by its vertices in order (either winding); the closing edge from
// the last vertex back to the first is implicit.

#include <utility>
#include <vector>

#include "geom/rect2d.h"
#include "geom/vector2d.h"

namespace ss2d {

class Polygon2D {
  public:
    Polygon2D() = default;
    explicit Polygon2D(std::vector<Vector2D> vertices) : vertices_(std::move(vertices)) {}

    const std::vector<Vector2D>& vertices() const { return vertices_; }
    void addVertex(const Vector2D& p) { vertices_.push_back(p); }
    std::size_t size() const { return vertices_.size(); }

    // Shoelace formula; > 0 when the vertices run towards larger angles (clockwise on
    // the y-down monitor). Fewer than 3 vertices give 0.
    double signedArea() const;
    double area() const { return std::fabs(signedArea()); }

    // Points on an edge or vertex (within kGeomEps) count as inside. Interior is decided
    // by the even-odd rule, so self-intersecting input gives the even-odd region.
    // Fewer than 3 vertices: only points on the vertices/edge count.
    bool contains(const Vector2D& p) const;

    // Smallest axis-aligned box around the vertices; invalid Rect2D (negative size) if empty.
    Rect2D boundingBox() const;

    // Area centroid; for a zero-area polygon falls back to the mean of the vertices;
    // invalid if there are no vertices.
    Vector2D centroid() const;

  private:
    std::vector<Vector2D> vertices_;
};

}  // namespace ss2d
