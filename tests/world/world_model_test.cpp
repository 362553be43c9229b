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

}  // namespace
}  // namespace ss2d
