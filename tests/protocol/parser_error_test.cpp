// Bad input: truncated, garbled, unknown, oversized. Must fail with a reason,
// never crash (the fuzz target covers the long tail).
#include <gtest/gtest.h>

#include <string>

#include "protocol/parser.h"

using namespace ss2d;

namespace {

std::string reasonOf(std::string_view text) {
    const auto r = parsePlayerMessage(text);
    EXPECT_FALSE(r.ok()) << "unexpectedly parsed: " << text;
    EXPECT_FALSE(r.error.reason.empty());
    return r.error.reason;
}

const char* kSenseBody =
    "(sense_body 26 (view_mode high normal) (stamina 8000 0.972999 130450) (speed 0 10) "
    "(head_angle 0) (kick 0) (dash 2) (turn 0) (say 1) (turn_neck 0) (catch 0) (move 1) "
    "(change_view 0) (change_focus 1) (arm (movable 0) (expires 0) (target 0 0) (count 1)) "
    "(focus (target none) (count 2)) (tackle (expires 0) (count 0)) (collision none) "
    "(foul (charged 0) (card none)) (focus_point 5 10))";

const char* kSee =
    "(see 30 ((f c) 47 -32) ((p \"Beta\" 1) 9.7 6 -0 0 28 28 50 t) ((b) 2.7 17 0 0) "
    "((l b) 65.4 -28))";

}  // namespace

TEST(ParseErrors, EmptyAndNotAList) {
    EXPECT_NE(reasonOf("").find("empty"), std::string::npos);
    EXPECT_NE(reasonOf(std::string(3, '\0')).find("empty"), std::string::npos);
    EXPECT_NE(reasonOf("see 1").find("keyword"), std::string::npos);
    EXPECT_NE(reasonOf("()").find("keyword"), std::string::npos);
    EXPECT_NE(reasonOf("((see 1))").find("keyword"), std::string::npos);
}

TEST(ParseErrors, UnknownMessage) {
    const auto r = reasonOf("(bogus 1 2 3)");
    EXPECT_NE(r.find("unknown"), std::string::npos);
    EXPECT_NE(r.find("bogus"), std::string::npos);
    EXPECT_NE(reasonOf("(see-x 1)").find("unknown"), std::string::npos);
}

TEST(ParseErrors, Oversized) {
    std::string big = "(see 1";
    while (big.size() <= kMaxMessageSize) big += " ((f c) 1 2)";
    big += ")";
    EXPECT_NE(reasonOf(big).find("too long"), std::string::npos);
    // Exactly at the limit is still accepted.
    std::string ok = "(see 1)";
    ok.resize(kMaxMessageSize, ' ');
    EXPECT_TRUE(parsePlayerMessage(ok).ok());
}

TEST(ParseErrors, EveryTruncationOfRealMessagesFails) {
    for (const char* full : {kSenseBody, kSee}) {
        const std::string s(full);
        ASSERT_TRUE(parsePlayerMessage(s).ok());
        for (std::size_t n = 0; n + 1 < s.size(); ++n) {
            const auto r = parsePlayerMessage(std::string_view(s).substr(0, n));
            EXPECT_FALSE(r.ok()) << "prefix of length " << n << " parsed: " << s.substr(0, n);
        }
    }
}

