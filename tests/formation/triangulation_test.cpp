#include "formation/triangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "geom/triangle2d.h"

namespace ss2d {
namespace {

Triangle2D triangleOf(const Triangulation& t, int i) {
    const auto& v = t.triangles()[i];
    return Triangle2D(t.points()[v[0]], t.points()[v[1]], t.points()[v[2]]);
}

// Largest amount by which any point lies inside any triangle's circumcircle (metres);
// <= 0 (up to rounding) for a Delaunay triangulation.
double worstCircumcircleIntrusion(const Triangulation& t) {
    double worst = -1e300;
    for (int i = 0; i < static_cast<int>(t.triangles().size()); ++i) {
        const auto& v = t.triangles()[i];
        const Circle2D c = triangleOf(t, i).circumcircle();
        for (int p = 0; p < static_cast<int>(t.points().size()); ++p) {
            if (p == v[0] || p == v[1] || p == v[2]) continue;
            worst = std::max(worst, c.radius() - c.center().dist(t.points()[p]));
        }
    }
    return worst;
}

double hullArea(const Triangulation& t) {
    double a = 0.0;
    const auto& h = t.hull();
    for (std::size_t i = 0; i < h.size(); ++i)
        a += t.points()[h[i]].outerProduct(t.points()[h[(i + 1) % h.size()]]);
    return 0.5 * a;
}

void expectValidCover(const Triangulation& t) {
    double sum = 0.0;
    std::set<int> used;
    for (int i = 0; i < static_cast<int>(t.triangles().size()); ++i) {
        const double a = triangleOf(t, i).signedArea();
        EXPECT_GT(a, 0.0) << "triangle " << i << " is not positively oriented";
        sum += a;
        for (int v : t.triangles()[i]) used.insert(v);
    }
    // Triangles tile the convex hull exactly and use every point.
    EXPECT_NEAR(sum, hullArea(t), 1e-9 * std::max(1.0, sum));
    EXPECT_EQ(used.size(), t.points().size());
}

TEST(Triangulation, UnitSquareGivesTwoTrianglesWithEmptyCircumcircles) {
    const auto t = Triangulation::build({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, nullptr);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->triangles().size(), 2u);
    EXPECT_EQ(t->hull().size(), 4u);
    expectValidCover(*t);
    // All four corners are cocircular (centre (0.5, 0.5), r = sqrt(0.5)): the fourth point
    // lies on, never strictly inside, either circumcircle.
    for (int i = 0; i < 2; ++i) {
        const Circle2D c = triangleOf(*t, i).circumcircle();
        EXPECT_NEAR(c.center().x, 0.5, 1e-12);
        EXPECT_NEAR(c.center().y, 0.5, 1e-12);
        EXPECT_NEAR(c.radius(), std::sqrt(0.5), 1e-12);
    }
    EXPECT_LE(worstCircumcircleIntrusion(*t), 1e-12);
}

TEST(Triangulation, DiamondUsesTheShortDiagonal) {
    // Hand-worked: the circle through (0,0), (4,0), (2,1) has centre (2,-1.5), r = 2.5 and holds
    // (2,-1), so the long diagonal is illegal; the circle through (0,0), (2,1), (2,-1) has
    // centre (1.25, 0), r = 1.25 and leaves (4,0) outside.
    const std::vector<Vector2D> pts = {{0, 0}, {4, 0}, {2, 1}, {2, -1}};
    const auto t = Triangulation::build(pts, nullptr);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->triangles().size(), 2u);
    for (const auto& tri : t->triangles()) {
        const std::set<int> v(tri.begin(), tri.end());
        EXPECT_TRUE(v.count(2) && v.count(3)) << "every triangle uses the diagonal 2-3";
    }
    for (int i = 0; i < 2; ++i) {
        const Circle2D c = triangleOf(*t, i).circumcircle();
        EXPECT_NEAR(c.radius(), 1.25, 1e-12);
    }
}

TEST(Triangulation, RandomPointsAreDelaunay) {
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> ux(-52.5, 52.5);
    std::uniform_real_distribution<double> uy(-34.0, 34.0);
    for (int round = 0; round < 5; ++round) {
        std::vector<Vector2D> pts;
        for (int i = 0; i < 60 + 50 * round; ++i) pts.emplace_back(ux(rng), uy(rng));
        const auto t = Triangulation::build(pts, nullptr);
        ASSERT_TRUE(t);
        expectValidCover(*t);
        EXPECT_LE(worstCircumcircleIntrusion(*t), 1e-9);
        // Euler for points in general position: T = 2n - 2 - h.
        EXPECT_EQ(t->triangles().size(), 2 * pts.size() - 2 - t->hull().size());
    }
}

TEST(Triangulation, GridWithCocircularQuadsAndCollinearHull) {
    std::vector<Vector2D> pts;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 4; ++j) pts.emplace_back(-50.0 + 20.0 * i, -30.0 + 20.0 * j);
    const auto t = Triangulation::build(pts, nullptr);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->triangles().size(), 2u * 5u * 3u);
    EXPECT_EQ(t->hull().size(), 16u);  // every boundary point of the grid
    expectValidCover(*t);
    EXPECT_NEAR(hullArea(*t), 100.0 * 60.0, 1e-9);
    EXPECT_LE(worstCircumcircleIntrusion(*t), 1e-9);
}

