// Player-side messages, using exact shapes captured from rcssserver 19.0.0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "protocol/markers.h"
#include "protocol/parser.h"

using namespace ss2d;

namespace {

template <class T>
T parseAs(const std::string& text) {
    const auto r = parsePlayerMessage(text);
    EXPECT_TRUE(r.ok()) << r.error.reason << " at " << r.error.offset << " in " << text;
    if (!r.ok()) return T{};
    const T* m = std::get_if<T>(&*r.value);
    EXPECT_NE(m, nullptr) << "wrong message type for " << text;
    return m ? *m : T{};
}

}  // namespace

TEST(ParsePlayer, Init) {
    const auto m = parseAs<InitMessage>("(init l 2 before_kick_off)");
    EXPECT_EQ(m.side, Side::Left);
    EXPECT_EQ(m.unum, 2);
    EXPECT_EQ(m.play_mode, "before_kick_off");
    ASSERT_TRUE(m.mode.has_value());
    EXPECT_EQ(*m.mode, PlayMode::BeforeKickOff);

    const auto r = parseAs<InitMessage>(std::string("(init r 11 play_on)\0", 20));
    EXPECT_EQ(r.side, Side::Right);
    EXPECT_EQ(r.unum, 11);
    EXPECT_EQ(r.mode, PlayMode::PlayOn);
}

TEST(ParsePlayer, Reconnect) {
    const auto m = parseAs<ReconnectMessage>("(reconnect r kick_in_l)");
    EXPECT_EQ(m.side, Side::Right);
    EXPECT_EQ(m.mode, PlayMode::KickInLeft);
}

TEST(ParsePlayer, SenseBodyV19) {
    const auto m = parseAs<SenseBodyMessage>(
        "(sense_body 26 (view_mode high normal) (stamina 8000 0.972999 130450) (speed 0 10) "
        "(head_angle 0) (kick 0) (dash 2) (turn 0) (say 1) (turn_neck 0) (catch 0) (move 1) "
        "(change_view 0) (change_focus 1) (arm (movable 0) (expires 0) (target 0 0) (count 1)) "
        "(focus (target none) (count 2)) (tackle (expires 0) (count 0)) (collision none) "
        "(foul (charged 0) (card none)) (focus_point 5 10))");
    EXPECT_EQ(m.time, 26);
    EXPECT_EQ(m.view_quality, ViewQuality::High);
    EXPECT_EQ(m.view_width, ViewWidth::Normal);
    EXPECT_DOUBLE_EQ(m.stamina, 8000.0);
    EXPECT_DOUBLE_EQ(m.effort, 0.972999);
    ASSERT_TRUE(m.capacity.has_value());
    EXPECT_DOUBLE_EQ(*m.capacity, 130450.0);
    EXPECT_DOUBLE_EQ(m.speed_amount, 0.0);
    EXPECT_DOUBLE_EQ(m.speed_dir, 10.0);
    EXPECT_EQ(m.dash_count, 2);
    EXPECT_EQ(m.say_count, 1);
    EXPECT_EQ(m.move_count, 1);
    ASSERT_TRUE(m.change_focus_count.has_value());
    EXPECT_EQ(*m.change_focus_count, 1);
    EXPECT_EQ(m.arm.count, 1);
    EXPECT_EQ(m.focus_side, Side::Neutral);
    EXPECT_EQ(m.focus_count, 2);
    EXPECT_FALSE(m.collision_ball || m.collision_player || m.collision_post);
    EXPECT_EQ(m.card, Card::None);
    ASSERT_TRUE(m.focus_dist.has_value());
    EXPECT_DOUBLE_EQ(*m.focus_dist, 5.0);
    EXPECT_DOUBLE_EQ(*m.focus_dir, 10.0);
}

