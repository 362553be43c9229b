#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "formation_test_util.h"

namespace ss2d {
namespace {

using formation_test::parse;
using formation_test::roles433;

FormationSample sampleAt(const Vector2D& ball, const std::function<Vector2D(int)>& player) {
    FormationSample s;
    s.ball = ball;
    for (int u = 1; u <= kFormationPlayers; ++u) s.players[u - 1] = player(u);
    return s;
}

Formation make(std::vector<FormationSample> samples, bool symmetric = false) {
    std::string err;
    auto f = Formation::create("t", "", roles433(), symmetric, std::move(samples), &err);
    // gtest reports the exception as a failure of the calling test.
    if (!f) throw std::runtime_error("Formation::create failed: " + err);
    return std::move(*f);
}

TEST(FormationInterpolation, HandWorkedTriangle) {
    // Player 5 sits at (-10, 0), (-5, 10), (0, -20) for balls (0, 0), (10, 0), (0, 10).
    // Ball (2, 3) has weights 0.5, 0.2, 0.3, so player 5 goes to
    // 0.5 (-10, 0) + 0.2 (-5, 10) + 0.3 (0, -20) = (-6, -4).
    const std::array<Vector2D, 3> p5 = {Vector2D(-10, 0), Vector2D(-5, 10), Vector2D(0, -20)};
    const std::array<Vector2D, 3> balls = {Vector2D(0, 0), Vector2D(10, 0), Vector2D(0, 10)};
    std::vector<FormationSample> s;
    for (int i = 0; i < 3; ++i)
        s.push_back(sampleAt(balls[i], [&](int u) { return u == 5 ? p5[i] : Vector2D(u, i); }));
    const Formation f = make(s);
    const Vector2D got = f.position(5, {2, 3});
    EXPECT_NEAR(got.x, -6.0, 1e-12);
    EXPECT_NEAR(got.y, -4.0, 1e-12);
    // Player 3 is at (3, 0), (3, 1), (3, 2): y = weight of ball 1 + 2 * weight of ball 2.
    EXPECT_NEAR(f.position(3, {2, 3}).y, 0.2 + 2 * 0.3, 1e-12);
    // Outside the hull below the edge ball0-ball1: projected to (5, 0), halfway.
    const Vector2D out = f.position(5, {5, -8});
    EXPECT_NEAR(out.x, -7.5, 1e-12);
    EXPECT_NEAR(out.y, 5.0, 1e-12);
}

TEST(FormationInterpolation, ReproducesSamplesExactly) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(-52.5, 52.5);
    std::uniform_real_distribution<double> uy(-34.0, 34.0);
    std::vector<FormationSample> s;
    for (int i = 0; i < 80; ++i)
        s.push_back(sampleAt({ux(rng), uy(rng)}, [&](int) { return Vector2D(ux(rng), uy(rng)); }));
    const Formation f = make(s);
    for (const auto& smp : f.samples()) {
        const auto all = f.positions(smp.ball);
        for (int u = 1; u <= kFormationPlayers; ++u) {
            EXPECT_EQ(f.position(u, smp.ball), smp.players[u - 1]);
            EXPECT_EQ(all[u - 1], smp.players[u - 1]);
        }
    }
}

TEST(FormationInterpolation, AffineSamplesGiveTheAffineMap) {
    // If every sample puts player u at A * ball + c_u, the piecewise-linear blend is that
    // same affine map everywhere inside the hull, whatever the triangulation.
    auto affine = [](int u, const Vector2D& b) {
        return Vector2D(0.3 * b.x - 0.1 * b.y - 30 + 5 * u, 0.2 * b.x + 0.5 * b.y + u - 6);
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-50, 50);
    std::uniform_real_distribution<double> uy(-30, 30);
    std::vector<FormationSample> s;
    for (int i = 0; i < 40; ++i) {
        const Vector2D b(ux(rng), uy(rng));
        s.push_back(sampleAt(b, [&](int u) { return affine(u, b); }));
    }
    const Formation f = make(s);
    int inside = 0;
    for (int q = 0; q < 2000; ++q) {
        const Vector2D b(ux(rng), uy(rng));
        if (f.triangulation().findTriangle(b) < 0) continue;
        ++inside;
        for (int u = 1; u <= kFormationPlayers; ++u) {
            const Vector2D want = affine(u, b);
            const Vector2D got = f.position(u, b);
            ASSERT_NEAR(got.x, want.x, 1e-9);
            ASSERT_NEAR(got.y, want.y, 1e-9);
        }
    }
    EXPECT_GT(inside, 1000);
}

TEST(FormationInterpolation, SymmetricMirrorsWithPartners) {
    // Axis sample: partners share x and have opposite y; central players sit on y = 0.
    std::vector<FormationSample> s;
    s.push_back(sampleAt({0, 0}, [](int u) {
        const int m = roles433().mirror[u - 1];
        const int lead = std::min(u, m);
        const Vector2D a(-45 + 8 * lead, u == m ? 0.0 : -(5.0 + lead));
        return u == lead ? a : Vector2D(a.x, -a.y);
    }));
    s.push_back(sampleAt({20, -10}, [](int u) { return Vector2D(-40 + 8 * u, -20 + 3 * u); }));
    s.push_back(sampleAt({-20, -10}, [](int u) { return Vector2D(-45 + 8 * u, -25 + 3 * u); }));
    const Formation f = make(s, true);
    EXPECT_EQ(f.storedSampleCount(), 3u);
    ASSERT_EQ(f.samples().size(), 5u);
    EXPECT_TRUE(f.samples()[3].mirrored);
    // Ball (20, 10) is the mirror of sample 2: player 4 takes player 5's spot, reflected.
    EXPECT_EQ(f.position(4, {20, 10}), Vector2D(-40 + 40, -(-20 + 15)));
    EXPECT_EQ(f.position(5, {20, 10}), Vector2D(-40 + 32, -(-20 + 12)));
    EXPECT_EQ(f.position(11, {20, 10}), Vector2D(-40 + 88, -(-20 + 33)));
    // Everywhere: position(u, mirrored ball) == mirror of position(partner, ball).
    for (double x = -30; x <= 30; x += 7.5) {
        for (double y = -15; y <= 15; y += 2.5) {
            for (int u = 1; u <= kFormationPlayers; ++u) {
                const Vector2D a = f.position(u, {x, y});
                const Vector2D b = f.position(f.mirrorOf(u), {x, -y});
                EXPECT_NEAR(a.x, b.x, 1e-9);
                EXPECT_NEAR(a.y, -b.y, 1e-9);
            }
        }
    }
}

TEST(FormationInterpolation, BadArguments) {
    const Formation f = make({sampleAt({0, 0}, [](int u) { return Vector2D(u, 0); })});
    EXPECT_FALSE(f.position(0, {0, 0}).isValid());
    EXPECT_FALSE(f.position(12, {0, 0}).isValid());
    EXPECT_FALSE(f.position(3, Vector2D::invalid()).isValid());
    EXPECT_FALSE(f.positions(Vector2D::invalid())[0].isValid());
    EXPECT_EQ(f.role(0), "");
    EXPECT_EQ(f.role(12), "");
    EXPECT_EQ(f.mirrorOf(12), 0);
    EXPECT_EQ(f.position(3, {40, 30}), Vector2D(3, 0));
}

TEST(FormationCreate, ValidatesLikeTheReader) {
    std::string err;
    auto bad_roles = roles433();
    bad_roles.mirror[3] = 4;  // 4 mirrors to itself but 5 still mirrors to 4
    EXPECT_FALSE(Formation::create("t", "", bad_roles, false,
                                   {sampleAt({0, 0}, [](int u) { return Vector2D(u, 0); })}, &err));
    EXPECT_NE(err.find("player 5 mirrors to 4 but 4 mirrors to 4"), std::string::npos) << err;
    EXPECT_FALSE(Formation::create("t", "two\nlines", roles433(), false,
                                   {sampleAt({0, 0}, [](int u) { return Vector2D(u, 0); })}, &err));
    EXPECT_FALSE(Formation::create("t", "", roles433(), false, {}, &err));
    EXPECT_EQ(err, "no samples");
    EXPECT_FALSE(Formation::create("t", "", roles433(), false,
                                   {sampleAt({0, 0}, [](int u) { return Vector2D(u, 60); })},
                                   &err));
    EXPECT_EQ(err, "sample 1: player 1 (1, 60) is outside the field (|x| <= 54.5, |y| <= 36)");
}

TEST(FormationWriter, RoundTripIsExact) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(-54.5, 54.5);
    std::uniform_real_distribution<double> uy(-36.0, 0.0);
    for (const bool symmetric : {false, true}) {
        std::vector<FormationSample> s;
        for (int i = 0; i < 30; ++i) {
            // Full-precision doubles, a negative zero and tiny values included.
            Vector2D b(ux(rng), uy(rng));
            if (i == 0) b = Vector2D(-0.0, -1e-7);
            s.push_back(sampleAt(b, [&](int) { return Vector2D(ux(rng), uy(rng)); }));
        }
        std::string err;
        const auto f = Formation::create("round-trip", "random doubles; written then read",
                                         roles433(), symmetric, s, &err);
        ASSERT_TRUE(f) << err;
        std::ostringstream out;
        ASSERT_TRUE(f->write(out));
        const auto g = parse(out.str(), &err);
        ASSERT_TRUE(g) << err << "\n" << out.str();
        EXPECT_EQ(g->name(), "round-trip");
        EXPECT_EQ(g->description(), "random doubles; written then read");
        EXPECT_EQ(g->symmetric(), symmetric);
        ASSERT_EQ(g->samples().size(), f->samples().size());
        for (std::size_t i = 0; i < f->samples().size(); ++i) {
            const auto& a = f->samples()[i];
            const auto& b = g->samples()[i];
            EXPECT_EQ(a.ball, b.ball);
            EXPECT_EQ(std::signbit(a.ball.x), std::signbit(b.ball.x));
            for (int u = 0; u < kFormationPlayers; ++u) EXPECT_EQ(a.players[u], b.players[u]);
        }
        std::ostringstream again;
        g->write(again);
        EXPECT_EQ(again.str(), out.str());
    }
}

TEST(FormationWriter, CanonicalLayout) {
    std::string err;
    const auto f = Formation::create(
        "tiny", "", roles433(), false,
        {sampleAt({0, 0}, [](int u) { return Vector2D(-50 + 9 * u, u == 1 ? 0 : 0.25); })}, &err);
    ASSERT_TRUE(f) << err;
    std::ostringstream out;
    f->write(out);
    const std::string s = out.str();
    EXPECT_NE(s.find("\nss2d-formation 1\nname tiny\nsymmetric no\nrole  1 G   1\nrole  2 CB  3\n"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("\nsamples 1\n\nsample 1\nball        0        0\n   1      -41        0\n"
                     "   2      -32     0.25\n"),
              std::string::npos)
        << s;
}

}  // namespace
}  // namespace ss2d