TEST(Triangulation, LeadingCollinearRun) {
    // Five points on x = 0 come first in sorted order, then the apex.
    std::vector<Vector2D> pts = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}, {3, 2}, {5, 0}};
    const auto t = Triangulation::build(pts, nullptr);
    ASSERT_TRUE(t);
    expectValidCover(*t);
    EXPECT_LE(worstCircumcircleIntrusion(*t), 1e-12);
}

TEST(Triangulation, RejectsDegenerateInput) {
    std::string err;
    EXPECT_FALSE(Triangulation::build({}, &err));
    EXPECT_EQ(err, "no points");
    EXPECT_FALSE(Triangulation::build({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, &err));
    EXPECT_NE(err.find("all 4 points lie on one line"), std::string::npos) << err;
    EXPECT_FALSE(Triangulation::build({{0, 0}, {1, 1}}, &err));
    EXPECT_NE(err.find("on one line"), std::string::npos) << err;
    EXPECT_FALSE(Triangulation::build({{0, 0}, {1, 0}, {0, 1}, {1, 0}}, &err));
    EXPECT_EQ(err, "points 1 and 3 coincide");
    EXPECT_FALSE(Triangulation::build({{0, 0}, {1, 0}, {0, Vector2D::invalid().y}}, &err));
    EXPECT_EQ(err, "point 2 is not finite");
}

TEST(Triangulation, SinglePointLocatesToItself) {
    const auto t = Triangulation::build({{3, 4}}, nullptr);
    ASSERT_TRUE(t);
    EXPECT_TRUE(t->triangles().empty());
    const auto loc = t->locate({-20, 7});
    EXPECT_EQ(loc.vertex[0], 0);
    EXPECT_EQ(loc.weight[0], 1.0);
}

TEST(Triangulation, LocateInsideAndProjectOutside) {
    const auto t = Triangulation::build({{0, 0}, {10, 0}, {0, 10}}, nullptr);
    ASSERT_TRUE(t);
    auto blend = [&](const Triangulation::Location& l) {
        Vector2D p;
        for (int k = 0; k < 3; ++k) p += t->points()[l.vertex[k]] * l.weight[k];
        return p;
    };
    auto loc = t->locate({2, 3});
    EXPECT_TRUE(loc.inside);
    EXPECT_NEAR(blend(loc).x, 2.0, 1e-12);
    EXPECT_NEAR(blend(loc).y, 3.0, 1e-12);
    // Below the edge (0,0)-(10,0): projected straight up to (5, 0).
    loc = t->locate({5, -3});
    EXPECT_FALSE(loc.inside);
    EXPECT_NEAR(blend(loc).x, 5.0, 1e-12);
    EXPECT_NEAR(blend(loc).y, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(loc.weight[0] + loc.weight[1], 1.0);
    EXPECT_EQ(loc.weight[2], 0.0);
    // Beyond the corner (0,0): its nearest hull point is the corner itself.
    loc = t->locate({-2, -1});
    EXPECT_NEAR(blend(loc).x, 0.0, 1e-12);
    EXPECT_NEAR(blend(loc).y, 0.0, 1e-12);
    // Beyond the hypotenuse: foot of the perpendicular from (10, 10) is (5, 5).
    loc = t->locate({10, 10});
    EXPECT_NEAR(blend(loc).x, 5.0, 1e-12);
    EXPECT_NEAR(blend(loc).y, 5.0, 1e-12);
    // Invalid query: no weights.
    loc = t->locate(Vector2D::invalid());
    EXPECT_EQ(loc.weight[0] + loc.weight[1] + loc.weight[2], 0.0);
}

TEST(Triangulation, GridLookupAgreesWithBruteForce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(-52.5, 52.5);
    std::uniform_real_distribution<double> uy(-34.0, 34.0);
    std::vector<Vector2D> pts;
    for (int i = 0; i < 150; ++i) pts.emplace_back(ux(rng), uy(rng));
    const auto t = Triangulation::build(pts, nullptr);
    ASSERT_TRUE(t);
    std::uniform_real_distribution<double> qx(-60, 60);
    std::uniform_real_distribution<double> qy(-40, 40);
    for (int q = 0; q < 5000; ++q) {
        const Vector2D p(qx(rng), qy(rng));
        bool brute = false;
        for (int i = 0; i < static_cast<int>(t->triangles().size()) && !brute; ++i) {
            const auto w = triangleOf(*t, i).barycentric(p);
            brute = w && w->wa > 1e-9 && w->wb > 1e-9 && w->wc > 1e-9;
        }
        const int found = t->findTriangle(p);
        if (brute) {
            ASSERT_GE(found, 0) << p;
        }
        if (found >= 0) {
            EXPECT_TRUE(triangleOf(*t, found).contains(p)) << p;
        }
    }
}

}  // namespace
}  // namespace ss2d
