#include "world/world_model.h"

#include <gtest/gtest.h>

#include "../common/world_feed.h"
#include "protocol/parser.h"

namespace ss2d {
namespace {

using test::feed;
using test::senseBody;

TEST(WorldModel, GameStateAndOurFrameFromTheMessages) {
    WorldModel w;
    w.configure("Ours", false, false);
    feed(w, "(init r 5 before_kick_off)");
    EXPECT_EQ(w.self().side, Side::Right);
    EXPECT_EQ(w.self().unum, 5);
    EXPECT_EQ(w.game().mode, PlayMode::BeforeKickOff);
    // The right team's frame is the server's turned round.
    EXPECT_DOUBLE_EQ(w.toTeamFrame({10.0, -3.0}).x, -10.0);
    EXPECT_DOUBLE_EQ(w.toTeamFrameDir(30.0), -150.0);
    feed(w, "(hear 0 referee kick_off_l)");
    EXPECT_EQ(w.game().mode, PlayMode::KickOffLeft);
    // After a goal the server says only "goal_r_1": that is its after-goal mode, in which the
    // players move to their kick-off places, and it carries the score.
    feed(w, "(hear 0 referee play_on)");
    feed(w, "(hear 120 referee goal_r_1)");
    EXPECT_EQ(w.game().mode, PlayMode::GoalRight);
    EXPECT_EQ(w.game().our_score, 1);
}

TEST(WorldModel, ATeammatesTypeAnnouncedBeforeWeSawHimIsHisWhenWeDo) {
    // The server announces each of our players' types once (at connect, or the coach's
    // change), usually before we have a track of him; a track found later must still get it.
    WorldModel w;
    w.configure("Ours", false, false);
    feed(w, "(init l 5 before_kick_off)");
    feed(w, "(change_player_type 7 3)");
    feed(w, "(change_player_type 9)");  // an opponent's: no type
    feed(w, senseBody(1));
    feed(w, "(see 1 ((p \"Ours\" 7) 10 0) ((p \"Theirs\" 9) 12 20))");
    int mates = 0;
    for (const PlayerObject* p : w.teammates()) {
        ++mates;
        EXPECT_EQ(p->unum, 7);
        EXPECT_EQ(p->type, 3);
    }
    EXPECT_EQ(mates, 1);
    for (const PlayerObject* p : w.opponents()) EXPECT_EQ(p->type, -1);
}

TEST(WorldModel, ASeeBeforeItsSenseBodyStepsTheWorldOnlyOnce) {
    WorldModel w;
    w.configure("Ours", false, false);
    feed(w, "(init l 5 before_kick_off)");
    feed(w, "(hear 0 referee play_on)");
    feed(w, senseBody(1));
    feed(w, "(see 1 ((b) 10 0))");
    ASSERT_TRUE(w.ball().known());
    EXPECT_EQ(w.ball().seen_count, 0);
    // Cycle 2's see arrives before cycle 2's sense_body.
    feed(w, "(see 2 ((l r) 30 -10))");
    EXPECT_EQ(w.ball().seen_count, 1);
    feed(w, senseBody(2));
    EXPECT_EQ(w.ball().seen_count, 1) << "the sense_body must not step the world again";
    feed(w, senseBody(3));
    EXPECT_EQ(w.ball().seen_count, 2);
}

TEST(WorldModel, TheNeckFollowsOurTurnNeckCommandsBetterThanTheTruncatedReport) {
    WorldModel w;
    w.configure("Ours", false, false);
    feed(w, "(init l 5 before_kick_off)");
    feed(w, senseBody(1));
    w.onCommandsSent({TurnNeckCommand{23.75}});
    // The server reports int(23.75) = 23 and increments the turn_neck counter.
    std::string sb = senseBody(2);
    sb.replace(sb.find("(head_angle 0)"), 14, "(head_angle 23)");
    sb.replace(sb.find("(turn_neck 0)"), 13, "(turn_neck 1)");
    feed(w, sb);
    EXPECT_DOUBLE_EQ(w.self().neck, 23.75);
}

TEST(WorldModel, RemembersWhenEachDirectionWasLastInView) {
    WorldModel w;
    w.configure("Ours", false, false);
    feed(w, "(init l 5 before_kick_off)");
    feed(w, senseBody(1));
    EXPECT_GE(w.dirCount(0.0), 100) << "nothing looked at yet";
    // Normal view, body and neck at 0: the cone spans -60..60.
    feed(w, "(see 1 ((b) 10 0))");
    EXPECT_EQ(w.dirCount(0.0), 0);
    EXPECT_EQ(w.dirCount(-57.0), 0);
    EXPECT_GE(w.dirCount(70.0), 100);
    EXPECT_GE(w.dirCount(180.0), 100);
    feed(w, senseBody(2));
    feed(w, senseBody(3));
    EXPECT_EQ(w.dirCount(30.0), 2);
}

// A fullstate with self at the centre facing +x, an opponent at `opp` and a teammate at `mate`
// facing `mate_body`.
std::string fullstate(int t, Vector2D opp, Vector2D mate, double mate_body) {
    auto num = [](double v) { return std::to_string(v); };
    return "(fullstate " + std::to_string(t) +
           " (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) (arm (movable 0) "
           "(expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0) ((p l 5 0) 0 0 0 0 0 0 "
           "(stamina 8000 1 1 130600)) ((p l 7 0) " +
           num(mate.x) + " " + num(mate.y) + " 0 0 " + num(mate_body) +
           " 0 (stamina 8000 1 1 130600)) ((p r 9 0) " + num(opp.x) + " " + num(opp.y) +
           " 0.3 0 0 0 (stamina 8000 1 1 130600)))";
}

// Our 5 on the left, taking `use` from the fullstates, at cycle 1.
void startWithFullstate(WorldModel& w, FullstateUse use) {
    w.configure("Ours", false, true);
    w.setFullstateUse(use);
    feed(w, "(init l 5 before_kick_off)");
    feed(w, senseBody(1));
}

TEST(WorldModel, FullstateSeenKeepsPlayersAsOfTheirLastCycleInView) {
    WorldModel w;
    startWithFullstate(w, FullstateUse::Seen);
    // The opponent straight behind us: out of a normal view, never seen, so unknown.
    feed(w, fullstate(1, {-20.0, 0.0}, {0.0, 20.0}, 0.0));
    EXPECT_TRUE(w.opponents().empty());
    // In front: exact.
    feed(w, fullstate(2, {20.0, 0.0}, {0.0, 20.0}, 0.0));
    ASSERT_EQ(w.opponents().size(), 1u);
    EXPECT_EQ(w.opponents()[0]->pos_count, 0);
    EXPECT_DOUBLE_EQ(w.opponents()[0]->pos.x, 20.0);
    // Gone behind us: where he was, carried on by his last step, a cycle old.
    feed(w, fullstate(3, {-20.0, 5.0}, {0.0, 20.0}, 0.0));
    ASSERT_EQ(w.opponents().size(), 1u);
    EXPECT_EQ(w.opponents()[0]->pos_count, 1);
    EXPECT_NEAR(w.opponents()[0]->pos.x, 20.0 + 0.3 / 0.4, 1e-9);
    // Shared: also when a teammate has him in view. The teammate at (0, 20) facing +y (90)
    // looks away from him at (-20, 5); facing -y (-90) he sees him 53 degrees to his left.
    WorldModel s;
    startWithFullstate(s, FullstateUse::Shared);
    feed(s, fullstate(1, {-20.0, 5.0}, {0.0, 20.0}, 90.0));
    EXPECT_TRUE(s.opponents().empty());
    feed(s, fullstate(2, {-20.0, 5.0}, {0.0, 20.0}, -90.0));
    ASSERT_EQ(s.opponents().size(), 1u);
    EXPECT_DOUBLE_EQ(s.opponents()[0]->pos.y, 5.0);
}

TEST(WorldModel, FullstateBallTakesOnlyTheBall) {
    WorldModel w;
    startWithFullstate(w, FullstateUse::Ball);
    // We see the ball 10 m ahead and the opponent nowhere; the truth has the ball at the
    // centre (we stand at the origin too, so 0 m) and the opponent behind us.
    feed(w, "(see 1 ((b) 10 0))");
    feed(w, fullstate(1, {-20.0, 0.0}, {0.0, 20.0}, 0.0));
    EXPECT_NEAR(w.ball().pos.dist(Vector2D(0.0, 0.0)), 0.0, 1e-3);
    EXPECT_EQ(w.ball().pos_count, 0);
    EXPECT_TRUE(w.opponents().empty()) << "players stay what our senses say";
}

TEST(WorldModel, FullstateOpponentsTakesOnlyThemExact) {
    // Our 7 seen 10 m ahead; the truth has him at (0, 20) and their 9 at (20, 0).
    WorldModel w;
    startWithFullstate(w, FullstateUse::Opponents);
    feed(w, "(see 1 ((p \"Ours\" 7) 10 0))");
    feed(w, fullstate(1, {20.0, 0.0}, {0.0, 20.0}, 0.0));
    ASSERT_EQ(w.opponents().size(), 1u);
    EXPECT_DOUBLE_EQ(w.opponents()[0]->pos.x, 20.0);
    ASSERT_EQ(w.teammates().size(), 1u);
    EXPECT_NEAR(w.teammates()[0]->pos.x, 10.0, 1.0) << "our 7 stays where we saw him";
    // And the other way round.
    WorldModel t;
    startWithFullstate(t, FullstateUse::Teammates);
    feed(t, "(see 1 ((p \"Theirs\" 9) 10 0))");
    feed(t, fullstate(1, {20.0, 0.0}, {0.0, 20.0}, 0.0));
    ASSERT_EQ(t.teammates().size(), 1u);
    EXPECT_DOUBLE_EQ(t.teammates()[0]->pos.y, 20.0);
    ASSERT_EQ(t.opponents().size(), 1u);
    EXPECT_NEAR(t.opponents()[0]->pos.x, 10.0, 1.0) << "their 9 stays where we saw him";
}

TEST(WorldModel, FullstateUseNames) {
    EXPECT_EQ(parseFullstateUse("shared"), FullstateUse::Shared);
    EXPECT_EQ(parseFullstateUse("shared-ball"), FullstateUse::SharedAtBall);
    EXPECT_EQ(parseFullstateUse("seen"), FullstateUse::Seen);
    EXPECT_EQ(parseFullstateUse("ball"), FullstateUse::Ball);
    EXPECT_EQ(parseFullstateUse("opponents"), FullstateUse::Opponents);
    EXPECT_EQ(parseFullstateUse("teammates"), FullstateUse::Teammates);
    EXPECT_FALSE(parseFullstateUse("shared_ball"));
}

TEST(WorldModel, FullstateSharedAtBallSharesOnlyNearTheBall) {
    // The teammate faces the opponent behind us (as above); we see the ball 10 m away: too
    // far to be ours to play, so only our own sight counts.
    WorldModel w;
    startWithFullstate(w, FullstateUse::SharedAtBall);
    feed(w, "(see 1 ((b) 10 0))");
    feed(w, fullstate(1, {-20.0, 5.0}, {0.0, 20.0}, -90.0));
    EXPECT_TRUE(w.opponents().empty());
    // At the ball: the team's sight.
    feed(w, "(see 1 ((b) 1.5 0))");
    feed(w, fullstate(1, {-20.0, 5.0}, {0.0, 20.0}, -90.0));
    ASSERT_EQ(w.opponents().size(), 1u);
    EXPECT_DOUBLE_EQ(w.opponents()[0]->pos.x, -20.0);
}

}  // namespace
}  // namespace ss2d