TEST(ParsePlayer, SenseBodyBusyFields) {
    // Hand-built from the serializer shapes: focus target, arm, tackle, collisions, card.
    const auto m = parseAs<SenseBodyMessage>(
        "(sense_body 120 (view_mode low wide) (stamina 4500.5 0.8 99000) (speed 0.51 -33) "
        "(head_angle -90) (kick 3) (dash 40) (turn 12) (say 2) (turn_neck 7) (catch 1) (move 1) "
        "(change_view 4) (change_focus 0) (arm (movable 3) (expires 17) (target 12.5 -45) "
        "(count 2)) (focus (target r 7) (count 5)) (tackle (expires 9) (count 1)) "
        "(collision (ball) (post)) (foul (charged 4) (card yellow)) (focus_point 0 0))");
    EXPECT_EQ(m.time, 120);
    EXPECT_EQ(m.view_quality, ViewQuality::Low);
    EXPECT_EQ(m.view_width, ViewWidth::Wide);
    EXPECT_DOUBLE_EQ(m.speed_dir, -33.0);
    EXPECT_DOUBLE_EQ(m.head_angle, -90.0);
    EXPECT_EQ(m.kick_count, 3);
    EXPECT_EQ(m.turn_count, 12);
    EXPECT_EQ(m.turn_neck_count, 7);
    EXPECT_EQ(m.catch_count, 1);
    EXPECT_EQ(m.change_view_count, 4);
    EXPECT_EQ(m.arm.movable, 3);
    EXPECT_EQ(m.arm.expires, 17);
    EXPECT_DOUBLE_EQ(m.arm.target_dist, 12.5);
    EXPECT_DOUBLE_EQ(m.arm.target_dir, -45.0);
    EXPECT_EQ(m.focus_side, Side::Right);
    EXPECT_EQ(m.focus_unum, 7);
    EXPECT_EQ(m.tackle_expires, 9);
    EXPECT_EQ(m.tackle_count, 1);
    EXPECT_TRUE(m.collision_ball);
    EXPECT_FALSE(m.collision_player);
    EXPECT_TRUE(m.collision_post);
    EXPECT_EQ(m.foul_charged, 4);
    EXPECT_EQ(m.card, Card::Yellow);
}

TEST(ParsePlayer, SenseBodySkipsUnknownFutureFields) {
    const auto m = parseAs<SenseBodyMessage>(
        "(sense_body 3 (view_mode high narrow) (stamina 8000 1 130600) (speed 0 0) "
        "(head_angle 0) (new_thing 1 (nested 2) \"x y\") (kick 0) (arm (movable 0) (laser 5) "
        "(count 0)) (collision (player) (wall)) (foul (charged 0) (card red) (extra)))");
    EXPECT_EQ(m.view_width, ViewWidth::Narrow);
    EXPECT_TRUE(m.collision_player);
    EXPECT_EQ(m.card, Card::Red);
    EXPECT_FALSE(m.change_focus_count.has_value());
    EXPECT_FALSE(m.focus_dist.has_value());
}

