#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "world/ball_filter.h"
#include "world/intercept_table.h"

namespace ss2d {
namespace {

TEST(BallFilter, ConvergesOnARollingBallFromNoisySights) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> noise(-0.3, 0.3);
    BallFilter f;
    f.configure(0.94, 0.0);
    Vector2D pos(0.0, 0.0), vel(1.5, 0.5);
    const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * (0.6 * 0.6 / 12.0);
    for (int t = 0; t < 15; ++t) {
        if (t > 0) {
            f.predict();
            pos += vel;
            vel *= 0.94;
        }
        BallFilter::Observation obs;
        obs.pos = pos + Vector2D(noise(rng), noise(rng));
        obs.pos_cov = cov;
        f.update(obs);
    }
    EXPECT_LT(f.pos().dist(pos), 0.2);
    EXPECT_LT(f.vel().dist(vel), 0.06);
}

// A still ball at (10, 0), known to a centimetre, last seen `steps` cycles ago.
BallFilter stillBallSeen(int steps) {
    BallFilter f;
    f.configure(0.94, 0.05);
    f.reset({10.0, 0.0}, 0.01, {0.0, 0.0}, 1e-4);
    for (int i = 0; i < steps; ++i) f.predict();
    return f;
}

// A sight of the ball's position only (no velocity), to a tenth of a metre.
BallFilter::Observation positionOnly(const Vector2D& pos) {
    BallFilter::Observation obs;
    obs.pos = pos;
    obs.pos_cov = Eigen::Matrix2d::Identity() * 0.01;
    return obs;
}

TEST(BallFilter, AnUnforeseenKickRestartsTheFilterWithTheVelocityOfTheMove) {
    BallFilter f = stillBallSeen(1);
    // Kicked away by someone else, to (2.5, 1.0) per cycle right after the last sight: it is
    // at (12.5, 1.0) and, after the step's decay, moves at 0.94 of that.
    const auto obs = positionOnly({12.5, 1.0});
    EXPECT_FALSE(f.update(obs));
    EXPECT_LT(f.pos().dist(obs.pos), 1e-9);
    EXPECT_NEAR(f.vel().x, 2.5 * 0.94, 1e-9);
    EXPECT_NEAR(f.vel().y, 1.0 * 0.94, 1e-9);
    EXPECT_LT(f.velStdDev(), 0.2);
}

TEST(BallFilter, ARestartTwoStepsAfterTheLastSightSpreadsTheMoveOverBoth) {
    BallFilter f = stillBallSeen(2);  // no sight in between
    // Kicked to 2.0 per cycle after the sight: 2.0 + 1.88 further on, moving at 2.0 * 0.94^2.
    EXPECT_FALSE(f.update(positionOnly({10.0 + 2.0 + 2.0 * 0.94, 0.0})));
    EXPECT_NEAR(f.vel().x, 2.0 * 0.94 * 0.94, 1e-9);
    EXPECT_NEAR(f.vel().y, 0.0, 1e-9);
    // Unsure when it was kicked: less sure than after one step.
    EXPECT_GT(f.velStdDev(), 0.2);
}

// A default-type player at the origin, facing `body`, seen this cycle.
Interceptor atOrigin(const ServerParam& sp, const PlayerType& type, double body) {
    Interceptor who;
    who.pos = {0.0, 0.0};
    who.body = body;
    who.type = &type;
    who.control_radius = type.kickableArea(sp);
    return who;
}

TEST(InterceptTable, AStillBallStraightAheadTakesTheDashTable) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    Interceptor me = atOrigin(sp, type, 0.0);
    me.id = -1;
    InterceptTable t;
    t.compute(sp, {10.0, 0.0}, {0.0, 0.0}, {me});
    ASSERT_EQ(t.results().size(), 1u);
    // 10 m less the 1.085 m kickable area: the default type covers 8.915 m in this many dashes.
    EXPECT_EQ(t.results()[0].cycle, type.cyclesToCover(10.0 - 1.085, sp));
}

TEST(InterceptTable, AStalePlayerIsCreditedOneCycle) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    const Interceptor fresh = atOrigin(sp, type, 0.0);
    Interceptor stale = fresh;
    stale.id = 1;
    stale.pos_count = 6;
    InterceptTable t;
    t.compute(sp, {10.0, 0.0}, {0.0, 0.0}, {fresh, stale});
    ASSERT_EQ(t.results().size(), 2u);
    // Seen six cycles ago he may be a cycle nearer, no more.
    EXPECT_EQ(t.results()[1].cycle, t.results()[0].cycle - 1);
}

TEST(InterceptTable, FacingAwayCostsTurnsAndAnOncomingBallComesSooner) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    Interceptor me = atOrigin(sp, type, 180.0);
    InterceptTable t;
    t.compute(sp, {10.0, 0.0}, {0.0, 0.0}, {me});
    const int facing_away = t.results()[0].cycle;
    EXPECT_EQ(facing_away, type.cyclesToCover(10.0 - 1.085, sp) + 1);  // one 180 turn at rest

    me.body = 0.0;
    t.compute(sp, {10.0, 0.0}, {-1.0, 0.0}, {me});
    EXPECT_LT(t.results()[0].cycle, type.cyclesToCover(10.0 - 1.085, sp));
    // And a ball that leaves the field first is never reached.
    t.compute(sp, {50.0, 0.0}, {2.5, 0.0}, {me});
    EXPECT_EQ(t.results()[0].cycle, -1);
}

}  // namespace
}  // namespace ss2d
