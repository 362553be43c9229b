#include "geom/vector2d.h"

#include <gtest/gtest.h>

#include <limits>

namespace ss2d {
namespace {

constexpr double kTol = 1e-12;

TEST(Vector2D, ConstexprArithmetic) {
    constexpr Vector2D a(1.0, 2.0);
    constexpr Vector2D b(3.0, -4.0);
    static_assert((a + b) == Vector2D(4.0, -2.0));
    static_assert((a - b) == Vector2D(-2.0, 6.0));
    static_assert((a * 2.0) == Vector2D(2.0, 4.0));
    static_assert((2.0 * a) == Vector2D(2.0, 4.0));
    static_assert((b / 2.0) == Vector2D(1.5, -2.0));
    static_assert(-a == Vector2D(-1.0, -2.0));
    static_assert(b.r2() == 25.0);
    static_assert(a.innerProduct(b) == -5.0);
    static_assert(a.outerProduct(b) == -10.0);
    static_assert(a.dist2(b) == 40.0);
    static_assert(a.isValid());
    static_assert(!Vector2D::invalid().isValid());
    Vector2D c = a;
    c += b;
    EXPECT_EQ(c, Vector2D(4.0, -2.0));
    c -= a;
    EXPECT_EQ(c, b);
    c *= -1.0;
    EXPECT_EQ(c, Vector2D(-3.0, 4.0));
    c /= 4.0;
    EXPECT_EQ(c, Vector2D(-0.75, 1.0));
}

TEST(Vector2D, LengthAndDirection) {
    const Vector2D v(3.0, 4.0);
    EXPECT_DOUBLE_EQ(v.r(), 5.0);
    EXPECT_DOUBLE_EQ(Vector2D(0.0, 2.0).th().degree(), 90.0);
    EXPECT_DOUBLE_EQ(Vector2D(-1.0, 0.0).th().degree(), -180.0);
    EXPECT_DOUBLE_EQ(Vector2D(-1.0, -1.0).th().degree(), -135.0);
    EXPECT_DOUBLE_EQ(Vector2D(0.0, 0.0).th().degree(), 0.0);
    EXPECT_DOUBLE_EQ(Vector2D(1.0, 1.0).dist(Vector2D(4.0, 5.0)), 5.0);
}

TEST(Vector2D, InvalidSentinel) {
    EXPECT_FALSE(Vector2D::invalid().isValid());
    EXPECT_FALSE(Vector2D(std::numeric_limits<double>::infinity(), 0.0).isValid());
    EXPECT_FALSE(Vector2D(0.0, std::numeric_limits<double>::quiet_NaN()).isValid());
    EXPECT_FALSE((Vector2D(1.0, 1.0) / 0.0).isValid());
    EXPECT_TRUE(Vector2D(-1e300, 1e300).isValid());
    // An invalid vector is never weakly equal to anything, itself included.
    EXPECT_FALSE(Vector2D::invalid().equalsWeakly(Vector2D::invalid()));
}

TEST(Vector2D, NormalizeAndSetLength) {
    Vector2D v(3.0, 4.0);
    v.normalize();
    EXPECT_NEAR(v.x, 0.6, kTol);
    EXPECT_NEAR(v.y, 0.8, kTol);
    const Vector2D w = Vector2D(0.0, -7.0).normalized();
    EXPECT_NEAR(w.x, 0.0, kTol);
    EXPECT_NEAR(w.y, -1.0, kTol);
    Vector2D s(3.0, 4.0);
    s.setLength(10.0);
    EXPECT_NEAR(s.x, 6.0, kTol);
    EXPECT_NEAR(s.y, 8.0, kTol);
    Vector2D zero;
    zero.normalize();  // documented: stays zero instead of becoming NaN
    EXPECT_EQ(zero, Vector2D(0.0, 0.0));
    zero.setLength(5.0);
    EXPECT_EQ(zero, Vector2D(0.0, 0.0));
}

TEST(Vector2D, RotateFollowsAngleConvention) {
    // +90 turns +x into +y (clockwise on the y-down monitor).
    const Vector2D r = Vector2D(1.0, 0.0).rotatedVector(90.0);
    EXPECT_NEAR(r.x, 0.0, kTol);
    EXPECT_NEAR(r.y, 1.0, kTol);
    Vector2D v(2.0, 0.0);
    v.rotate(-135.0);
    EXPECT_NEAR(v.x, -std::sqrt(2.0), kTol);
    EXPECT_NEAR(v.y, -std::sqrt(2.0), kTol);
    // Rotation keeps length and adds to th().
    const Vector2D u = Vector2D(3.0, 4.0).rotatedVector(170.0);
    EXPECT_NEAR(u.r(), 5.0, kTol);
    EXPECT_NEAR((u.th() - Vector2D(3.0, 4.0).th()).degree(), 170.0, 1e-9);
}

TEST(Vector2D, Polar) {
    const Vector2D p = Vector2D::polar2vector(2.0, 30.0);
    EXPECT_NEAR(p.x, std::sqrt(3.0), kTol);
    EXPECT_NEAR(p.y, 1.0, kTol);
    const Vector2D q = Vector2D::polar2vector(5.0, -180.0);
    EXPECT_NEAR(q.x, -5.0, kTol);
    EXPECT_NEAR(q.y, 0.0, kTol);
    EXPECT_NEAR(Vector2D::polar2vector(4.0, -60.0).th().degree(), -60.0, 1e-12);
}

TEST(Vector2D, EqualsWeakly) {
    EXPECT_TRUE(Vector2D(1.0, 1.0).equalsWeakly(Vector2D(1.0 + 5e-7, 1.0 - 5e-7)));
    EXPECT_FALSE(Vector2D(1.0, 1.0).equalsWeakly(Vector2D(1.0 + 2e-6, 1.0)));
    EXPECT_TRUE(Vector2D(1.0, 1.0).equalsWeakly(Vector2D(1.05, 0.95), 0.1));
    EXPECT_FALSE(Vector2D(1.0, 1.0).equalsWeakly(Vector2D(1.0, 1.2), 0.1));
}

}  // namespace
}  // namespace ss2d