TEST(ParsePlayer, SeeFlagsLinesBallPlayers) {
    const auto m = parseAs<SeeMessage>(
        "(see 23 ((f c) 47 -32) ((f p l b) 20.3 29 0 0) ((g r) 99.5 -30) ((b) 2.7 17 0 0) "
        "((p \"Alpha\") 49.4 -33) ((l b) 65.4 -28))");
    EXPECT_EQ(m.time, 23);
    ASSERT_EQ(m.flags.size(), 3u);
    EXPECT_EQ(m.flags[0].name, "f c");
    EXPECT_DOUBLE_EQ(m.flags[0].dist, 47.0);
    EXPECT_DOUBLE_EQ(m.flags[0].dir, -32.0);
    EXPECT_FALSE(m.flags[0].dist_change.has_value());
    ASSERT_GE(m.flags[0].id, 0);
    EXPECT_EQ(markers()[m.flags[0].id].x, 0.0);
    EXPECT_EQ(m.flags[1].name, "f p l b");
    ASSERT_GE(m.flags[1].id, 0);
    EXPECT_DOUBLE_EQ(markers()[m.flags[1].id].x, -36.0);
    EXPECT_DOUBLE_EQ(markers()[m.flags[1].id].y, 20.16);
    ASSERT_TRUE(m.flags[1].dist_change.has_value());
    EXPECT_DOUBLE_EQ(*m.flags[1].dist_change, 0.0);
    EXPECT_TRUE(m.flags[2].is_goal);
    EXPECT_EQ(m.flags[2].name, "g r");
    EXPECT_DOUBLE_EQ(markers()[m.flags[2].id].x, 52.5);
    ASSERT_TRUE(m.ball.has_value());
    EXPECT_FALSE(m.ball->behind);
    EXPECT_DOUBLE_EQ(m.ball->dist, 2.7);
    EXPECT_DOUBLE_EQ(m.ball->dir, 17.0);
    ASSERT_TRUE(m.ball->dir_change.has_value());
    ASSERT_EQ(m.players.size(), 1u);
    ASSERT_TRUE(m.players[0].team.has_value());
    EXPECT_EQ(*m.players[0].team, "Alpha");
    EXPECT_FALSE(m.players[0].unum.has_value());
    EXPECT_DOUBLE_EQ(m.players[0].dist, 49.4);
    ASSERT_EQ(m.lines.size(), 1u);
    EXPECT_EQ(m.lines[0].which, 'b');
    EXPECT_DOUBLE_EQ(m.lines[0].dist, 65.4);
}

TEST(ParsePlayer, SeeShortFormsBehindAndFar) {
    const auto m = parseAs<SeeMessage>(
        "(see 5 ((F) 1.1 68) ((G) 2.5 135) ((B) 0.9 73) ((P) 0.6 -141) ((p) 60.3 12) "
        "((p \"Alpha\") 49.4 -1 k))");
    ASSERT_EQ(m.flags.size(), 2u);
    EXPECT_TRUE(m.flags[0].behind);
    EXPECT_FALSE(m.flags[0].is_goal);
    EXPECT_EQ(m.flags[0].id, -1);
    EXPECT_TRUE(m.flags[1].behind);
    EXPECT_TRUE(m.flags[1].is_goal);
    ASSERT_TRUE(m.ball.has_value());
    EXPECT_TRUE(m.ball->behind);
    EXPECT_DOUBLE_EQ(m.ball->dist, 0.9);
    ASSERT_EQ(m.players.size(), 3u);
    EXPECT_TRUE(m.players[0].behind);
    EXPECT_FALSE(m.players[0].team.has_value());
    EXPECT_DOUBLE_EQ(m.players[0].dir, -141.0);
    EXPECT_FALSE(m.players[1].behind);
    EXPECT_FALSE(m.players[1].team.has_value());
    EXPECT_TRUE(m.players[2].kicking);
    EXPECT_FALSE(m.players[2].tackling);
}

TEST(ParsePlayer, SeeClosePlayerAllFields) {
    const auto m = parseAs<SeeMessage>(
        "(see 30 ((p \"Beta\" 1) 9.7 6 -0 0 28 28 50 t) ((p \"Alpha\" 1 goalie) 3 0 0 0 0 0) "
        "((p \"Beta\" 1) 10 6 -0.2 0.1 28 28 48) ((p \"Beta\" 4) 20.1 -30 7))");
    ASSERT_EQ(m.players.size(), 4u);
    const auto& a = m.players[0];
    EXPECT_EQ(*a.team, "Beta");
    EXPECT_EQ(*a.unum, 1);
    EXPECT_FALSE(a.goalie);
    EXPECT_DOUBLE_EQ(a.dist, 9.7);
    EXPECT_DOUBLE_EQ(*a.dist_change, 0.0);
    EXPECT_TRUE(std::signbit(*a.dist_change));  // "-0" keeps its sign
    EXPECT_DOUBLE_EQ(*a.body_dir, 28.0);
    EXPECT_DOUBLE_EQ(*a.head_dir, 28.0);
    EXPECT_DOUBLE_EQ(*a.point_dir, 50.0);
    EXPECT_TRUE(a.tackling);
    EXPECT_TRUE(m.players[1].goalie);
    EXPECT_EQ(*m.players[1].unum, 1);
    EXPECT_FALSE(m.players[1].point_dir.has_value());
    EXPECT_DOUBLE_EQ(*m.players[2].dist_change, -0.2);
    EXPECT_DOUBLE_EQ(*m.players[2].dir_change, 0.1);
    // 3 numbers: dist dir pointing
    EXPECT_DOUBLE_EQ(m.players[3].dist, 20.1);
    EXPECT_DOUBLE_EQ(*m.players[3].point_dir, 7.0);
    EXPECT_FALSE(m.players[3].body_dir.has_value());
}

