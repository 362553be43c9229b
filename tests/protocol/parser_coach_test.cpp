// Online coach messages, shapes captured from rcssserver 19.0.0.
#include <gtest/gtest.h>

#include <string>

#include "protocol/parser.h"

using namespace ss2d;

namespace {

template <class T>
T parseAs(const std::string& text) {
    const auto r = parseCoachMessage(text);
    EXPECT_TRUE(r.ok()) << r.error.reason << " at " << r.error.offset << " in " << text;
    if (!r.ok()) return T{};
    const T* m = std::get_if<T>(&*r.value);
    EXPECT_NE(m, nullptr) << "wrong message type for " << text;
    return m ? *m : T{};
}

}  // namespace

TEST(ParseCoach, Init) {
    EXPECT_EQ(parseAs<CoachInitMessage>("(init l ok)").side, Side::Left);
    EXPECT_EQ(parseAs<CoachInitMessage>("(init r ok)").side, Side::Right);
    EXPECT_EQ(parseAs<CoachInitMessage>("(init ok)").side, Side::Neutral);
}

TEST(ParseCoach, SeeGlobal) {
    const auto m = parseAs<SeeGlobalMessage>(
        "(see_global 18 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -45 5 0.5 -0.25) "
        "((p \"Alpha\" 1 goalie) -50 0 0 0 0 45) ((p \"Alpha\" 2) -0.164317 -0.985896 "
        "3.67238e-05 3.81097e-06 0 0) ((p \"Beta\" 1) 9.45001 0 0 0 28 0 48 k y))");
    EXPECT_EQ(m.time, 18);
    EXPECT_FALSE(m.from_look);
    ASSERT_EQ(m.goals.size(), 2u);
    EXPECT_EQ(m.goals[0].side, Side::Right);
    EXPECT_DOUBLE_EQ(m.goals[1].x, -52.5);
    ASSERT_TRUE(m.ball.has_value());
    EXPECT_DOUBLE_EQ(m.ball->x, -45.0);
    EXPECT_DOUBLE_EQ(m.ball->vy, -0.25);
    ASSERT_EQ(m.players.size(), 3u);
    EXPECT_EQ(m.players[0].team, "Alpha");
    EXPECT_EQ(m.players[0].unum, 1);
    EXPECT_TRUE(m.players[0].goalie);
    EXPECT_DOUBLE_EQ(m.players[0].neck, 45.0);
    EXPECT_DOUBLE_EQ(m.players[1].vx, 3.67238e-05);
    EXPECT_FALSE(m.players[1].point_dir.has_value());
    EXPECT_EQ(m.players[2].team, "Beta");
    EXPECT_DOUBLE_EQ(m.players[2].body, 28.0);
    EXPECT_DOUBLE_EQ(*m.players[2].point_dir, 48.0);
    EXPECT_TRUE(m.players[2].kicking);
    EXPECT_EQ(m.players[2].card, Card::Yellow);
}

TEST(ParseCoach, LookReplyIsSeeGlobal) {
    const auto m = parseAs<SeeGlobalMessage>(
        "(ok look 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"Alpha\" 1 goalie) -50 0 "
        "0 0 0 0) ((p \"Beta\" 1) 5 -0 0 0 0 0))");
    EXPECT_TRUE(m.from_look);
    EXPECT_EQ(m.time, 0);
    EXPECT_EQ(m.players.size(), 2u);
}

TEST(ParseCoach, Hear) {
    auto ref = parseAs<CoachHearMessage>("(hear 0 referee kick_off_l)");
    EXPECT_EQ(ref.source, CoachHearSource::Referee);
    EXPECT_EQ(ref.play_mode, PlayMode::KickOffLeft);
    EXPECT_EQ(ref.event_side, Side::Left);

    auto pl = parseAs<CoachHearMessage>("(hear 4 (p \"Alpha\" 2) \"pass 3\")");
    EXPECT_EQ(pl.source, CoachHearSource::Player);
    EXPECT_EQ(pl.team, "Alpha");
    EXPECT_EQ(pl.unum, 2);
    EXPECT_FALSE(pl.goalie);
    EXPECT_EQ(pl.text, "pass 3");

    auto g = parseAs<CoachHearMessage>("(hear 10 (p \"Beta\" 1 goalie) \"ok\")");
    EXPECT_TRUE(g.goalie);
    EXPECT_EQ(g.text, "ok");

    auto goal = parseAs<CoachHearMessage>("(hear 99 referee goal_r_2)");
    EXPECT_EQ(goal.event, RefereeEvent::Goal);
    EXPECT_EQ(goal.event_side, Side::Right);
    EXPECT_EQ(*goal.event_number, 2);
}

TEST(ParseCoach, OkVariants) {
    auto eye = parseAs<OkMessage>("(ok eye on)");
    EXPECT_EQ(eye.command, "eye");
    ASSERT_EQ(eye.args.size(), 1u);
    EXPECT_EQ(eye.args[0], "on");

    auto cpt = parseAs<OkMessage>("(ok change_player_type 3 2)");
    ASSERT_EQ(cpt.args.size(), 2u);
    EXPECT_EQ(cpt.args[0], "3");
    EXPECT_EQ(cpt.args[1], "2");

    auto tg = parseAs<OkMessage>("(ok team_graphic 0 0)");
    EXPECT_EQ(tg.command, "team_graphic");

    auto cb = parseAs<OkMessage>("(ok check_ball 18 in_field)");
    ASSERT_EQ(cb.args.size(), 2u);
    EXPECT_EQ(cb.args[1], "in_field");

    // The server ends this one with a newline before the '\0'.
    auto tn =
        parseAs<OkMessage>(std::string("(ok team_names (team l Alpha) (team r Beta))\n\0", 47));
    ASSERT_EQ(tn.args.size(), 2u);
    EXPECT_EQ(tn.args[0], "(team l Alpha)");
    EXPECT_EQ(tn.args[1], "(team r Beta)");
}

TEST(ParseCoach, OtherMessages) {
    auto cpt = parseAs<ChangePlayerTypeMessage>("(change_player_type 2 3)");
    EXPECT_EQ(cpt.unum, 2);
    EXPECT_EQ(*cpt.type, 3);

    auto cl = parseAs<ClangVersionMessage>("(clang (ver (p \"Alpha\" 4) 7 8))");
    EXPECT_EQ(cl.team, "Alpha");
    EXPECT_EQ(cl.unum, 4);
    EXPECT_EQ(cl.min, 7);
    EXPECT_EQ(cl.max, 8);

    EXPECT_EQ(parseAs<ErrorMessage>("(error could_not_parse_say)").text, "could_not_parse_say");
    EXPECT_EQ(parseAs<WarningMessage>("(warning no_such_player)").text, "no_such_player");
    EXPECT_EQ(parseAs<PlayerTypeMessage>("(player_type (id 17)(player_speed_max 1.2))").id, 17);
    EXPECT_EQ(parseAs<ServerParamMessage>("(server_param (goal_width 14.02))").values.size(), 1u);
    const auto think = parseCoachMessage("(think)");
    ASSERT_TRUE(think.ok());
    EXPECT_TRUE(std::holds_alternative<ThinkMessage>(*think.value));
}

TEST(ParseCoach, PlayerOnlyMessagesAreRejected) {
    EXPECT_FALSE(parseCoachMessage("(sense_body 0 (view_mode high normal))").ok());
    EXPECT_FALSE(parsePlayerMessage("(see_global 0 ((b) 0 0 0 0))").ok());
}
