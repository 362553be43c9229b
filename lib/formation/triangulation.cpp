#include "formation/triangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace ss2d {
namespace {

// Twice the signed area of (a, b, c); > 0 when c is left of a->b (math frame).
double orient(const Vector2D& a, const Vector2D& b, const Vector2D& c) {
    return (b - a).outerProduct(c - a);
}

// > 0 when d is strictly inside the circumcircle of the positively oriented (a, b, c).
double inCircle(const Vector2D& a, const Vector2D& b, const Vector2D& c, const Vector2D& d) {
    const Vector2D ad = a - d;
    const Vector2D bd = b - d;
    const Vector2D cd = c - d;
    return ad.r2() * bd.outerProduct(cd) - bd.r2() * ad.outerProduct(cd) +
           cd.r2() * ad.outerProduct(bd);
}

std::uint64_t edgeKey(int u, int v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
           static_cast<std::uint32_t>(v);
}

void setError(std::string* error, std::string msg) {
    if (error) *error = std::move(msg);
}

// Incremental builder; works on the caller's point vector by index.
class Builder {
  public:
    Builder(const std::vector<Vector2D>& pts, double scale)
        : p_(pts),
          // Tolerances relative to the extent of the set: orient() scales with length^2,
          // inCircle() with length^4. Near-ties are left unflipped, which is still Delaunay
          // (cocircular points) and keeps Lawson's loop finite.
          orient_eps_(1e-12 * scale * scale),
          circle_eps_(1e-12 * scale * scale * scale * scale) {}

    bool run(const std::vector<int>& order, std::string* error) {
        const int n = static_cast<int>(order.size());
        const Vector2D& p0 = p_[order[0]];
        const Vector2D& p1 = p_[order[1]];
        int k = 2;
        while (k < n && std::fabs(orient(p0, p1, p_[order[k]])) <= orient_eps_) ++k;
        if (k == n) {
            setError(error, "all " + std::to_string(n) +
                                " points lie on one line: no triangle can be formed");
            return false;
        }
        // Fan the leading collinear run to the first point off its line.
        const int apex = order[k];
        const bool left = orient(p0, p_[order[k - 1]], p_[apex]) > 0.0;
        for (int i = 0; i + 1 < k; ++i) {
            if (left)
                addTri(order[i], order[i + 1], apex);
            else
                addTri(order[i + 1], order[i], apex);
        }
        if (left) {
            for (int i = 0; i < k; ++i) hull_.push_back(order[i]);
            hull_.push_back(apex);
        } else {
            hull_.push_back(order[0]);
            hull_.push_back(apex);
            for (int i = k - 1; i >= 1; --i) hull_.push_back(order[i]);
        }
        for (int i = 1; i + 1 < k; ++i) stack_.push_back({order[i], apex});
        legalize();

        for (int i = k + 1; i < n; ++i) {
            if (!insertOutside(order[i])) {
                setError(error, "internal error: point " + std::to_string(order[i]) +
                                    " sees no hull edge");
                return false;
            }
        }
        return true;
    }

    std::vector<Triangulation::Tri> tris_;
    std::vector<int> hull_;

  private:
    void addTri(int a, int b, int c) {
        const int t = static_cast<int>(tris_.size());
        tris_.push_back({a, b, c});
        edges_[edgeKey(a, b)] = t;
        edges_[edgeKey(b, c)] = t;
        edges_[edgeKey(c, a)] = t;
    }
    void setTri(int t, int a, int b, int c) {
        tris_[t] = {a, b, c};
        edges_[edgeKey(a, b)] = t;
        edges_[edgeKey(b, c)] = t;
        edges_[edgeKey(c, a)] = t;
    }
    void eraseTri(int t) {
        const auto& v = tris_[t];
        edges_.erase(edgeKey(v[0], v[1]));
        edges_.erase(edgeKey(v[1], v[2]));
        edges_.erase(edgeKey(v[2], v[0]));
    }
    static int third(const Triangulation::Tri& t, int a, int b) {
        for (int v : t)
            if (v != a && v != b) return v;
        return -1;
    }

    // p is lexicographically after every inserted point, hence outside the hull.
    bool insertOutside(int p) {
        const int h = static_cast<int>(hull_.size());
        const Vector2D& pp = p_[p];
        auto visible = [&](int i) {
            return orient(p_[hull_[i]], p_[hull_[(i + 1) % h]], pp) < -orient_eps_;
        };
        // Start from the most clearly visible edge and grow the chain both ways.
        int best = -1;
        double best_o = -orient_eps_;
        for (int i = 0; i < h; ++i) {
            const double o = orient(p_[hull_[i]], p_[hull_[(i + 1) % h]], pp);
            if (o < best_o) {
                best_o = o;
                best = i;
            }
        }
        if (best < 0) return false;
        int first = best;
        int count = 1;
        while (count < h - 1 && visible((first - 1 + h) % h)) {
            first = (first - 1 + h) % h;
            ++count;
        }
        while (count < h - 1 && visible((first + count) % h)) ++count;

        std::rotate(hull_.begin(), hull_.begin() + first, hull_.end());
        for (int i = 0; i < count; ++i) {
            const int u = hull_[i];
            const int v = hull_[(i + 1) % h];
            addTri(u, p, v);
            stack_.push_back({u, v});
        }
        // Chain hull_[0..count] becomes hull_[0], p, hull_[count].
        std::vector<int> next;
        next.reserve(h + 2 - count);
        next.push_back(hull_[0]);
        next.push_back(p);
        for (int i = count; i < h; ++i) next.push_back(hull_[i]);
        hull_ = std::move(next);
        legalize();
        return true;
    }