TEST(ParsePlayer, SeeLowQualityDirOnly) {
    const auto m = parseAs<SeeMessage>("(see 7 ((f c) -12) ((b) 40) ((p \"X\" 3) 5))");
    ASSERT_EQ(m.flags.size(), 1u);
    EXPECT_FALSE(m.flags[0].has_dist);
    EXPECT_DOUBLE_EQ(m.flags[0].dir, -12.0);
    EXPECT_FALSE(m.ball->has_dist);
    EXPECT_FALSE(m.players[0].has_dist);
}

TEST(ParsePlayer, SeeEmptyAndExponents) {
    const auto e = parseAs<SeeMessage>("(see 0)");
    EXPECT_TRUE(e.flags.empty());
    EXPECT_FALSE(e.ball.has_value());
    const auto m = parseAs<SeeMessage>("(see 1 ((b) 1e-05 -0 2.5e+01 -1E2))");
    EXPECT_DOUBLE_EQ(m.ball->dist, 1e-05);
    EXPECT_DOUBLE_EQ(*m.ball->dist_change, 25.0);
    EXPECT_DOUBLE_EQ(*m.ball->dir_change, -100.0);
}

TEST(ParsePlayer, HearAllSources) {
    auto ref = parseAs<HearMessage>("(hear 22 referee play_on)");
    EXPECT_EQ(ref.source, HearSource::Referee);
    EXPECT_EQ(ref.text, "play_on");
    EXPECT_EQ(ref.event, RefereeEvent::PlayMode);
    EXPECT_EQ(ref.play_mode, PlayMode::PlayOn);

    auto fk = parseAs<HearMessage>("(hear 20 referee free_kick_r)");
    EXPECT_EQ(fk.play_mode, PlayMode::FreeKickRight);
    EXPECT_EQ(fk.event_side, Side::Right);

    auto self = parseAs<HearMessage>("(hear 5 self \"pass 3\")");
    EXPECT_EQ(self.source, HearSource::Self);
    EXPECT_EQ(self.text, "pass 3");
    EXPECT_FALSE(self.dir.has_value());

    auto mate = parseAs<HearMessage>("(hear 5 -1 our 2 \"pass 3\")");
    EXPECT_EQ(mate.source, HearSource::Teammate);
    EXPECT_DOUBLE_EQ(*mate.dir, -1.0);
    EXPECT_EQ(*mate.unum, 2);
    EXPECT_EQ(mate.text, "pass 3");

    auto opp = parseAs<HearMessage>("(hear 5 157 opp \"pass 3\")");
    EXPECT_EQ(opp.source, HearSource::Opponent);
    EXPECT_DOUBLE_EQ(*opp.dir, 157.0);
    EXPECT_FALSE(opp.unum.has_value());

    auto short_mate = parseAs<HearMessage>("(hear 9 our 4)");
    EXPECT_EQ(short_mate.source, HearSource::Teammate);
    EXPECT_EQ(*short_mate.unum, 4);
    EXPECT_FALSE(short_mate.has_text);
    auto short_opp = parseAs<HearMessage>("(hear 9 opp)");
    EXPECT_EQ(short_opp.source, HearSource::Opponent);
    EXPECT_FALSE(short_opp.has_text);

    auto coach = parseAs<HearMessage>("(hear 0 online_coach_left (unsupported_clang))");
    EXPECT_EQ(coach.source, HearSource::OnlineCoachLeft);
    EXPECT_EQ(coach.text, "(unsupported_clang)");

    auto ff = parseAs<HearMessage>("(hear 40 online_coach_right (freeform \"go (left) now\"))");
    EXPECT_EQ(ff.source, HearSource::OnlineCoachRight);
    EXPECT_EQ(ff.text, "(freeform \"go (left) now\")");

    auto trainer = parseAs<HearMessage>("(hear 3 coach \"hello all\")");
    EXPECT_EQ(trainer.source, HearSource::Coach);
    EXPECT_EQ(trainer.text, "hello all");

    // Message text with parentheses inside quotes.
    auto paren = parseAs<HearMessage>("(hear 8 30 our 7 \"a(b)c) (\")");
    EXPECT_EQ(paren.text, "a(b)c) (");
}

