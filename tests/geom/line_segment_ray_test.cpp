#include <gtest/gtest.h>

#include <cmath>

#include "geom/line2d.h"
#include "geom/ray2d.h"
#include "geom/segment2d.h"

namespace ss2d {
namespace {

constexpr double kTol = 1e-12;

void expectNear(const Vector2D& got, const Vector2D& want, double tol = kTol) {
    EXPECT_TRUE(got.isValid()) << got;
    EXPECT_NEAR(got.x, want.x, tol) << got;
    EXPECT_NEAR(got.y, want.y, tol) << got;
}

// ---------------------------------------------------------------- Line2D

TEST(Line2D, TwoPointsDistanceAndProjection) {
    const Line2D l(Vector2D(0.0, 0.0), Vector2D(2.0, 2.0));  // y = x
    ASSERT_TRUE(l.isValid());
    EXPECT_NEAR(l.dist(Vector2D(1.0, 0.0)), 1.0 / std::sqrt(2.0), kTol);
    EXPECT_NEAR(l.dist(Vector2D(5.0, 5.0)), 0.0, kTol);
    expectNear(l.projection(Vector2D(1.0, 0.0)), {0.5, 0.5});
    expectNear(l.direction(), {1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0)});
    // Coefficients are normalised: a^2 + b^2 = 1.
    EXPECT_NEAR(l.a() * l.a() + l.b() * l.b(), 1.0, kTol);
}

TEST(Line2D, CoefficientsAreNormalised) {
    const Line2D l(1.0, 1.0, -2.0);  // x + y = 2
    EXPECT_NEAR(l.dist(Vector2D(0.0, 0.0)), std::sqrt(2.0), kTol);
    EXPECT_NEAR(l.dist(Vector2D(1.0, 1.0)), 0.0, kTol);
    EXPECT_FALSE(Line2D(0.0, 0.0, 1.0).isValid());
}

TEST(Line2D, SignedDistanceIsPositiveOnTheRight) {
    // Heading +x, the point with larger y is on the right in the y-down frame.
    const Line2D l(Vector2D(0.0, 0.0), Vector2D(1.0, 0.0));
    EXPECT_NEAR(l.signedDist(Vector2D(5.0, 1.0)), 1.0, kTol);
    EXPECT_NEAR(l.signedDist(Vector2D(5.0, -2.0)), -2.0, kTol);
}

TEST(Line2D, PointAndAngle) {
    const Line2D h(Vector2D(0.0, 1.0), AngleDeg(0.0));   // y = 1
    const Line2D v(Vector2D(3.0, 0.0), AngleDeg(90.0));  // x = 3
    expectNear(h.intersection(v), {3.0, 1.0});
    expectNear(v.intersection(h), {3.0, 1.0});
    const Line2D d(Vector2D(1.0, 1.0), AngleDeg(-135.0));  // through the origin
    EXPECT_NEAR(d.dist(Vector2D(0.0, 0.0)), 0.0, kTol);
    EXPECT_NEAR(d.dist(Vector2D(-4.0, -4.0)), 0.0, 1e-12);
}

TEST(Line2D, ParallelAndCoincidentLinesHaveNoIntersection) {
    const Line2D a(Vector2D(0.0, 0.0), Vector2D(1.0, 1.0));
    const Line2D b(Vector2D(0.0, 1.0), Vector2D(1.0, 2.0));
    EXPECT_TRUE(a.isParallel(b));
    EXPECT_FALSE(a.intersection(b).isValid());
    EXPECT_FALSE(a.intersection(a).isValid());
    // Opposite directions are parallel too.
    const Line2D c(Vector2D(5.0, 5.0), Vector2D(3.0, 3.0));
    EXPECT_TRUE(a.isParallel(c));
    EXPECT_FALSE(a.intersection(c).isValid());
    EXPECT_FALSE(a.isParallel(Line2D(Vector2D(0.0, 0.0), AngleDeg(44.0))));
}

TEST(Line2D, InvalidFromCoincidentPoints) {
    const Line2D l(Vector2D(1.0, 2.0), Vector2D(1.0, 2.0));
    EXPECT_FALSE(l.isValid());
    EXPECT_FALSE(l.intersection(Line2D(Vector2D(0, 0), AngleDeg(90.0))).isValid());
}

TEST(Line2D, PerpendicularAndBisector) {
    const Line2D l(Vector2D(0.0, 0.0), Vector2D(1.0, 1.0));
    const Line2D p = l.perpendicular(Vector2D(2.0, 0.0));  // x + y = 2
    EXPECT_NEAR(p.dist(Vector2D(1.0, 1.0)), 0.0, kTol);
    EXPECT_NEAR(p.dist(Vector2D(0.0, 0.0)), std::sqrt(2.0), kTol);
    expectNear(l.intersection(p), {1.0, 1.0});

    const Line2D bis = Line2D::perpendicularBisector(Vector2D(0.0, 0.0), Vector2D(4.0, 0.0));
    EXPECT_NEAR(bis.dist(Vector2D(2.0, 7.0)), 0.0, kTol);
    EXPECT_NEAR(bis.dist(Vector2D(0.0, 0.0)), 2.0, kTol);
    EXPECT_FALSE(Line2D::perpendicularBisector(Vector2D(1, 1), Vector2D(1, 1)).isValid());
}

// ---------------------------------------------------------------- Segment2D

TEST(Segment2D, LengthProjectionNearest) {
    const Segment2D s(Vector2D(0.0, 0.0), Vector2D(4.0, 0.0));
    EXPECT_DOUBLE_EQ(s.length(), 4.0);
    expectNear(s.midPoint(), {2.0, 0.0});
    expectNear(s.projection(Vector2D(1.0, 3.0)), {1.0, 0.0});
    EXPECT_FALSE(s.projection(Vector2D(5.0, 1.0)).isValid());   // foot beyond the terminal
    expectNear(s.projection(Vector2D(4.0, -2.0)), {4.0, 0.0});  // foot exactly on the end
    expectNear(s.nearestPoint(Vector2D(5.0, 1.0)), {4.0, 0.0});
    expectNear(s.nearestPoint(Vector2D(-3.0, -3.0)), {0.0, 0.0});
    EXPECT_NEAR(s.dist(Vector2D(5.0, 1.0)), std::sqrt(2.0), kTol);
    EXPECT_NEAR(s.dist(Vector2D(2.0, -3.0)), 3.0, kTol);
    EXPECT_TRUE(s.onSegment(Vector2D(2.0, 0.0)));
    EXPECT_TRUE(s.onSegment(Vector2D(4.0, 0.0)));
    EXPECT_FALSE(s.onSegment(Vector2D(2.0, 1e-6)));
    EXPECT_FALSE(s.onSegment(Vector2D(4.1, 0.0)));
}

TEST(Segment2D, DegenerateSegmentActsLikeAPoint) {
    const Segment2D s(Vector2D(1.0, 1.0), Vector2D(1.0, 1.0));
    EXPECT_TRUE(s.isDegenerate());
    expectNear(s.nearestPoint(Vector2D(4.0, 5.0)), {1.0, 1.0});
    EXPECT_DOUBLE_EQ(s.dist(Vector2D(4.0, 5.0)), 5.0);
    EXPECT_FALSE(s.projection(Vector2D(4.0, 5.0)).isValid());
}

TEST(Segment2D, CrossingSegments) {
    const Segment2D a(Vector2D(0.0, 0.0), Vector2D(4.0, 4.0));
    const Segment2D b(Vector2D(0.0, 4.0), Vector2D(4.0, 0.0));
    EXPECT_TRUE(a.intersects(b));
    expectNear(a.intersection(b), {2.0, 2.0});
    expectNear(b.intersection(a), {2.0, 2.0});
}

TEST(Segment2D, TouchingAtAnEndCounts) {
    const Segment2D a(Vector2D(0.0, 0.0), Vector2D(4.0, 0.0));
    const Segment2D t(Vector2D(2.0, 0.0), Vector2D(2.0, 3.0));  // T junction
    EXPECT_TRUE(a.intersects(t));
    expectNear(a.intersection(t), {2.0, 0.0});
    const Segment2D corner(Vector2D(4.0, 0.0), Vector2D(4.0, -5.0));  // L corner
    EXPECT_TRUE(a.intersects(corner));
    expectNear(a.intersection(corner), {4.0, 0.0});
}

TEST(Segment2D, NonTouchingSegments) {
    const Segment2D a(Vector2D(0.0, 0.0), Vector2D(1.0, 0.0));
    // Their lines cross at (2, 0) but the segments do not reach it.
    const Segment2D b(Vector2D(2.0, -1.0), Vector2D(2.0, 1.0));
    EXPECT_FALSE(a.intersects(b));
    EXPECT_FALSE(a.intersection(b).isValid());
    const Segment2D par(Vector2D(0.0, 1.0), Vector2D(1.0, 1.0));
    EXPECT_FALSE(a.intersects(par));
    EXPECT_FALSE(a.intersection(par).isValid());
}

TEST(Segment2D, CollinearCases) {
    const Segment2D a(Vector2D(0.0, 0.0), Vector2D(4.0, 0.0));
    const Segment2D overlap(Vector2D(2.0, 0.0), Vector2D(6.0, 0.0));
    EXPECT_TRUE(a.intersects(overlap));
    EXPECT_FALSE(a.intersection(overlap).isValid());  // a stretch, not a point
    const Segment2D end_to_end(Vector2D(4.0, 0.0), Vector2D(7.0, 0.0));
    EXPECT_TRUE(a.intersects(end_to_end));
    expectNear(a.intersection(end_to_end), {4.0, 0.0});
    const Segment2D reversed(Vector2D(7.0, 0.0), Vector2D(4.0, 0.0));
    expectNear(a.intersection(reversed), {4.0, 0.0});
    const Segment2D apart(Vector2D(5.0, 0.0), Vector2D(6.0, 0.0));
    EXPECT_FALSE(a.intersects(apart));
    EXPECT_FALSE(a.intersection(apart).isValid());
    EXPECT_FALSE(a.intersection(a).isValid());
    const Segment2D point(Vector2D(1.0, 0.0), Vector2D(1.0, 0.0));
    EXPECT_TRUE(a.intersects(point));
    expectNear(a.intersection(point), {1.0, 0.0});
}

TEST(Segment2D, IntersectionWithLine) {
    const Segment2D s(Vector2D(0.0, 0.0), Vector2D(4.0, 4.0));
    expectNear(s.intersection(Line2D(Vector2D(0.0, 1.0), AngleDeg(0.0))), {1.0, 1.0});
    EXPECT_FALSE(s.intersection(Line2D(Vector2D(0.0, 5.0), AngleDeg(0.0))).isValid());
    expectNear(s.intersection(Line2D(Vector2D(0.0, 4.0), AngleDeg(0.0))), {4.0, 4.0});
    // Lying on the line: infinitely many points.
    EXPECT_FALSE(s.intersection(Line2D(Vector2D(-1.0, -1.0), AngleDeg(45.0))).isValid());
}

// ---------------------------------------------------------------- Ray2D

TEST(Ray2D, IntersectionWithLine) {
    const Ray2D r(Vector2D(0.0, 0.0), AngleDeg(45.0));
    expectNear(r.intersection(Line2D(Vector2D(2.0, 0.0), AngleDeg(90.0))), {2.0, 2.0}, 1e-12);
    // The line x = -2 is behind the ray.
    EXPECT_FALSE(r.intersection(Line2D(Vector2D(-2.0, 0.0), AngleDeg(90.0))).isValid());
    // Parallel.
    EXPECT_FALSE(r.intersection(Line2D(Vector2D(0.0, 1.0), AngleDeg(45.0))).isValid());
}

TEST(Ray2D, ThroughPointAndDirectionTests) {
    const Ray2D r(Vector2D(1.0, 1.0), Vector2D(1.0, 5.0));
    EXPECT_DOUBLE_EQ(r.dir().degree(), 90.0);
    EXPECT_TRUE(r.inRightDir(Vector2D(1.0, 10.0)));
    EXPECT_TRUE(r.inRightDir(Vector2D(1.1, 5.0)));  // ~1.4 deg off
    EXPECT_FALSE(r.inRightDir(Vector2D(10.0, 1.0)));
    EXPECT_FALSE(r.inRightDir(Vector2D(1.0, -3.0)));
    EXPECT_TRUE(r.inRightDir(Vector2D(2.0, 5.0), 15.0));  // atan(1/4) = 14.04 deg
    EXPECT_FALSE(r.inRightDir(Vector2D(2.0, 5.0), 14.0));
    EXPECT_TRUE(r.inRightDir(Vector2D(1.0, 1.0)));  // the origin itself
}

TEST(Ray2D, NearestPointAndDistance) {
    const Ray2D r(Vector2D(0.0, 0.0), AngleDeg(0.0));
    expectNear(r.nearestPoint(Vector2D(2.0, 3.0)), {2.0, 0.0});
    expectNear(r.nearestPoint(Vector2D(-2.0, 3.0)), {0.0, 0.0});
    EXPECT_NEAR(r.dist(Vector2D(-2.0, 3.0)), std::sqrt(13.0), kTol);
    EXPECT_NEAR(r.along(Vector2D(-2.0, 3.0)), -2.0, kTol);
}

TEST(Ray2D, IntersectionWithSegment) {
    const Ray2D r(Vector2D(0.0, 0.0), AngleDeg(0.0));
    expectNear(r.intersection(Segment2D(Vector2D(3.0, -1.0), Vector2D(3.0, 1.0))), {3.0, 0.0});
    expectNear(r.intersection(Segment2D(Vector2D(3.0, 0.0), Vector2D(3.0, 2.0))), {3.0, 0.0});
    EXPECT_FALSE(r.intersection(Segment2D(Vector2D(3.0, 1.0), Vector2D(3.0, 2.0))).isValid());
    EXPECT_FALSE(r.intersection(Segment2D(Vector2D(-3.0, -1.0), Vector2D(-3.0, 1.0))).isValid());
    // Collinear with the ray: no single point.
    EXPECT_FALSE(r.intersection(Segment2D(Vector2D(2.0, 0.0), Vector2D(5.0, 0.0))).isValid());
    // Point segment on the ray.
    expectNear(r.intersection(Segment2D(Vector2D(2.0, 0.0), Vector2D(2.0, 0.0))), {2.0, 0.0});
}

}  // namespace
}  // namespace ss2d
