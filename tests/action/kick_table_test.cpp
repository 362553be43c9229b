// The kick table against the kick model: grid, hand-worked kicks, fewest kicks, sequences
// that really reach the requested velocity when played through the physics, opponents.
#include "action/kick_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/kick_model.h"
#include "physics/player_model.h"

namespace ss2d {
namespace {

const ServerParam kSp{};
const PlayerType kType = PlayerType::makeDefault(kSp);

// Plays a request through the physics: each cycle the table is asked again (like the skill),
// its first kick is applied with the kick model, self drifts. Returns the kicks used and the
// moved velocity after the last one.
struct Played {
    int kicks = 0;
    Vector2D final_vel;
    bool stalled = false;
    std::vector<Vector2D> ball_positions;  // after each kick
};

Played play(const KickTable& table, KickRequest q) {
    const KickModel& km = table.model();
    const PlayerModel pm(kSp, kType);
    Played out;
    for (int cycle = 0; cycle < 4; ++cycle) {
        const auto seq = table.search(q);
        if (!seq) {
            out.stalled = true;
            return out;
        }
        const double rate = km.kickRate(q.self_pos, q.body, q.ball_pos);
        const Vector2D a = km.accel(seq->first.power, seq->first.dir, q.body, rate);
        const Vector2D u = km.kickedVelocity(q.ball_vel, a);
        ++out.kicks;
        q.ball_pos += u;
        q.ball_vel = u * km.ball().decay();
        out.ball_positions.push_back(q.ball_pos);
        PlayerState s;
        s.pos = q.self_pos;
        s.vel = q.self_vel;
        s.body = q.body;
        s = pm.idle(s);
        q.self_pos = s.pos;
        q.self_vel = s.vel;
        if (seq->kicks == 1) {
            out.final_vel = u;
            return out;
        }
    }
    out.stalled = true;
    return out;
}

KickRequest request(Vector2D ball_rel, Vector2D ball_vel, double dir, double speed) {
    KickRequest q;
    q.self_pos = Vector2D(0.0, 0.0);
    q.body = AngleDeg(0.0);
    q.ball_pos = ball_rel;
    q.ball_vel = ball_vel;
    q.dir = AngleDeg(dir);
    q.speed = speed;
    return q;
}

TEST(KickTable, GridLiesBetweenTheBodyAndTheKickableAreaWithTheModelsRates) {
    const KickTable table(kSp, kType);
    // Rings 0.485 .. 0.935 by 0.1 (0.485 0.585 0.685 0.785 0.885 0.935), 36 directions.
    EXPECT_EQ(table.states().size(), 6u * 36u);
    for (const KickGridState& s : table.states()) {
        EXPECT_GE(s.dist, 0.485 - 1e-9);
        EXPECT_LE(s.dist, 0.935 + 1e-9);
        EXPECT_NEAR(s.rel.r(), s.dist, 1e-9);
        const double dir = std::fabs(s.rel.th().degree());
        // kick_power_rate * (1 - 0.25 dir/180 - 0.25 (dist - 0.385) / 0.7)
        EXPECT_NEAR(s.rate, 0.027 * (1.0 - 0.25 * dir / 180.0 - 0.25 * (s.dist - 0.385) / 0.7),
                    1e-12);
    }
}

TEST(KickTable, OneKickWhenTheModelAllowsItWithTheHandWorkedPower) {
    const KickTable table(kSp, kType);
    // Ball at rest 0.6 m straight ahead: rate 0.027 (1 - 0.25 * 0.215 / 0.7) = 0.0249268.
    const auto seq = table.search(request({0.6, 0.0}, {0.0, 0.0}, 0.0, 1.5));
    ASSERT_TRUE(seq);
    EXPECT_EQ(seq->kicks, 1);
    EXPECT_TRUE(seq->reached);
    EXPECT_NEAR(seq->first.power, 1.5 / (0.027 * (1.0 - 0.25 * 0.215 / 0.7)), 1e-6);
    EXPECT_NEAR(seq->first.dir, 0.0, 1e-9);
}

TEST(KickTable, FullSpeedNeedsMoreThanOneKickAndThePlayedSequenceGetsIt) {
    const KickTable table(kSp, kType);
    // Ball at rest in front: one kick gives at most 100 * 0.0249 = 2.49 < 3.0. Two kicks would
    // need the first to carry it >= (3 - 2.604) / 0.94 = 0.42 m further forward, beyond the
    // keep-away ring (0.935 m): three kicks. From behind the body two kicks do it.
    const KickRequest front = request({0.6, 0.0}, {0.0, 0.0}, 0.0, 3.0);
    EXPECT_FALSE(table.oneKickReaches(front.self_pos, front.body, front.ball_pos, front.ball_vel,
                                      {3.0, 0.0}));
    const KickRequest back = request({-0.6, 0.0}, {0.0, 0.0}, 0.0, 3.0);
    for (const auto& [q, kicks] : {std::make_pair(front, 3), std::make_pair(back, 2)}) {
        const auto seq = table.search(q);
        ASSERT_TRUE(seq);
        EXPECT_TRUE(seq->reached);
        EXPECT_EQ(seq->kicks, kicks);
        const Played p = play(table, q);
        ASSERT_FALSE(p.stalled);
        EXPECT_EQ(p.kicks, seq->kicks);
        EXPECT_NEAR(p.final_vel.x, 3.0, 1e-6);
        EXPECT_NEAR(p.final_vel.y, 0.0, 1e-6);
    }
}

TEST(KickTable, KickingBackwardAtSpeedGoesAroundTheBody) {
    const KickTable table(kSp, kType);
    // Ball in front, wanted fast behind: it has to be moved round first.
    const KickRequest q = request({0.7, 0.0}, {0.0, 0.0}, 180.0, 2.5);
    const auto seq = table.search(q);
    ASSERT_TRUE(seq);
    EXPECT_TRUE(seq->reached);
    EXPECT_GE(seq->kicks, 2);
    const Played p = play(table, q);
    ASSERT_FALSE(p.stalled);
    EXPECT_EQ(p.kicks, seq->kicks);
    EXPECT_NEAR(p.final_vel.x, -2.5, 1e-6);
    EXPECT_NEAR(p.final_vel.y, 0.0, 1e-6);
    // No intermediate position hits the player (player_size + ball_size).
    for (std::size_t i = 0; i + 1 < p.ball_positions.size(); ++i) {
        EXPECT_GT(p.ball_positions[i].r(), 0.385);
    }
}

// Random situations: the fewest kicks, checked against the model (one kick exactly when the
// inverse kick model has a solution) and against a dense reference grid for two kicks.
TEST(KickTable, FewestKicksOnRandomSituations) {
    const KickTable table(kSp, kType);
    KickTable::Config dense_cfg;
    dense_cfg.ring_step = 0.025;
    dense_cfg.angle_steps = 180;
    const KickTable dense(kSp, kType, dense_cfg);
    std::mt19937 rng(20240519);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int n = 0, one = 0, two = 0, three = 0, unreached = 0, dense_fewer = 0;
    int played_ok = 0, played = 0;
    for (int i = 0; i < 400; ++i) {
        const double r = 0.40 + 0.65 * u01(rng);
        const Vector2D ball = Vector2D::polar2vector(r, AngleDeg(360.0 * u01(rng)));
        const Vector2D vel = Vector2D::polar2vector(0.5 * u01(rng), AngleDeg(360.0 * u01(rng)));
        KickRequest q = request(ball, vel, 360.0 * u01(rng) - 180.0, 0.5 + 2.5 * u01(rng));
        q.self_vel = Vector2D::polar2vector(0.3 * u01(rng), AngleDeg(360.0 * u01(rng)));
        const auto seq = table.search(q);
        ASSERT_TRUE(seq) << i;
        ++n;
        const Vector2D target = Vector2D::polar2vector(q.speed, q.dir);
        const bool one_ok =
            table.oneKickReaches(q.self_pos, q.body, q.ball_pos, q.ball_vel, target);
        EXPECT_EQ(seq->kicks == 1 && seq->reached, one_ok) << i;
        if (!seq->reached) {
            ++unreached;
            continue;
        }
        (seq->kicks == 1 ? one : seq->kicks == 2 ? two : three)++;
        KickRequest q2 = q;
        q2.max_kicks = 2;
        const auto ref = dense.search(q2);
        ASSERT_TRUE(ref);
        if (ref->reached && ref->kicks < seq->kicks) ++dense_fewer;
        const Played p = play(table, q);
        ++played;
        if (!p.stalled && p.kicks == seq->kicks && (p.final_vel - target).r() < 1e-6) ++played_ok;
    }
    std::printf(
        "kick table: %d cases, 1 kick %d, 2 kicks %d, 3 kicks %d, not reachable %d, "
        "dense grid fewer kicks %d, played sequences exact %d/%d\n",
        n, one, two, three, unreached, dense_fewer, played_ok, played);
    EXPECT_EQ(played_ok, played) << "the physics must confirm every planned sequence";
    // The coarse grid may need a kick more than a dense one now and then, rarely.
    EXPECT_LE(dense_fewer, played / 20);
    EXPECT_GT(one, 0);
    EXPECT_GT(two, 0);
}

// What the table reaches from a ball at rest in front of a player at rest: in every
// direction, full speed in at most three kicks.
TEST(KickTable, ReachesFullSpeedInEveryDirection) {
    const KickTable table(kSp, kType);
    int by_kicks[4] = {0, 0, 0, 0};
    for (int d = -180; d < 180; d += 15) {
        const KickRequest q = request({0.6, 0.0}, {0.0, 0.0}, d, 3.0);
        const auto seq = table.search(q);
        ASSERT_TRUE(seq);
        EXPECT_TRUE(seq->reached) << "dir " << d << " speed " << seq->speed;
        if (seq->reached) ++by_kicks[seq->kicks];
    }
    std::printf("full speed from rest: 2 kicks %d, 3 kicks %d of 24 directions\n", by_kicks[2],
                by_kicks[3]);
    EXPECT_EQ(by_kicks[1], 0);
}

TEST(KickTable, IntermediatePositionsStayOutOfAnOpponentsReach) {
    const KickTable table(kSp, kType);
    KickRequest q = request({0.6, 0.0}, {0.0, 0.0}, 0.0, 3.0);
    const auto free = table.search(q);
    ASSERT_TRUE(free && free->kicks >= 2);
    // An opponent right where the free sequence puts the ball.
    Threat t;
    t.pos = free->via.front() + (free->via.front() - q.self_pos).normalized() * 0.5;
    t.radius = 1.085;
    q.threats = {t};
    const auto seq = table.search(q);
    ASSERT_TRUE(seq);
    for (const Vector2D& v : seq->via) EXPECT_GT(v.dist(t.pos), t.radius);
    EXPECT_GT(seq->safety, 0.0);
}

TEST(KickTable, BadInputGivesNoSequence) {
    const KickTable table(kSp, kType);
    EXPECT_FALSE(table.search(request({2.0, 0.0}, {0.0, 0.0}, 0.0, 1.0)));  // not kickable
    EXPECT_FALSE(table.search(request({0.6, 0.0}, Vector2D::invalid(), 0.0, 1.0)));
}

}  // namespace
}  // namespace ss2d