TEST(ParsePlayer, HearRefereeEvents) {
    auto goal = parseAs<HearMessage>("(hear 100 referee goal_l_1)");
    EXPECT_EQ(goal.event, RefereeEvent::Goal);
    EXPECT_EQ(goal.event_side, Side::Left);
    EXPECT_EQ(*goal.event_number, 1);
    // The after-goal play mode is announced by this message only (rcssserver sends no
    // "goal_l"): it must set the mode, or the team never moves to its kick-off places.
    ASSERT_TRUE(goal.play_mode.has_value());
    EXPECT_EQ(*goal.play_mode, PlayMode::GoalLeft);
    EXPECT_EQ(*parseAs<HearMessage>("(hear 100 referee goal_r_3)").play_mode, PlayMode::GoalRight);
    auto yc = parseAs<HearMessage>("(hear 200 referee yellow_card_r_5)");
    EXPECT_EQ(yc.event, RefereeEvent::YellowCard);
    EXPECT_EQ(yc.event_side, Side::Right);
    EXPECT_EQ(*yc.event_number, 5);
    auto rc = parseAs<HearMessage>("(hear 200 referee red_card_l_11)");
    EXPECT_EQ(rc.event, RefereeEvent::RedCard);
    EXPECT_EQ(*rc.event_number, 11);
    auto fc = parseAs<HearMessage>("(hear 210 referee foul_charge_l)");
    EXPECT_EQ(fc.event, RefereeEvent::PlayMode);
    EXPECT_EQ(fc.play_mode, PlayMode::FoulChargeLeft);
    EXPECT_EQ(parseAs<HearMessage>("(hear 3000 referee half_time)").event, RefereeEvent::HalfTime);
    EXPECT_EQ(parseAs<HearMessage>("(hear 6000 referee time_up)").event, RefereeEvent::TimeUp);
    EXPECT_EQ(parseAs<HearMessage>("(hear 6000 referee penalty_winner_r)").event,
              RefereeEvent::PenaltyWinner);
    auto other = parseAs<HearMessage>("(hear 6 referee training message 3)");
    EXPECT_EQ(other.event, RefereeEvent::Other);
    EXPECT_EQ(other.text, "training message 3");
}

