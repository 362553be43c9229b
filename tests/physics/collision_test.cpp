// Collisions between movable objects and with goal posts.
#include "physics/collision.h"

#include <gtest/gtest.h>

#include <vector>

namespace ss2d {
namespace {

TEST(Collision, SeparateTwoPlayers) {
    // Players of radius 0.3 at 0 and 0.4: midpoint 0.2, each pushed 0.3 + EPS out.
    const SeparatedPair p = separate({0.0, 0.0}, 0.3, {0.4, 0.0}, 0.3);
    EXPECT_NEAR(p.a.x, -0.1, 1e-9);
    EXPECT_NEAR(p.b.x, 0.5, 1e-9);
    EXPECT_FALSE(overlaps(p.a, 0.3, p.b, 0.3));
    // Coincident: along tie_dir for a, opposite for b.
    const SeparatedPair q = separate({1.0, 1.0}, 0.3, {1.0, 1.0}, 0.3, AngleDeg(90.0));
    EXPECT_NEAR(q.a.y, 1.3, 1e-9);
    EXPECT_NEAR(q.b.y, 0.7, 1e-9);
}

TEST(Collision, BallAndPlayerInPlayOn) {
    // ball 0.085 at 0, player 0.3 at 0.2: overlap (0.2 < 0.385). Both move from
    // the midpoint 0.1 by 0.1925: ball -0.0925, player 0.2925; vel *= -0.1.
    std::vector<CollisionObject> o = {{{0.0, 0.0}, {1.0, 0.0}, 0.085},
                                      {{0.2, 0.0}, {0.1, 0.0}, 0.3},
                                      {{5.0, 0.0}, {0.2, 0.0}, 0.3}};
    ASSERT_TRUE(resolveCollisions(o.data(), o.size(), true, true));
    EXPECT_NEAR(o[0].pos.x, -0.0925, 1e-9);
    EXPECT_NEAR(o[1].pos.x, 0.2925, 1e-9);
    EXPECT_NEAR(o[0].vel.x, -0.1, 1e-12);
    EXPECT_NEAR(o[1].vel.x, -0.01, 1e-12);
    EXPECT_FALSE(o[2].collided);
    EXPECT_DOUBLE_EQ(o[2].vel.x, 0.2);
}

TEST(Collision, BallAndPlayerOutsidePlayOn) {
    std::vector<CollisionObject> o = {{{0.0, 0.0}, {1.0, 0.0}, 0.085},
                                      {{0.2, 0.0}, {0.1, 0.0}, 0.3}};
    ASSERT_TRUE(resolveCollisions(o.data(), o.size(), true, false));
    EXPECT_DOUBLE_EQ(o[0].pos.x, 0.0);  // the ball stays
    EXPECT_NEAR(o[1].pos.x, 0.385, 1e-9);
    EXPECT_NEAR(o[0].vel.x, -0.1, 1e-12);
}

TEST(Collision, ChainIsLimitedToTenPasses) {
    // Three players (radius 0.3) at 0, 0.5, 1.0: the middle one sits in two
    // overlaps and averages back to 0.5 every pass, the outer gap d becomes
    // d/2 + 0.3: 0.55, 0.575, ... = 0.6 - 0.1/2^k. After the server's ten passes
    // the gaps are 0.6 - 0.1/1024 = 0.59990234: still (barely) overlapping.
    std::vector<CollisionObject> o = {{{0.0, 0.0}, {0.1, 0.0}, 0.3},
                                      {{0.5, 0.0}, {0.0, 0.0}, 0.3},
                                      {{1.0, 0.0}, {-0.2, 0.0}, 0.3}};
    ASSERT_TRUE(resolveCollisions(o.data(), o.size(), false, true));
    const double gap = 0.6 - 0.1 / 1024.0;
    EXPECT_NEAR(o[1].pos.x, 0.5, 1e-8);
    EXPECT_NEAR(o[1].pos.x - o[0].pos.x, gap, 1e-8);
    EXPECT_NEAR(o[2].pos.x - o[1].pos.x, gap, 1e-8);
    EXPECT_TRUE(overlaps(o[0].pos, 0.3, o[1].pos, 0.3));
    EXPECT_NEAR(o[0].vel.x, -0.01, 1e-12);
    EXPECT_NEAR(o[2].vel.x, 0.02, 1e-12);
    std::vector<CollisionObject> many(kMaxCollisionObjects + 1);
    EXPECT_FALSE(resolveCollisions(many.data(), many.size(), false, true));
    EXPECT_FALSE(resolveCollisions(nullptr, 3, false, true));
}

TEST(Collision, GoalPosts) {
    const ServerParam sp;
    const auto posts = goalPostCenters(sp);
    // x = 52.5 - 0.06, y = 14.02/2 + 0.06
    EXPECT_NEAR(posts[3].x, 52.44, 1e-12);
    EXPECT_NEAR(posts[3].y, 7.07, 1e-12);
    // Straight at the post: contact at 52.44 - 0.145 = 52.295 after 0.855 of the
    // 2.0 step; the remaining 1.145 goes back: 52.295 - 1.145 = 51.15.
    Vector2D pos(51.44, 7.07);
    Vector2D u(2.0, 0.0);
    EXPECT_TRUE(moveWithPosts(pos, u, 0.085, sp));
    EXPECT_NEAR(pos.x, 51.15, 1e-6);
    EXPECT_NEAR(pos.y, 7.07, 1e-6);
    EXPECT_NEAR(u.x, -2.0, 1e-9);
    // Passing well inside the goal: no contact.
    pos = {51.0, 0.0};
    u = {2.0, 0.3};
    EXPECT_FALSE(moveWithPosts(pos, u, 0.085, sp));
    EXPECT_NEAR(pos.x, 53.0, 1e-12);
    EXPECT_NEAR(pos.y, 0.3, 1e-12);
    // Starting inside the post radius: pushed out to 52.295, velocity mirrored.
    pos = {52.34, 7.07};
    u = {1.0, 0.0};
    EXPECT_TRUE(moveWithPosts(pos, u, 0.085, sp));
    EXPECT_NEAR(pos.x, 52.295 - 1.0, 1e-6);
    EXPECT_NEAR(u.x, -1.0, 1e-9);
}

TEST(Collision, BallStepWithPosts) {
    const ServerParam sp;
    const BallModel ball(sp);
    // Same shot as above through the ball model: bounced, then decayed.
    const BallState r = stepWithPosts(ball, {{51.44, 7.07}, {2.0, 0.0}}, Vector2D(), sp);
    EXPECT_NEAR(r.pos.x, 51.15, 1e-6);
    EXPECT_NEAR(r.vel.x, -2.0 * 0.94, 1e-9);
    // Far from the posts it is the plain step.
    const BallState free = stepWithPosts(ball, {{0.0, 0.0}, {1.0, 0.5}}, {0.5, 0.0}, sp);
    const BallState plain = ball.step({{0.0, 0.0}, {1.0, 0.5}}, {0.5, 0.0});
    EXPECT_EQ(free.pos, plain.pos);
    EXPECT_EQ(free.vel, plain.vel);
}

TEST(Collision, BallInPitch) {
    const ServerParam sp;
    EXPECT_TRUE(ballInPitch({52.5 + 0.085, 34.0}, sp));
    EXPECT_FALSE(ballInPitch({52.6, 0.0}, sp));
    EXPECT_FALSE(ballInPitch({0.0, -34.1}, sp));
}

}  // namespace
}  // namespace ss2d
