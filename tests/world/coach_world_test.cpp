#include "world/coach_world.h"

#include <gtest/gtest.h>

#include "protocol/parser.h"

namespace ss2d {
namespace {

void feed(CoachWorld& w, const std::string& text) {
    auto parsed = parseCoachMessage(text);
    ASSERT_TRUE(parsed.ok()) << parsed.error.reason << ": " << text;
    w.handle(*parsed.value);
}

TEST(CoachWorld, ExactPositionsInOurFrameFromTheRightSide) {
    CoachWorld w;
    w.game().team_name = "Ours";
    feed(w, "(init r ok)");
    feed(w,
         "(see_global 12 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 10 -5 1 0.5) "
         "((p \"Ours\" 1 goalie) 50 1 0 0 180 0) ((p \"Theirs\" 9) -20 3 0.3 0 0 0))");
    ASSERT_TRUE(w.ballPos());
    // The right team attacks toward -x: our frame turns the field round.
    EXPECT_DOUBLE_EQ(w.ballPos()->x, -10.0);
    EXPECT_DOUBLE_EQ(w.ballPos()->y, 5.0);
    EXPECT_DOUBLE_EQ(w.ballVel().x, -1.0);
    EXPECT_TRUE(w.teammate(1).goalie);
    EXPECT_DOUBLE_EQ(w.teammate(1).pos.x, -50.0);
    EXPECT_DOUBLE_EQ(w.teammate(1).body, 0.0);
    EXPECT_DOUBLE_EQ(w.opponent(9).pos.x, 20.0);
    EXPECT_EQ(w.opponentName(), "Theirs");
    EXPECT_EQ(w.game().time.cycle, 12);
}

TEST(CoachWorld, OurTypesFromTheServerTheirsFromHowTheyRun) {
    CoachWorld w;
    w.game().team_name = "Ours";
    feed(w, "(init l ok)");
    // Type 3 tops out slower than type 0 (after-decay speed realSpeedMax * decay: 0.368 vs 0.4).
    feed(w,
         "(player_type (id 3) (player_speed_max 1.05) (player_decay 0.45) (dash_power_rate 0.0045) "
         "(effort_max 1))");
    feed(w, "(change_player_type 4 3)");
    EXPECT_EQ(w.teammate(4).type, 3);
    feed(w, "(change_player_type 7)");
    EXPECT_FALSE(w.opponent(7).type_known);

    const PlayerType* t3 = w.game().player_types.get(3);
    const double top3 = t3->realSpeedMax(w.game().server_param) * t3->player_decay;
    const std::string speed = std::to_string(top3 - 0.005);
    feed(w, "(see_global 20 ((b) 0 0 0 0) ((p \"Theirs\" 7) 0 0 " + speed + " 0 0 0))");
    EXPECT_TRUE(w.opponent(7).type_known);
    EXPECT_EQ(w.opponent(7).type, 3);
}

}  // namespace
}  // namespace ss2d
