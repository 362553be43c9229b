#include "geom/rect2d.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

constexpr double kTol = 1e-12;

void expectNear(const Vector2D& got, const Vector2D& want, double tol = kTol) {
    EXPECT_TRUE(got.isValid()) << got;
    EXPECT_NEAR(got.x, want.x, tol) << got;
    EXPECT_NEAR(got.y, want.y, tol) << got;
}

TEST(Rect2D, PitchConvention) {
    // The rcssserver pitch: 105 x 68, centred on the origin, y growing downwards.
    const Rect2D pitch(Vector2D(-52.5, -34.0), 105.0, 68.0);
    const Rect2D same = Rect2D::fromCenter(Vector2D(0.0, 0.0), 105.0, 68.0);
    ASSERT_TRUE(pitch.isValid());
    EXPECT_DOUBLE_EQ(same.left(), -52.5);
    EXPECT_DOUBLE_EQ(same.top(), -34.0);
    EXPECT_DOUBLE_EQ(pitch.right(), 52.5);
    EXPECT_DOUBLE_EQ(pitch.bottom(), 34.0);
    EXPECT_EQ(pitch.bottomRight(), Vector2D(52.5, 34.0));
    EXPECT_EQ(pitch.center(), Vector2D(0.0, 0.0));
    EXPECT_DOUBLE_EQ(pitch.area(), 7140.0);
}

TEST(Rect2D, FromCornersInAnyOrder) {
    const Rect2D r = Rect2D::fromCorners(Vector2D(3.0, 4.0), Vector2D(1.0, -2.0));
    EXPECT_EQ(r.topLeft(), Vector2D(1.0, -2.0));
    EXPECT_DOUBLE_EQ(r.width(), 2.0);
    EXPECT_DOUBLE_EQ(r.height(), 6.0);
}

TEST(Rect2D, ContainsAndNearestPoint) {
    const Rect2D pitch = Rect2D::fromCenter(Vector2D(0.0, 0.0), 105.0, 68.0);
    EXPECT_TRUE(pitch.contains(Vector2D(52.5, 34.0)));  // corner counts
    EXPECT_TRUE(pitch.contains(Vector2D(0.0, -34.0)));
    EXPECT_FALSE(pitch.contains(Vector2D(52.6, 0.0)));
    EXPECT_FALSE(pitch.contains(Vector2D(0.0, 34.01)));
    EXPECT_TRUE(pitch.contains(Vector2D(52.6, 0.0), 0.2));
    EXPECT_EQ(pitch.nearestPoint(Vector2D(60.0, -40.0)), Vector2D(52.5, -34.0));
    EXPECT_EQ(pitch.nearestPoint(Vector2D(-60.0, 10.0)), Vector2D(-52.5, 10.0));
    EXPECT_EQ(pitch.nearestPoint(Vector2D(1.0, 2.0)), Vector2D(1.0, 2.0));
}

TEST(Rect2D, InvalidSizeIsReported) {
    const Rect2D bad(Vector2D(0.0, 0.0), -1.0, 2.0);
    EXPECT_FALSE(bad.isValid());
    EXPECT_FALSE(bad.contains(Vector2D(0.0, 0.0)));
    EXPECT_FALSE(bad.nearestPoint(Vector2D(0.0, 0.0)).isValid());
    EXPECT_EQ(bad.intersection(Segment2D(Vector2D(-5, 0), Vector2D(5, 0))).count, 0);
    // A zero-size rectangle is a valid point.
    EXPECT_TRUE(Rect2D(Vector2D(1.0, 1.0), 0.0, 0.0).contains(Vector2D(1.0, 1.0)));
}

const Rect2D kBox(Vector2D(0.0, 0.0), 10.0, 10.0);

TEST(Rect2D, SegmentIntersection) {
    const Intersections through = kBox.intersection(Segment2D({-5.0, 5.0}, {15.0, 5.0}));
    ASSERT_EQ(through.count, 2);
    expectNear(through.p1, {0.0, 5.0});
    expectNear(through.p2, {10.0, 5.0});

    const Intersections out = kBox.intersection(Segment2D({5.0, 5.0}, {15.0, 5.0}));
    ASSERT_EQ(out.count, 1);
    expectNear(out.p1, {10.0, 5.0});

    EXPECT_EQ(kBox.intersection(Segment2D({2.0, 2.0}, {3.0, 3.0})).count, 0);      // inside
    EXPECT_EQ(kBox.intersection(Segment2D({-5.0, -5.0}, {-1.0, 20.0})).count, 0);  // outside

    const Intersections diag = kBox.intersection(Segment2D({11.0, 11.0}, {-1.0, -1.0}));
    ASSERT_EQ(diag.count, 2);
    expectNear(diag.p1, {10.0, 10.0});  // nearest to the segment's origin first
    expectNear(diag.p2, {0.0, 0.0});

    const Intersections edge = kBox.intersection(Segment2D({-2.0, 0.0}, {12.0, 0.0}));
    ASSERT_EQ(edge.count, 2);  // along the top edge: both ends of the shared stretch
    expectNear(edge.p1, {0.0, 0.0});
    expectNear(edge.p2, {10.0, 0.0});

    const Intersections corner = kBox.intersection(Segment2D({-1.0, 1.0}, {1.0, -1.0}));
    ASSERT_EQ(corner.count, 1);  // grazes the corner only
    expectNear(corner.p1, {0.0, 0.0});

    const Intersections stop = kBox.intersection(Segment2D({-5.0, 5.0}, {0.0, 5.0}));
    ASSERT_EQ(stop.count, 1);
    expectNear(stop.p1, {0.0, 5.0});
}

TEST(Rect2D, RayIntersection) {
    const Intersections from_inside = kBox.intersection(Ray2D({5.0, 5.0}, AngleDeg(0.0)));
    ASSERT_EQ(from_inside.count, 1);
    expectNear(from_inside.p1, {10.0, 5.0});

    const Intersections from_outside = kBox.intersection(Ray2D({-5.0, 5.0}, AngleDeg(0.0)));
    ASSERT_EQ(from_outside.count, 2);
    expectNear(from_outside.p1, {0.0, 5.0});
    expectNear(from_outside.p2, {10.0, 5.0});

    EXPECT_EQ(kBox.intersection(Ray2D({-5.0, 5.0}, AngleDeg(180.0))).count, 0);

    const Intersections corner = kBox.intersection(Ray2D({5.0, 5.0}, AngleDeg(45.0)));
    ASSERT_EQ(corner.count, 1);
    expectNear(corner.p1, {10.0, 10.0}, 1e-9);

    // Along the left edge, upwards (-90 deg): cos(-90 deg) is ~6e-17, not 0.
    const Intersections along = kBox.intersection(Ray2D({0.0, 5.0}, AngleDeg(-90.0)));
    ASSERT_EQ(along.count, 2);
    expectNear(along.p1, {0.0, 5.0});
    expectNear(along.p2, {0.0, 0.0});
    // Same with rounding noise on the origin: 1e-12 / 6e-17 must not throw the ray out.
    const Intersections noisy = kBox.intersection(Ray2D({-1e-12, 5.0}, AngleDeg(-90.0)));
    ASSERT_EQ(noisy.count, 2);
    expectNear(noisy.p2, {0.0, 0.0});
}

}  // namespace
}  // namespace ss2d
