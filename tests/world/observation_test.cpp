#include "world/observation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/self_localizer.h"

namespace ss2d {
namespace {

// The server's report of a true distance (visualsenderplayer.h, the default observation).
double serverReport(double d, double qstep) {
    auto quantize = [](double v, double q) { return std::rint(v / q) * q; };
    return quantize(std::exp(quantize(std::log(d + 1e-10), qstep)), 0.1);
}

TEST(SeenDistanceRange, HandWorkedBallAtTenMetres) {
    // ln 10 = 2.3026 -> 2.3 -> exp = 9.974 -> 10.0 ; the interval is exp(2.25)..exp(2.35).
    EXPECT_NEAR(serverReport(10.0, 0.1), 10.0, 1e-9);
    const Interval r = seenDistanceRange(10.0, 0.1);
    EXPECT_NEAR(r.lo, std::exp(2.25), 1e-9);
    EXPECT_NEAR(r.hi, std::exp(2.35), 1e-9);
}

TEST(SeenDistanceRange, EveryTrueDistanceLiesInTheRangeOfItsReport) {
    for (double qstep : {0.1, 0.01}) {
        for (double d = 0.2; d < 120.0; d *= 1.0137) {
            const double q = serverReport(d, qstep);
            const Interval r = seenDistanceRange(q, qstep);
            EXPECT_TRUE(r.lo - 1e-9 <= d && d <= r.hi + 1e-9)
                << "d=" << d << " q=" << q << " [" << r.lo << ", " << r.hi << "]";
            // Tight: no wider than one log step plus the 0.1 rounding on either side.
            EXPECT_LT(r.width(), d * (std::exp(qstep) - 1.0) + 0.25) << d;
        }
    }
}

TEST(SeenDirectionRange, HalfADegreeEitherSide) {
    const Interval r = seenDirectionRange(-12.0);
    EXPECT_DOUBLE_EQ(r.lo, -12.5);
    EXPECT_DOUBLE_EQ(r.hi, -11.5);
    EXPECT_NEAR(uniformStdDev(r), 1.0 / std::sqrt(12.0), 1e-12);
}

TEST(HeadFromLine, HandWorkedCasesOnEachSide) {
    // Facing +x from inside, the right line's normal (0 deg) is straight ahead: s = 0, sent as
    // s + 90 = 90.
    Interval h = headFromLine({'r', 90.0}, false);
    EXPECT_NEAR(h.mid(), 0.0, 1e-9);
    // Head 30: s = -30, sent as 60.
    h = headFromLine({'r', 60.0}, false);
    EXPECT_NEAR(h.mid(), 30.0, 1e-9);
    // Head -20: s = 20 > 0, sent as s - 90 = -70.
    h = headFromLine({'r', -70.0}, false);
    EXPECT_NEAR(h.mid(), -20.0, 1e-9);
    // Facing the top line (normal -90) square on: head -90, s = 0, sent as 90.
    h = headFromLine({'t', 90.0}, false);
    EXPECT_NEAR(h.mid(), -90.0, 1e-9);
    // From outside beyond the left line the normal points the other way.
    h = headFromLine({'l', 90.0}, true);
    EXPECT_NEAR(h.mid(), 0.0, 1e-9);
    EXPECT_NEAR(h.width(), 1.0, 1e-12);
}

}  // namespace
}  // namespace ss2d