TEST(ParsePlayer, FullStateV19) {
    const auto m = parseAs<FullStateMessage>(
        "(fullstate 45 (pmode drop_ball) (vmode high wide) (count 0 0 0 0 1 1 2 0 0) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) -45 5 0 0) "
        "((p l 1 g 0) -51.9975 -2.15321 0 0 0 45 (focus_point 0 0) (stamina 8000 1 1 130600)) "
        "((p l 2 3) -0.164264 -0.985888 2.72853e-18 7.69594e-19 0 0 (focus_point 5 10) "
        "(stamina 8000 0.972999 1 130450)) ((p r 1 0) -51.762 -1.6014 0 0 28.2551 0 "
        "(focus_point 0 0) (stamina 8000 1 1 130600)))");
    EXPECT_EQ(m.time, 45);
    EXPECT_EQ(m.mode, PlayMode::DropBall);
    EXPECT_EQ(m.view_width, ViewWidth::Wide);
    ASSERT_EQ(m.counts.size(), 9u);
    EXPECT_EQ(m.counts[6], 2);
    EXPECT_DOUBLE_EQ(m.ball_x, -45.0);
    EXPECT_DOUBLE_EQ(m.ball_y, 5.0);
    ASSERT_EQ(m.players.size(), 3u);
    EXPECT_TRUE(m.players[0].goalie);
    EXPECT_EQ(m.players[0].type, 0);
    EXPECT_DOUBLE_EQ(m.players[0].neck, 45.0);
    EXPECT_EQ(m.players[1].unum, 2);
    EXPECT_EQ(m.players[1].type, 3);
    EXPECT_DOUBLE_EQ(m.players[1].vx, 2.72853e-18);
    EXPECT_DOUBLE_EQ(*m.players[1].focus_dist, 5.0);
    EXPECT_DOUBLE_EQ(m.players[1].effort, 0.972999);
    EXPECT_DOUBLE_EQ(*m.players[1].capacity, 130450.0);
    EXPECT_EQ(m.players[2].side, Side::Right);
    EXPECT_DOUBLE_EQ(m.players[2].body, 28.2551);
    EXPECT_FALSE(m.players[2].point_dist.has_value());
}

TEST(ParsePlayer, FullStatePointingAndStates) {
    const auto m = parseAs<FullStateMessage>(
        "(fullstate 300 (pmode goalie_catch_ball_r) (vmode low narrow) (count 1 2 3 4 5 6 7 8 9) "
        "(arm (movable 1) (expires 2) (target 3 4) (count 5)) (score 2 1) ((b) 1 2 3 4) "
        "((p r 9 12) 10 -5 0.5 -0.5 90 -30 8.5 45 (focus_point 2 -10) (stamina 3000 0.9 0.8 "
        "50000) k y) ((p l 5 2) 0 0 0 0 0 0 (focus_point 0 0) (stamina 1 1 1 1) t r))");
    EXPECT_EQ(m.mode, PlayMode::GoalieCatchBallRight);
    EXPECT_EQ(m.score_our, 2);
    EXPECT_EQ(m.score_opp, 1);
    EXPECT_EQ(m.arm.target_dir, 4.0);
    ASSERT_EQ(m.players.size(), 2u);
    EXPECT_EQ(m.players[0].type, 12);
    EXPECT_DOUBLE_EQ(*m.players[0].point_dist, 8.5);
    EXPECT_DOUBLE_EQ(*m.players[0].point_dir, 45.0);
    EXPECT_TRUE(m.players[0].kicking);
    EXPECT_EQ(m.players[0].card, Card::Yellow);
    EXPECT_TRUE(m.players[1].tackling);
    EXPECT_EQ(m.players[1].card, Card::Red);
}

TEST(ParsePlayer, Params) {
    const auto sp = parseAs<ServerParamMessage>(
        "(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7)"
        "(landmark_file \"~/.rcssserver-landmark.xml\")(team_l_start \"\")(version \"19.0.0\"))");
    ASSERT_EQ(sp.values.size(), 6u);
    EXPECT_EQ(sp.values[0].first, "audio_cut_dist");
    EXPECT_EQ(sp.values[0].second, "50");
    EXPECT_EQ(sp.values[3].second, "~/.rcssserver-landmark.xml");
    EXPECT_EQ(sp.values[4].second, "");
    EXPECT_EQ(sp.values[5].second, "19.0.0");

    const auto pp = parseAs<PlayerParamMessage>("(player_param (allow_mult_default_type 0))");
    ASSERT_EQ(pp.values.size(), 1u);

    const auto pt = parseAs<PlayerTypeMessage>(
        "(player_type (id 3)(player_speed_max 1.05)(stamina_inc_max 45.5)(kick_rand 0.1))");
    EXPECT_EQ(pt.id, 3);
    ASSERT_EQ(pt.values.size(), 4u);
    EXPECT_EQ(pt.values[1].first, "player_speed_max");
    EXPECT_EQ(pt.values[1].second, "1.05");
}