TEST(ParseErrors, GarbledValues) {
    EXPECT_NE(reasonOf("(see x)").find("time"), std::string::npos);
    EXPECT_NE(reasonOf("(see 3 ((f c) 4.5.6 2))").find("unexpected value"), std::string::npos);
    EXPECT_FALSE(parsePlayerMessage("(see 3 ((f c) nan 2))").ok());
    EXPECT_FALSE(parsePlayerMessage("(see 3 ((f c) inf 2))").ok());
    EXPECT_FALSE(parsePlayerMessage("(see 3 ((b) 0x10 2))").ok());
    EXPECT_FALSE(parsePlayerMessage("(see 3 ((f c)))").ok());  // flag without values
    EXPECT_FALSE(parsePlayerMessage("(init x 1 play_on)").ok());
    EXPECT_FALSE(parsePlayerMessage("(init l one play_on)").ok());
    EXPECT_FALSE(parsePlayerMessage("(score 1 2)").ok());
    EXPECT_FALSE(parsePlayerMessage("(score 1 2 3 4)").ok());
    EXPECT_FALSE(parsePlayerMessage("(hear 1 nobody \"x\")").ok());
    EXPECT_FALSE(parsePlayerMessage("(hear 1 self)").ok());
    EXPECT_FALSE(parsePlayerMessage("(hear 1 3 our two \"x\")").ok());
    EXPECT_FALSE(parsePlayerMessage("(hear 1 3 our 2 \"unterminated)").ok());
    EXPECT_FALSE(parsePlayerMessage("(sense_body 1 (view_mode ultra normal) (stamina 1 1) "
                                    "(speed 0 0) (head_angle 0))")
                     .ok());
    EXPECT_FALSE(parsePlayerMessage("(sense_body 1 (kick 0))").ok());        // core fields missing
    EXPECT_FALSE(parsePlayerMessage("(player_type (speed 1))").ok());        // no id
    EXPECT_FALSE(parsePlayerMessage("(fullstate 1 (pmode play_on))").ok());  // no ball
    EXPECT_FALSE(parsePlayerMessage("(fullstate 1 ((b) 0 0 0 0) ((p x 1 0) 0 0 0 0 0 0))").ok());
}

TEST(ParseErrors, TrailingGarbageAndEmbeddedNul) {
    EXPECT_NE(reasonOf("(see 1) (see 2)").find("trailing"), std::string::npos);
    EXPECT_NE(reasonOf("(see 1))").find("trailing"), std::string::npos);
    EXPECT_FALSE(parsePlayerMessage(std::string("(see 1 ((f c) 1\0 2))", 21)).ok());
    EXPECT_FALSE(parsePlayerMessage("(see 1 ((f c) 1 \x01 2))").ok());
    // Trailing NULs and whitespace are fine.
    EXPECT_TRUE(parsePlayerMessage(std::string("(see 1)\n\0\0", 10)).ok());
}

TEST(ParseErrors, ReasonNamesMessageAndOffset) {
    const auto r = parsePlayerMessage("(sense_body 5 (stamina abc 1))");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.reason.rfind("sense_body:", 0), 0u) << r.error.reason;
    EXPECT_EQ(r.error.offset, std::string("(sense_body 5 (stamina ").size());
}

TEST(ParseErrors, CoachGarbage) {
    EXPECT_FALSE(parseCoachMessage("(see_global 1 ((p Alpha 1) 0 0 0 0 0 0))").ok());
    EXPECT_FALSE(parseCoachMessage("(see_global 1 ((p \"A\" 1) 0 0 0))").ok());
    EXPECT_FALSE(parseCoachMessage("(init l nope)").ok());
    EXPECT_FALSE(parseCoachMessage("(clang (ver 7 8))").ok());
    EXPECT_FALSE(parseCoachMessage("(hear 1 (p \"A\") \"x\")").ok());
    EXPECT_FALSE(parseCoachMessage("(ok look 1 ((b) 1 2 3 4)").ok());
}

TEST(SexpHelpers, KeywordAndRefereeClassification) {
    EXPECT_EQ(messageKeyword("(sense_body 1 ...)"), "sense_body");
    EXPECT_EQ(messageKeyword("  (see 1)"), "see");
    EXPECT_EQ(messageKeyword("see"), "");
    const auto g = classifyRefereeMessage("goal_l_12");
    EXPECT_EQ(g.event, RefereeEvent::Goal);
    EXPECT_EQ(*g.number, 12);
    EXPECT_EQ(g.play_mode, PlayMode::GoalLeft);
    EXPECT_EQ(classifyRefereeMessage("goal_l_").event, RefereeEvent::Other);
    EXPECT_EQ(classifyRefereeMessage("goal_x_1").event, RefereeEvent::Other);
    EXPECT_EQ(classifyRefereeMessage("goal_l").event, RefereeEvent::PlayMode);
    EXPECT_EQ(classifyRefereeMessage("penalty_onfield_r").side, Side::Right);
    EXPECT_EQ(classifyRefereeMessage("penalty_onfield_r2").event, RefereeEvent::Other);
    EXPECT_EQ(classifyRefereeMessage("time_extended").event, RefereeEvent::TimeExtended);
    EXPECT_EQ(classifyRefereeMessage("penalty_draw").event, RefereeEvent::PenaltyDraw);
}
