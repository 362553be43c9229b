#include <gtest/gtest.h>

#include "geom/polygon2d.h"
#include "geom/triangle2d.h"

namespace ss2d {
namespace {

constexpr double kTol = 1e-12;

void expectNear(const Vector2D& got, const Vector2D& want, double tol = kTol) {
    EXPECT_TRUE(got.isValid()) << got;
    EXPECT_NEAR(got.x, want.x, tol) << got;
    EXPECT_NEAR(got.y, want.y, tol) << got;
}

// 3-4-5 right triangle: hand-worked centres are easy.
const Triangle2D kT(Vector2D(0.0, 0.0), Vector2D(4.0, 0.0), Vector2D(0.0, 3.0));

TEST(Triangle2D, Areas) {
    EXPECT_DOUBLE_EQ(kT.signedArea(), 6.0);
    EXPECT_DOUBLE_EQ(kT.area(), 6.0);
    const Triangle2D rev(kT.a(), kT.c(), kT.b());
    EXPECT_DOUBLE_EQ(rev.signedArea(), -6.0);
    EXPECT_DOUBLE_EQ(rev.area(), 6.0);
    EXPECT_FALSE(kT.isDegenerate());
}

TEST(Triangle2D, Centres) {
    expectNear(kT.centroid(), {4.0 / 3.0, 1.0});
    expectNear(kT.circumcentre(), {2.0, 1.5});  // midpoint of the hypotenuse
    EXPECT_NEAR(kT.circumcircle().radius(), 2.5, kTol);
    expectNear(kT.incentre(), {1.0, 1.0});  // inradius (3 + 4 - 5) / 2 = 1
}

TEST(Triangle2D, Barycentric) {
    const auto w = kT.barycentric(Vector2D(1.0, 1.0));
    ASSERT_TRUE(w.has_value());
    EXPECT_NEAR(w->wa, 5.0 / 12.0, kTol);
    EXPECT_NEAR(w->wb, 3.0 / 12.0, kTol);
    EXPECT_NEAR(w->wc, 4.0 / 12.0, kTol);
    const auto vb = kT.barycentric(kT.b());
    ASSERT_TRUE(vb.has_value());
    EXPECT_NEAR(vb->wa, 0.0, kTol);
    EXPECT_NEAR(vb->wb, 1.0, kTol);
    EXPECT_NEAR(vb->wc, 0.0, kTol);
    // Outside: one negative weight, still reconstructs the point.
    const Vector2D p(4.0, 3.0);
    const auto wo = kT.barycentric(p);
    ASSERT_TRUE(wo.has_value());
    EXPECT_NEAR(wo->wa, -1.0, kTol);
    const Vector2D back = kT.a() * wo->wa + kT.b() * wo->wb + kT.c() * wo->wc;
    expectNear(back, p);
    // Linear interpolation of a value given at the corners (the Delaunay use case):
    // f = 2x + 3y + 1 is reproduced exactly.
    const Vector2D q(0.7, 1.9);
    const auto wq = kT.barycentric(q);
    ASSERT_TRUE(wq.has_value());
    const double f = wq->wa * 1.0 + wq->wb * 9.0 + wq->wc * 10.0;
    EXPECT_NEAR(f, 2.0 * q.x + 3.0 * q.y + 1.0, kTol);
}

TEST(Triangle2D, ContainsIncludesEdges) {
    EXPECT_TRUE(kT.contains(Vector2D(1.0, 1.0)));
    EXPECT_TRUE(kT.contains(Vector2D(2.0, 0.0)));  // edge
    EXPECT_TRUE(kT.contains(Vector2D(2.0, 1.5)));  // hypotenuse
    EXPECT_TRUE(kT.contains(Vector2D(4.0, 0.0)));  // vertex
    EXPECT_FALSE(kT.contains(Vector2D(2.0, 1.6)));
    EXPECT_FALSE(kT.contains(Vector2D(-0.1, 1.0)));
    const Triangle2D rev(kT.a(), kT.c(), kT.b());  // winding does not matter
    EXPECT_TRUE(rev.contains(Vector2D(1.0, 1.0)));
    EXPECT_FALSE(rev.contains(Vector2D(3.0, 3.0)));
}

TEST(Triangle2D, DegenerateTriangle) {
    const Triangle2D d(Vector2D(0.0, 0.0), Vector2D(1.0, 1.0), Vector2D(2.0, 2.0));
    EXPECT_TRUE(d.isDegenerate());
    EXPECT_DOUBLE_EQ(d.area(), 0.0);
    EXPECT_FALSE(d.contains(Vector2D(1.0, 1.0)));
    EXPECT_FALSE(d.barycentric(Vector2D(1.0, 1.0)).has_value());
    EXPECT_FALSE(d.circumcentre().isValid());
    EXPECT_FALSE(d.incentre().isValid());
    expectNear(d.centroid(), {1.0, 1.0});  // still defined
    const Triangle2D point(Vector2D(3.0, 3.0), Vector2D(3.0, 3.0), Vector2D(3.0, 3.0));
    EXPECT_TRUE(point.isDegenerate());
    EXPECT_FALSE(point.incentre().isValid());
}

// ---------------------------------------------------------------- Polygon2D

const Polygon2D kSquare({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}});
// L shape: 4x1 foot plus 1x3 upright.
const Polygon2D kL({{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}});

TEST(Polygon2D, AreaAndWinding) {
    EXPECT_DOUBLE_EQ(kSquare.signedArea(), 16.0);
    EXPECT_DOUBLE_EQ(kL.area(), 7.0);
    Polygon2D rev;
    for (auto it = kSquare.vertices().rbegin(); it != kSquare.vertices().rend(); ++it) {
        rev.addVertex(*it);
    }
    EXPECT_DOUBLE_EQ(rev.signedArea(), -16.0);
    EXPECT_DOUBLE_EQ(rev.area(), 16.0);
    EXPECT_TRUE(rev.contains(Vector2D(2.0, 2.0)));
}

TEST(Polygon2D, ContainsConvex) {
    EXPECT_TRUE(kSquare.contains(Vector2D(2.0, 2.0)));
    EXPECT_TRUE(kSquare.contains(Vector2D(4.0, 2.0)));  // edge counts as inside
    EXPECT_TRUE(kSquare.contains(Vector2D(0.0, 0.0)));  // vertex too
    EXPECT_FALSE(kSquare.contains(Vector2D(5.0, 2.0)));
    EXPECT_FALSE(kSquare.contains(Vector2D(2.0, -0.001)));
}

TEST(Polygon2D, ContainsConcave) {
    EXPECT_FALSE(kL.contains(Vector2D(2.0, 2.0)));  // in the notch
    EXPECT_TRUE(kL.contains(Vector2D(0.5, 3.0)));
    EXPECT_TRUE(kL.contains(Vector2D(3.0, 0.5)));
    EXPECT_TRUE(kL.contains(Vector2D(1.0, 2.0)));    // inner edge
    EXPECT_TRUE(kL.contains(Vector2D(0.5, 1.0)));    // horizontal ray passes a vertex
    EXPECT_FALSE(kL.contains(Vector2D(-0.5, 1.0)));  // same ray, from outside
}

TEST(Polygon2D, BoundingBoxAndCentroid) {
    const Rect2D box = kL.boundingBox();
    ASSERT_TRUE(box.isValid());
    EXPECT_EQ(box.topLeft(), Vector2D(0.0, 0.0));
    EXPECT_DOUBLE_EQ(box.width(), 4.0);
    EXPECT_DOUBLE_EQ(box.height(), 4.0);
    expectNear(kSquare.centroid(), {2.0, 2.0});
    // Foot: area 4 at (2, 0.5); upright: area 3 at (0.5, 2.5).
    expectNear(kL.centroid(), {9.5 / 7.0, 9.5 / 7.0});
    const Polygon2D far({{1000.0, 1000.0}, {1004.0, 1000.0}, {1004.0, 1004.0}, {1000.0, 1004.0}});
    expectNear(far.centroid(), {1002.0, 1002.0}, 1e-9);
}

TEST(Polygon2D, DegenerateInput) {
    const Polygon2D empty;
    EXPECT_DOUBLE_EQ(empty.area(), 0.0);
    EXPECT_FALSE(empty.contains(Vector2D(0.0, 0.0)));
    EXPECT_FALSE(empty.boundingBox().isValid());
    EXPECT_FALSE(empty.centroid().isValid());

    const Polygon2D two({{0.0, 0.0}, {2.0, 0.0}});
    EXPECT_DOUBLE_EQ(two.area(), 0.0);
    EXPECT_TRUE(two.contains(Vector2D(1.0, 0.0)));  // on its only edge
    EXPECT_FALSE(two.contains(Vector2D(1.0, 1.0)));

    const Polygon2D flat({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}});
    EXPECT_DOUBLE_EQ(flat.area(), 0.0);
    expectNear(flat.centroid(), {1.0, 0.0});  // mean of the vertices
}

}  // namespace
}  // namespace ss2d
