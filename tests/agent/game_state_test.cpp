#include "world/game_state.h"

#include <gtest/gtest.h>

#include "protocol/command_buffer.h"

namespace ss2d {
namespace {

TEST(GameState, TheSameCycleAgainCountsStoppedTime) {
    GameState g;
    g.advanceClock(10);
    EXPECT_EQ(g.time, (GameTime{10, 0}));
    g.advanceClock(10);
    g.advanceClock(10);
    EXPECT_EQ(g.time, (GameTime{10, 2}));
    g.advanceClock(11);
    EXPECT_EQ(g.time, (GameTime{11, 0}));
}

TEST(GameState, GoalsSetTheScorerTotalFromOurSide) {
    GameState g;
    g.side = Side::Right;
    g.applyReferee(RefereeEvent::Goal, std::nullopt, Side::Right, 2);
    g.applyReferee(RefereeEvent::Goal, std::nullopt, Side::Left, 1);
    EXPECT_EQ(g.our_score, 2);
    EXPECT_EQ(g.their_score, 1);
    EXPECT_FALSE(g.game_over);
}

TEST(GameState, PlayModesAndTheEndOfTheGame) {
    GameState g;
    g.applyReferee(RefereeEvent::PlayMode, PlayMode::PlayOn, Side::Neutral, std::nullopt);
    EXPECT_EQ(g.mode, PlayMode::PlayOn);
    EXPECT_FALSE(g.game_over);
    g.applyReferee(RefereeEvent::PlayMode, PlayMode::TimeOver, Side::Neutral, std::nullopt);
    EXPECT_TRUE(g.game_over);
}

TEST(GameState, PlayerTypesReplaceTheDefaultSlot) {
    GameState g;
    PlayerTypeMessage m;
    m.id = 3;
    m.values = {{"id", "3"}, {"player_speed_max", "1.1"}, {"player_decay", "0.45"}};
    g.applyPlayerType(m);
    ASSERT_NE(g.player_types.get(3), nullptr);
    EXPECT_DOUBLE_EQ(g.player_types.get(3)->player_decay, 0.45);
    EXPECT_TRUE(g.player_types.received(3));
    EXPECT_FALSE(g.player_types.received(2));
}

TEST(GameState, ThePenaltyFieldSideIsRememberedFromTheReferee) {
    GameState g;
    g.side = Side::Right;
    EXPECT_EQ(g.penalty_field_side, Side::Neutral);
    g.applyReferee(RefereeEvent::PenaltyOnfield, std::nullopt, Side::Left, std::nullopt);
    EXPECT_EQ(g.penalty_field_side, Side::Left);
    g.applyReferee(RefereeEvent::PlayMode, PlayMode::PenaltySetupRight, Side::Neutral,
                   std::nullopt);
    EXPECT_TRUE(isPenaltyShootoutMode(g.mode));
    EXPECT_FALSE(isPenaltyShootoutMode(PlayMode::PlayOn));
    EXPECT_FALSE(
        isPenaltyShootoutMode(PlayMode::PenaltyKickLeft));  // a foul's kick, not the shoot-out
    EXPECT_EQ(g.penalty_field_side, Side::Left);
}

TEST(CommandBuffer, OneBodyCommandAndAFixedOrder) {
    CommandBuffer c;
    EXPECT_TRUE(c.empty());
    c.setSay("(say \"x\")");
    c.setNeck("(turn_neck 10)");
    c.setBody("(dash 100)");
    c.setBody("(turn 30)");  // replaces the dash: one body command per cycle
    c.setView("(change_view narrow)");
    EXPECT_EQ(c.compose(), "(turn 30)(turn_neck 10)(change_view narrow)(say \"x\")");
}

}  // namespace
}  // namespace ss2d
