#include "world/self_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "geom/angle_deg.h"
#include "protocol/markers.h"

namespace ss2d {
namespace {

double quantize(double v, double q) {
    return std::rint(v / q) * q;
}

// What rcssserver would send to a player at `pos` with head direction `head`, for every
// landmark within a 120 degree view: quantised distances (step 0.01) and rounded directions,
// and the first visible line.
struct Scene {
    std::vector<LandmarkSighting> landmarks;
    std::optional<LineSighting> line;
};

Scene see(const Vector2D& pos, double head) {
    Scene s;
    for (const Marker& m : markers()) {
        const Vector2D rel = Vector2D(m.x, m.y) - pos;
        const double dir = AngleDeg::normalize(rel.th().degree() - head);
        if (std::fabs(dir) > 60.0) continue;
        const double q = quantize(std::exp(quantize(std::log(rel.r() + 1e-10), 0.01)), 0.1);
        s.landmarks.push_back({{m.x, m.y}, seenDistanceRange(q, 0.01), std::rint(dir)});
    }
    const struct {
        char which;
        double normal;
    } lines[] = {{'l', 180.0}, {'r', 0.0}, {'t', -90.0}, {'b', 90.0}};
    for (const auto& l : lines) {
        const double sa = AngleDeg::normalize(l.normal - head);
        if (std::fabs(sa) >= 90.0) continue;
        s.line = LineSighting{l.which, std::rint(sa > 0 ? sa - 90.0 : sa + 90.0)};
        break;
    }
    return s;
}

TEST(SelfLocalizer, FindsThePoseFromOneSee) {
    const Vector2D truth(10.0, -5.0);
    const double body = 30.0, neck = 0.0;
    const Scene s = see(truth, body + neck);
    ASSERT_GE(s.landmarks.size(), 5u);
    ASSERT_TRUE(s.line);
    SelfLocalizer loc;
    ASSERT_TRUE(loc.update(s.landmarks, s.line, neck));
    EXPECT_LT(loc.position().dist(truth), 0.2);
    EXPECT_LT(std::fabs(AngleDeg::normalize(loc.bodyDir() - body)), 0.6);
}

TEST(SelfLocalizer, HistoryNarrowsTheEstimateAsThePlayerMoves) {
    SelfLocalizer loc;
    Vector2D truth(-20.0, 12.0);
    const double body = -60.0, neck = 20.0;
    double worst_late = 0.0;
    for (int cycle = 0; cycle < 12; ++cycle) {
        const Vector2D step(0.3, -0.1);
        if (cycle > 0) {
            truth += step;
            loc.predict(step, 0.01, 0.0, 0.0);
        }
        const Scene s = see(truth, body + neck);
        ASSERT_TRUE(loc.update(s.landmarks, s.line, neck)) << cycle;
        if (cycle >= 6) worst_late = std::max(worst_late, loc.position().dist(truth));
    }
    EXPECT_LT(worst_late, 0.12);
    EXPECT_LT(loc.positionSpread(), 0.3);
}

TEST(SelfLocalizer, ContradictorySightsAreRejected) {
    SelfLocalizer loc;
    Scene s = see({0.0, 0.0}, 0.0);
    ASSERT_GE(s.landmarks.size(), 3u);
    // One landmark claims to be 20 m nearer than it is: no pose fits them all.
    s.landmarks[1].dist = {s.landmarks[1].dist.lo - 20.0, s.landmarks[1].dist.hi - 20.0};
    EXPECT_FALSE(loc.update(s.landmarks, s.line, 0.0));
    EXPECT_FALSE(loc.valid());
}

}  // namespace
}  // namespace ss2d
