#include <gtest/gtest.h>

#include <cmath>

#include "geom/circle2d.h"
#include "geom/sector2d.h"

namespace ss2d {
namespace {

constexpr double kTol = 1e-12;

void expectNear(const Vector2D& got, const Vector2D& want, double tol = kTol) {
    EXPECT_TRUE(got.isValid()) << got;
    EXPECT_NEAR(got.x, want.x, tol) << got;
    EXPECT_NEAR(got.y, want.y, tol) << got;
}

const Circle2D kC(Vector2D(0.0, 0.0), 5.0);

TEST(Circle2D, ContainsIncludesBoundary) {
    EXPECT_TRUE(kC.contains(Vector2D(0.0, 0.0)));
    EXPECT_TRUE(kC.contains(Vector2D(3.0, 4.0)));
    EXPECT_FALSE(kC.contains(Vector2D(3.0, 4.01)));
    EXPECT_NEAR(kC.area(), 25.0 * AngleDeg::kPi, kTol);
    const Circle2D bad(Vector2D(0.0, 0.0), -1.0);
    EXPECT_FALSE(bad.isValid());
    EXPECT_FALSE(bad.contains(Vector2D(0.0, 0.0)));
    EXPECT_EQ(bad.intersection(Line2D(Vector2D(0, 0), AngleDeg(0.0))).count, 0);
}

TEST(Circle2D, LineSecantTangentMiss) {
    // y = 3 cuts x^2 + y^2 = 25 at x = -4 and 4, ordered along the line direction (+x).
    const Intersections two = kC.intersection(Line2D(Vector2D(0.0, 3.0), AngleDeg(0.0)));
    ASSERT_EQ(two.count, 2);
    expectNear(two.p1, {-4.0, 3.0});
    expectNear(two.p2, {4.0, 3.0});
    // Reversed direction swaps the order.
    const Intersections rev = kC.intersection(Line2D(Vector2D(0.0, 3.0), AngleDeg(180.0)));
    ASSERT_EQ(rev.count, 2);
    expectNear(rev.p1, {4.0, 3.0});

    const Intersections tangent = kC.intersection(Line2D(Vector2D(-7.0, 5.0), AngleDeg(0.0)));
    ASSERT_EQ(tangent.count, 1);
    expectNear(tangent.p1, {0.0, 5.0});
    EXPECT_FALSE(tangent.p2.isValid());

    EXPECT_EQ(kC.intersection(Line2D(Vector2D(0.0, 6.0), AngleDeg(0.0))).count, 0);
}

TEST(Circle2D, Ray) {
    const Intersections inside = kC.intersection(Ray2D(Vector2D(0.0, 3.0), AngleDeg(0.0)));
    ASSERT_EQ(inside.count, 1);
    expectNear(inside.p1, {4.0, 3.0});
    const Intersections outside = kC.intersection(Ray2D(Vector2D(-10.0, 3.0), AngleDeg(0.0)));
    ASSERT_EQ(outside.count, 2);
    expectNear(outside.p1, {-4.0, 3.0});  // nearest to the origin first
    expectNear(outside.p2, {4.0, 3.0});
    EXPECT_EQ(kC.intersection(Ray2D(Vector2D(10.0, 3.0), AngleDeg(0.0))).count, 0);  // away
    // Starting on the boundary, heading out: only the start point.
    const Intersections start = kC.intersection(Ray2D(Vector2D(-4.0, 3.0), AngleDeg(180.0)));
    ASSERT_EQ(start.count, 1);
    expectNear(start.p1, {-4.0, 3.0});
    // Tangent ray.
    const Intersections t = kC.intersection(Ray2D(Vector2D(-3.0, -5.0), AngleDeg(0.0)));
    ASSERT_EQ(t.count, 1);
    expectNear(t.p1, {0.0, -5.0});
}

TEST(Circle2D, Segment) {
    const Intersections one = kC.intersection(Segment2D(Vector2D(-10.0, 3.0), Vector2D(0.0, 3.0)));
    ASSERT_EQ(one.count, 1);
    expectNear(one.p1, {-4.0, 3.0});
    EXPECT_EQ(kC.intersection(Segment2D(Vector2D(0.0, 0.0), Vector2D(1.0, 0.0))).count, 0);
    const Intersections two = kC.intersection(Segment2D(Vector2D(10.0, 3.0), Vector2D(-10.0, 3.0)));
    ASSERT_EQ(two.count, 2);
    expectNear(two.p1, {4.0, 3.0});
    expectNear(two.p2, {-4.0, 3.0});
    const Intersections tangent =
        kC.intersection(Segment2D(Vector2D(-1.0, 5.0), Vector2D(1.0, 5.0)));
    ASSERT_EQ(tangent.count, 1);
    expectNear(tangent.p1, {0.0, 5.0});
    // Ends exactly on the circle.
    const Intersections ends = kC.intersection(Segment2D(Vector2D(-5.0, 0.0), Vector2D(5.0, 0.0)));
    ASSERT_EQ(ends.count, 2);
    expectNear(ends.p1, {-5.0, 0.0});
    expectNear(ends.p2, {5.0, 0.0});
    // Point segments.
    EXPECT_EQ(kC.intersection(Segment2D(Vector2D(3.0, 4.0), Vector2D(3.0, 4.0))).count, 1);
    EXPECT_EQ(kC.intersection(Segment2D(Vector2D(1.0, 1.0), Vector2D(1.0, 1.0))).count, 0);
}

TEST(Circle2D, CircleCircle) {
    // Centres 8 apart, radii 5: a = 4 along the centre line, half chord 3.
    const Intersections two = kC.intersection(Circle2D(Vector2D(8.0, 0.0), 5.0));
    ASSERT_EQ(two.count, 2);
    expectNear(two.p1, {4.0, -3.0});  // left of the centre line heading +x (smaller y)
    expectNear(two.p2, {4.0, 3.0});

    const Intersections outer = kC.intersection(Circle2D(Vector2D(10.0, 0.0), 5.0));
    ASSERT_EQ(outer.count, 1);
    expectNear(outer.p1, {5.0, 0.0});

    const Intersections inner = kC.intersection(Circle2D(Vector2D(2.0, 0.0), 3.0));
    ASSERT_EQ(inner.count, 1);
    expectNear(inner.p1, {5.0, 0.0});
    // Same pair the other way round.
    const Intersections inner2 = Circle2D(Vector2D(2.0, 0.0), 3.0).intersection(kC);
    ASSERT_EQ(inner2.count, 1);
    expectNear(inner2.p1, {5.0, 0.0});

    EXPECT_EQ(kC.intersection(Circle2D(Vector2D(20.0, 0.0), 5.0)).count, 0);  // apart
    EXPECT_EQ(kC.intersection(Circle2D(Vector2D(1.0, 0.0), 1.0)).count, 0);   // nested
    EXPECT_EQ(kC.intersection(Circle2D(Vector2D(0.0, 0.0), 3.0)).count, 0);   // concentric
    EXPECT_EQ(kC.intersection(kC).count, 0);                                  // identical
}

TEST(Circle2D, Circumcircle) {
    const Circle2D c = Circle2D::circumcircle({0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0});
    ASSERT_TRUE(c.isValid());
    expectNear(c.center(), {2.0, 1.5});
    EXPECT_NEAR(c.radius(), 2.5, kTol);
    // Far from the origin (computed relative to the first point).
    const Circle2D f = Circle2D::circumcircle({1000.0, 1000.0}, {1004.0, 1000.0}, {1000.0, 1003.0});
    expectNear(f.center(), {1002.0, 1001.5}, 1e-9);
    const Circle2D line = Circle2D::circumcircle({0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0});
    EXPECT_FALSE(line.isValid());
    EXPECT_FALSE(line.center().isValid());
    EXPECT_FALSE(Circle2D::circumcircle({1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}).isValid());
}

// ---------------------------------------------------------------- Sector2D

TEST(Sector2D, ContainsFacingPlusX) {
    const Sector2D s(Vector2D(0.0, 0.0), 1.0, 3.0, AngleDeg(-45.0), AngleDeg(45.0));
    ASSERT_TRUE(s.isValid());
    EXPECT_TRUE(s.contains(Vector2D(2.0, 0.0)));
    EXPECT_FALSE(s.contains(Vector2D(0.5, 0.0)));  // inside the hole
    EXPECT_TRUE(s.contains(Vector2D(1.0, 0.0)));   // inner arc
    EXPECT_TRUE(s.contains(Vector2D(3.0, 0.0)));   // outer arc
    EXPECT_FALSE(s.contains(Vector2D(3.1, 0.0)));
    EXPECT_TRUE(s.contains(Vector2D(std::sqrt(2.0), std::sqrt(2.0))));   // on the 45 deg edge
    EXPECT_TRUE(s.contains(Vector2D(std::sqrt(2.0), -std::sqrt(2.0))));  // on the -45 edge
    EXPECT_FALSE(s.contains(Vector2D(0.0, 2.0)));
    EXPECT_FALSE(s.contains(Vector2D(-2.0, 0.0)));
    EXPECT_FALSE(s.contains(Vector2D(0.0, 0.0)));
}

TEST(Sector2D, ContainsAcrossTheSeam) {
    const Sector2D s(Vector2D(1.0, 1.0), 0.0, 2.0, AngleDeg(135.0), AngleDeg(-135.0));
    EXPECT_DOUBLE_EQ(s.spanDeg(), 90.0);
    EXPECT_TRUE(s.contains(Vector2D(-0.5, 1.0)));  // straight at 180
    EXPECT_TRUE(s.contains(Vector2D(0.0, 1.5)));   // ~153 deg
    EXPECT_FALSE(s.contains(Vector2D(2.0, 1.0)));  // 0 deg
    EXPECT_TRUE(s.contains(Vector2D(1.0, 1.0)));   // apex, min radius 0
}

TEST(Sector2D, Area) {
    const Sector2D s(Vector2D(0.0, 0.0), 1.0, 3.0, AngleDeg(-45.0), AngleDeg(45.0));
    EXPECT_NEAR(s.area(), AngleDeg::kPi * (9.0 - 1.0) / 4.0, kTol);
    const Sector2D half(Vector2D(5.0, 5.0), 0.0, 2.0, AngleDeg(90.0), AngleDeg(-90.0));
    EXPECT_NEAR(half.area(), 2.0 * AngleDeg::kPi, kTol);
    const Sector2D thin(Vector2D(0.0, 0.0), 0.0, 2.0, AngleDeg(10.0), AngleDeg(10.0));
    EXPECT_DOUBLE_EQ(thin.area(), 0.0);
    EXPECT_TRUE(thin.contains(Vector2D::polar2vector(1.0, 10.0)));
}

TEST(Sector2D, InvalidRadii) {
    const Sector2D s(Vector2D(0.0, 0.0), 3.0, 1.0, AngleDeg(-45.0), AngleDeg(45.0));
    EXPECT_FALSE(s.isValid());
    EXPECT_FALSE(s.contains(Vector2D(2.0, 0.0)));
    EXPECT_DOUBLE_EQ(s.area(), 0.0);
    EXPECT_FALSE(Sector2D(Vector2D(0, 0), -1.0, 1.0, AngleDeg(0.0), AngleDeg(10.0)).isValid());
}

}  // namespace
}  // namespace ss2d