    void legalize() {
        while (!stack_.empty()) {
            const auto [a, b] = stack_.back();
            stack_.pop_back();
            const auto i1 = edges_.find(edgeKey(a, b));
            const auto i2 = edges_.find(edgeKey(b, a));
            if (i1 == edges_.end() || i2 == edges_.end()) continue;  // hull edge
            const int t1 = i1->second;
            const int t2 = i2->second;
            const int c = third(tris_[t1], a, b);
            const int d = third(tris_[t2], a, b);
            if (inCircle(p_[a], p_[b], p_[c], p_[d]) <= circle_eps_) continue;
            // Quad a, d, b, c (counter-clockwise); the new diagonal c-d must lie inside it.
            if (orient(p_[a], p_[d], p_[c]) <= orient_eps_ ||
                orient(p_[d], p_[b], p_[c]) <= orient_eps_)
                continue;
            eraseTri(t1);
            eraseTri(t2);
            setTri(t1, a, d, c);
            setTri(t2, d, b, c);
            stack_.push_back({a, d});
            stack_.push_back({d, b});
            stack_.push_back({b, c});
            stack_.push_back({c, a});
        }
    }

    const std::vector<Vector2D>& p_;
    double orient_eps_;
    double circle_eps_;
    std::unordered_map<std::uint64_t, int> edges_;
    std::vector<std::pair<int, int>> stack_;
};

}  // namespace

std::optional<Triangulation> Triangulation::build(std::vector<Vector2D> points,
                                                  std::string* error) {
    const int n = static_cast<int>(points.size());
    if (n == 0) {
        setError(error, "no points");
        return std::nullopt;
    }
    for (int i = 0; i < n; ++i) {
        if (!points[i].isValid()) {
            setError(error, "point " + std::to_string(i) + " is not finite");
            return std::nullopt;
        }
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        if (points[a].x != points[b].x) return points[a].x < points[b].x;
        if (points[a].y != points[b].y) return points[a].y < points[b].y;
        return a < b;
    });
    for (int i = 0; i + 1 < n; ++i) {
        if (points[order[i]].equalsWeakly(points[order[i + 1]], kGeomEps)) {
            const int a = std::min(order[i], order[i + 1]);
            const int b = std::max(order[i], order[i + 1]);
            setError(error,
                     "points " + std::to_string(a) + " and " + std::to_string(b) + " coincide");
            return std::nullopt;
        }
    }
    Triangulation t;
    t.points_ = std::move(points);
    if (n == 1) {
        t.hull_ = {0};
        return t;
    }
    if (n == 2) {
        setError(error, "2 points lie on one line: a triangulation needs 3 points not on a line");
        return std::nullopt;
    }

    double lo_x = t.points_[0].x, hi_x = lo_x, lo_y = t.points_[0].y, hi_y = lo_y;
    for (const auto& p : t.points_) {
        lo_x = std::min(lo_x, p.x);
        hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_y = std::max(hi_y, p.y);
    }
    const double scale = std::max({hi_x - lo_x, hi_y - lo_y, 1e-6});

    Builder b(t.points_, scale);
    if (!b.run(order, error)) return std::nullopt;
    t.tris_ = std::move(b.tris_);
    t.hull_ = std::move(b.hull_);
    t.min_x_ = lo_x;
    t.max_x_ = hi_x;
    t.min_y_ = lo_y;
    t.max_y_ = hi_y;
    t.buildLookup();
    return t;
}

