#pragma once

// Delaunay triangulation of a small point set (the ball positions of a formation's samples)
// with a constant-time-ish point lookup for the per-cycle query.
//
// Construction is incremental: points are inserted in lexicographic (x, then y) order, so each
// new point lies outside the current convex hull and is joined to the hull edges it sees;
// Lawson edge flips then restore the empty-circumcircle property. No super-triangle is used,
// so the result always covers exactly the convex hull of the input.
//
// Triangles are stored with positive signed area (Triangle2D convention: counter-clockwise in
// the math frame, clockwise as drawn by the y-down monitor).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geom/vector2d.h"

namespace ss2d {

class Triangulation {
  public:
    using Tri = std::array<int, 3>;

    // Where a query point falls: the three point indices and barycentric weights (>= 0, sum 1).
    // Outside the convex hull the point is projected onto the nearest hull edge: then
    // weight[2] == 0 and vertex[2] repeats vertex[0]. With a single input point every
    // vertex is 0 and weight is {1, 0, 0}.
    struct Location {
        std::array<int, 3> vertex{};
        std::array<double, 3> weight{};
        bool inside = false;  // in a triangle (edges included), not projected
    };

    Triangulation() = default;

    // Fails (nullopt, *error set when error != nullptr) on: no points, a non-finite point,
    // two coincident points, exactly two points, or all points on one line. A single point
    // is accepted: it has no triangles and every query locates to it.
    static std::optional<Triangulation> build(std::vector<Vector2D> points, std::string* error);

    const std::vector<Vector2D>& points() const { return points_; }
    const std::vector<Tri>& triangles() const { return tris_; }
    // Boundary vertex indices in positive (counter-clockwise, math frame) order. Points lying
    // on a hull edge are included.
    const std::vector<int>& hull() const { return hull_; }

    // Index into triangles() of a triangle containing p (edges count), or -1.
    int findTriangle(const Vector2D& p) const;
    // Always succeeds for a built triangulation and a finite p; an invalid p or an empty
    // triangulation gives a Location whose weights are all 0.
    Location locate(const Vector2D& p) const;

  private:
    // Affine map from a triangle to its barycentric weights (wb, wc) = m * (p - a).
    struct TriFrame {
        Vector2D a;
        double m00, m01, m10, m11;
    };

    void buildLookup();
    bool weightsIn(int tri, const Vector2D& p, std::array<double, 3>& w) const;

    std::vector<Vector2D> points_;
    std::vector<Tri> tris_;
    std::vector<int> hull_;
    std::vector<TriFrame> frames_;

    // Uniform grid over the bounding box; cell_start_ (size cells+1) indexes cell_tris_.
    double min_x_ = 0.0, min_y_ = 0.0, inv_cell_w_ = 0.0, inv_cell_h_ = 0.0;
    double max_x_ = 0.0, max_y_ = 0.0;
    int nx_ = 0, ny_ = 0;
    std::vector<int> cell_start_;
    std::vector<int> cell_tris_;
};

}  // namespace ss2d