TEST(ParsePlayer, SmallMessages) {
    auto cpt = parseAs<ChangePlayerTypeMessage>("(change_player_type 2 3)");
    EXPECT_EQ(cpt.unum, 2);
    EXPECT_EQ(*cpt.type, 3);
    auto cpt_opp = parseAs<ChangePlayerTypeMessage>("(change_player_type 2)");
    EXPECT_FALSE(cpt_opp.type.has_value());
    auto cpt_g = parseAs<ChangePlayerTypeMessage>("(change_player_type l 3 goalie)");
    EXPECT_EQ(cpt_g.side, Side::Left);
    EXPECT_EQ(cpt_g.unum, 3);
    EXPECT_TRUE(cpt_g.goalie);

    auto sc = parseAs<ScoreMessage>("(score 12 1 0)");
    EXPECT_EQ(sc.time, 12);
    EXPECT_EQ(sc.our, 1);
    EXPECT_EQ(sc.opp, 0);

    auto ok = parseAs<OkMessage>("(ok synch_see)");
    EXPECT_EQ(ok.command, "synch_see");
    EXPECT_TRUE(ok.args.empty());
    auto okc = parseAs<OkMessage>("(ok clang (ver 7 8))");
    EXPECT_EQ(okc.command, "clang");
    ASSERT_EQ(okc.args.size(), 1u);
    EXPECT_EQ(okc.args[0], "(ver 7 8)");

    EXPECT_EQ(parseAs<ErrorMessage>("(error illegal_command_form)").text, "illegal_command_form");
    EXPECT_EQ(parseAs<ErrorMessage>("(error no team with name Foo)").text, "no team with name Foo");
    EXPECT_EQ(parseAs<WarningMessage>("(warning message_not_null_terminated)").text,
              "message_not_null_terminated");
    const auto think = parsePlayerMessage("(think)");
    ASSERT_TRUE(think.ok());
    EXPECT_TRUE(std::holds_alternative<ThinkMessage>(*think.value));
}

TEST(PlayModes, NamesRoundTrip) {
    int count = 0;
    for (int i = 1; i <= static_cast<int>(PlayMode::GoalieCatchBallRight); ++i) {
        const auto m = static_cast<PlayMode>(i);
        const auto name = playModeName(m);
        ASSERT_FALSE(name.empty());
        EXPECT_EQ(playModeFromName(name), m) << name;
        ++count;
    }
    EXPECT_EQ(count, 53);  // 51 server modes (without PM_Null) + 2 goalie_catch_ball
    EXPECT_EQ(playModeName(PlayMode::IllegalDefenseRight), "illegal_defense_r");
    EXPECT_EQ(playModeName(PlayMode::FoulMultipleAttackLeft), "foul_multiple_attack_l");
    EXPECT_FALSE(playModeFromName("").has_value());
    EXPECT_FALSE(playModeFromName("kick_off").has_value());
    EXPECT_EQ(playModeSide(PlayMode::CornerKickRight), Side::Right);
    EXPECT_EQ(playModeSide(PlayMode::PlayOn), Side::Neutral);
    EXPECT_EQ(playModeSide(PlayMode::DropBall), Side::Neutral);
}

TEST(Markers, TableIsConsistent) {
    EXPECT_EQ(markers().size(), 55u);
    for (std::size_t i = 0; i < markers().size(); ++i)
        EXPECT_EQ(markerIndex(markers()[i].name), static_cast<int>(i));
    const auto& m = markers()[markerIndex("f r b 30")];
    EXPECT_DOUBLE_EQ(m.x, 57.5);
    EXPECT_DOUBLE_EQ(m.y, 30.0);
    const auto& t = markers()[markerIndex("f t l 50")];
    EXPECT_DOUBLE_EQ(t.x, -50.0);
    EXPECT_DOUBLE_EQ(t.y, -39.0);
    const auto& g = markers()[markerIndex("f g l t")];
    EXPECT_DOUBLE_EQ(g.y, -7.01);
    EXPECT_EQ(markerIndex("f x"), -1);
}