void Triangulation::buildLookup() {
    frames_.clear();
    frames_.reserve(tris_.size());
    for (const auto& t : tris_) {
        const Vector2D& a = points_[t[0]];
        const Vector2D e1 = points_[t[1]] - a;
        const Vector2D e2 = points_[t[2]] - a;
        const double det = e1.outerProduct(e2);
        // Inverse of the matrix with columns e1, e2.
        frames_.push_back({a, e2.y / det, -e2.x / det, -e1.y / det, e1.x / det});
    }

    // About two cells per triangle, shaped like the bounding box.
    const double w = std::max(max_x_ - min_x_, 1e-9);
    const double h = std::max(max_y_ - min_y_, 1e-9);
    const double cells = std::max(1.0, 2.0 * static_cast<double>(tris_.size()));
    nx_ = std::clamp(static_cast<int>(std::round(std::sqrt(cells * w / h))), 1, 256);
    ny_ = std::clamp(static_cast<int>(std::round(cells / nx_)), 1, 256);
    inv_cell_w_ = nx_ / w;
    inv_cell_h_ = ny_ / h;

    auto cellX = [&](double x) {
        return std::clamp(static_cast<int>((x - min_x_) * inv_cell_w_), 0, nx_ - 1);
    };
    auto cellY = [&](double y) {
        return std::clamp(static_cast<int>((y - min_y_) * inv_cell_h_), 0, ny_ - 1);
    };
    // Conservative: a triangle is listed in every cell its bounding box touches.
    std::vector<std::vector<int>> buckets(static_cast<std::size_t>(nx_) * ny_);
    for (int i = 0; i < static_cast<int>(tris_.size()); ++i) {
        const auto& t = tris_[i];
        double x0 = points_[t[0]].x, x1 = x0, y0 = points_[t[0]].y, y1 = y0;
        for (int v : t) {
            x0 = std::min(x0, points_[v].x);
            x1 = std::max(x1, points_[v].x);
            y0 = std::min(y0, points_[v].y);
            y1 = std::max(y1, points_[v].y);
        }
        for (int cy = cellY(y0); cy <= cellY(y1); ++cy)
            for (int cx = cellX(x0); cx <= cellX(x1); ++cx)
                buckets[static_cast<std::size_t>(cy) * nx_ + cx].push_back(i);
    }
    cell_start_.assign(buckets.size() + 1, 0);
    cell_tris_.clear();
    for (std::size_t c = 0; c < buckets.size(); ++c) {
        cell_start_[c] = static_cast<int>(cell_tris_.size());
        cell_tris_.insert(cell_tris_.end(), buckets[c].begin(), buckets[c].end());
    }
    cell_start_.back() = static_cast<int>(cell_tris_.size());
}

bool Triangulation::weightsIn(int tri, const Vector2D& p, std::array<double, 3>& w) const {
    // Edge tolerance in weight units: far below a millimetre on a 100 m field.
    constexpr double kEdgeEps = 1e-12;
    const TriFrame& f = frames_[tri];
    const Vector2D d = p - f.a;
    const double wb = f.m00 * d.x + f.m01 * d.y;
    const double wc = f.m10 * d.x + f.m11 * d.y;
    const double wa = 1.0 - wb - wc;
    if (wa < -kEdgeEps || wb < -kEdgeEps || wc < -kEdgeEps) return false;
    w = {std::max(wa, 0.0), std::max(wb, 0.0), std::max(wc, 0.0)};
    const double s = w[0] + w[1] + w[2];
    for (double& x : w) x /= s;
    return true;
}

int Triangulation::findTriangle(const Vector2D& p) const {
    if (tris_.empty() || !p.isValid()) return -1;
    if (p.x < min_x_ || p.x > max_x_ || p.y < min_y_ || p.y > max_y_) return -1;
    const int cx = std::min(static_cast<int>((p.x - min_x_) * inv_cell_w_), nx_ - 1);
    const int cy = std::min(static_cast<int>((p.y - min_y_) * inv_cell_h_), ny_ - 1);
    const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
    std::array<double, 3> w;
    for (int i = cell_start_[c]; i < cell_start_[c + 1]; ++i)
        if (weightsIn(cell_tris_[i], p, w)) return cell_tris_[i];
    return -1;
}

Triangulation::Location Triangulation::locate(const Vector2D& p) const {
    Location loc;
    if (points_.empty() || !p.isValid()) return loc;
    if (points_.size() == 1) {
        loc.weight = {1.0, 0.0, 0.0};
        loc.inside = p == points_[0];
        return loc;
    }
    const int t = findTriangle(p);
    if (t >= 0) {
        loc.vertex = tris_[t];
        weightsIn(t, p, loc.weight);
        loc.inside = true;
        // Exactly at a sample: reproduce it bit for bit.
        for (int k = 0; k < 3; ++k) {
            if (points_[loc.vertex[k]] == p) {
                loc.weight = {0.0, 0.0, 0.0};
                loc.weight[k] = 1.0;
            }
        }
        return loc;
    }
    // Outside: nearest point of the hull boundary (the projection onto the convex hull).
    const int h = static_cast<int>(hull_.size());
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < h; ++i) {
        const int u = hull_[i];
        const int v = hull_[(i + 1) % h];
        const Vector2D e = points_[v] - points_[u];
        const double len2 = e.r2();
        double s = len2 > 0.0 ? (p - points_[u]).innerProduct(e) / len2 : 0.0;
        s = std::clamp(s, 0.0, 1.0);
        const double d2 = (points_[u] + e * s).dist2(p);
        if (d2 < best) {
            best = d2;
            loc.vertex = {u, v, u};
            loc.weight = {1.0 - s, s, 0.0};
        }
    }
    return loc;
}

}  // namespace ss2d
