// Command composer: exact bytes (offline replays compare them) and server-lexer
// compatibility of every number.
#include "protocol/command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <regex>

using namespace ss2d;
namespace cmd = ss2d::command;

TEST(FormatNumber, FixedFourDecimalsTrimmed) {
    EXPECT_EQ(cmd::formatNumber(100), "100");
    EXPECT_EQ(cmd::formatNumber(-100), "-100");
    EXPECT_EQ(cmd::formatNumber(0), "0");
    EXPECT_EQ(cmd::formatNumber(-0.0), "0");
    EXPECT_EQ(cmd::formatNumber(-0.00001), "0");
    EXPECT_EQ(cmd::formatNumber(12.5), "12.5");
    EXPECT_EQ(cmd::formatNumber(0.123456), "0.1235");
    EXPECT_EQ(cmd::formatNumber(-45.00004), "-45");
    EXPECT_EQ(cmd::formatNumber(1e-05), "0");
    EXPECT_EQ(cmd::formatNumber(0.00005), "0.0001");  // 5e-5 is stored as 5.000000000000000409e-05
    EXPECT_EQ(cmd::formatNumber(1234567.25), "1234567.25");
    EXPECT_EQ(cmd::formatNumber(0.1), "0.1");
    EXPECT_EQ(cmd::formatNumber(179.99999), "180");
    EXPECT_EQ(cmd::formatNumber(std::nan("")), "");
    EXPECT_EQ(cmd::formatNumber(std::numeric_limits<double>::infinity()), "");
    EXPECT_FALSE(cmd::formatNumber(1e300).empty());
}

TEST(FormatNumber, RoundTripAndLexerCompatible) {
    // The server lexer accepts INT [+-]?[0-9]+ or REAL [+-]?[0-9]*\.[0-9]+.
    const std::regex lexer_number(R"(^[+-]?([0-9]+|[0-9]*\.[0-9]+)$)");
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> dist(-1000.0, 1000.0);
    for (int i = 0; i < 5000; ++i) {
        const double v = i < 100 ? (i - 50) * 0.25 : dist(rng);
        const std::string s = cmd::formatNumber(v);
        ASSERT_TRUE(std::regex_match(s, lexer_number)) << s;
        const double back = std::strtod(s.c_str(), nullptr);
        EXPECT_LE(std::fabs(back - v), 0.5e-4 + 1e-12) << v << " -> " << s;
        EXPECT_EQ(cmd::formatNumber(back), s) << "not idempotent for " << v;
    }
}

TEST(PlayerCommands, ExactStrings) {
    EXPECT_EQ(cmd::dash(100), "(dash 100)");
    EXPECT_EQ(cmd::dash(80.5, -90.0), "(dash 80.5 -90)");
    EXPECT_EQ(cmd::dash(100, 0.0), "(dash 100 0)");
    EXPECT_EQ(cmd::turn(-37.123456), "(turn -37.1235)");
    EXPECT_EQ(cmd::turnNeck(90), "(turn_neck 90)");
    EXPECT_EQ(cmd::kick(30, 0), "(kick 30 0)");
    EXPECT_EQ(cmd::longKick(100, -45), "(long_kick 100 -45)");
    EXPECT_EQ(cmd::catchBall(-12.5), "(catch -12.5)");
    EXPECT_EQ(cmd::tackle(45), "(tackle 45)");
    EXPECT_EQ(cmd::tackle(0, true), "(tackle 0 on)");
    EXPECT_EQ(cmd::tackle(-90, false), "(tackle -90 off)");
    EXPECT_EQ(cmd::move(-10, 5.25), "(move -10 5.25)");
    EXPECT_EQ(cmd::changeView(ViewWidth::Narrow), "(change_view narrow)");
    EXPECT_EQ(cmd::changeView(ViewWidth::Wide, ViewQuality::High), "(change_view wide high)");
    EXPECT_EQ(cmd::changeView(ViewWidth::Normal, ViewQuality::Low), "(change_view normal low)");
    EXPECT_EQ(cmd::changeFocus(5, 10), "(change_focus 5 10)");
    EXPECT_EQ(cmd::pointto(10, 20), "(pointto 10 20)");
    EXPECT_EQ(cmd::pointtoOff(), "(pointto off)");
    EXPECT_EQ(cmd::attentionto(cmd::Team::Our, 1), "(attentionto our 1)");
    EXPECT_EQ(cmd::attentionto(cmd::Team::Opp, 11), "(attentionto opp 11)");
    EXPECT_EQ(cmd::attentionto(cmd::Team::Left, 3), "(attentionto l 3)");
    EXPECT_EQ(cmd::attentionto(cmd::Team::Our, 0), "");
    EXPECT_EQ(cmd::attentionto(cmd::Team::Our, 12), "");
    EXPECT_EQ(cmd::attentiontoOff(), "(attentionto off)");
    EXPECT_EQ(cmd::done(), "(done)");
    EXPECT_EQ(cmd::bye(), "(bye)");
    EXPECT_EQ(cmd::senseBody(), "(sense_body)");
    EXPECT_EQ(cmd::score(), "(score)");
    EXPECT_EQ(cmd::synchSee(), "(synch_see)");
    EXPECT_EQ(cmd::gaussianSee(), "(gaussian_see)");
    EXPECT_EQ(cmd::clang(7, 8), "(clang (ver 7 8))");
    EXPECT_EQ(cmd::compression(0), "(compression 0)");
    EXPECT_EQ(cmd::ear(true, cmd::Team::Our, cmd::EarMode::Complete), "(ear (on our complete))");
    EXPECT_EQ(cmd::ear(false, cmd::Team::Opp), "(ear (off opp))");
    EXPECT_EQ(cmd::ear(true, cmd::Team::Right, cmd::EarMode::Partial), "(ear (on r partial))");
}

TEST(PlayerCommands, InvalidNumbersGiveEmpty) {
    const double nan = std::nan("");
    EXPECT_EQ(cmd::dash(nan), "");
    EXPECT_EQ(cmd::dash(100, nan), "");
    EXPECT_EQ(cmd::turn(std::numeric_limits<double>::infinity()), "");
    EXPECT_EQ(cmd::kick(nan, 0), "");
    EXPECT_EQ(cmd::tackle(nan, true), "");
    EXPECT_EQ(cmd::move(0, nan), "");
}

TEST(PlayerCommands, InitAndReconnect) {
    EXPECT_EQ(cmd::init("Alpha", 19), "(init Alpha (version 19))");
    EXPECT_EQ(cmd::init("Alpha", 19, true), "(init Alpha (version 19) (goalie))");
    EXPECT_EQ(cmd::init("my-team_2", 18), "(init my-team_2 (version 18))");
    EXPECT_EQ(cmd::init("", 19), "");
    EXPECT_EQ(cmd::init("bad name", 19), "");
    EXPECT_EQ(cmd::init("Sixteen_chars_xx", 19), "");  // server allows 15
    EXPECT_EQ(cmd::reconnect("Alpha", 7), "(reconnect Alpha 7)");
    EXPECT_EQ(cmd::reconnect("Alpha", 0), "");
}

TEST(PlayerCommands, SayValidation) {
    EXPECT_EQ(cmd::say("pass 3"), "(say \"pass 3\")");
    EXPECT_EQ(cmd::say("a(b).+-*/?<>_", 20), "(say \"a(b).+-*/?<>_\")");
    EXPECT_EQ(cmd::say("0123456789"), "(say \"0123456789\")");  // exactly 10
    EXPECT_EQ(cmd::say("0123456789a"), "");                     // 11 > say_msg_size
    EXPECT_EQ(cmd::say("0123456789a", 20), "(say \"0123456789a\")");
    EXPECT_EQ(cmd::say(""), "");
    EXPECT_EQ(cmd::say("quote\""), "");
    EXPECT_EQ(cmd::say("semi;"), "");
    EXPECT_EQ(cmd::say("tab\t"), "");
    EXPECT_EQ(cmd::say("comma,"), "");
    EXPECT_TRUE(cmd::isValidSayText("Hello World"));
    EXPECT_FALSE(cmd::isValidSayText("caf\xc3\xa9"));
}

TEST(CoachCommands, ExactStrings) {
    EXPECT_EQ(cmd::coachInit("Alpha", 19), "(init Alpha (version 19))");
    EXPECT_EQ(cmd::changePlayerType(2, 3), "(change_player_type 2 3)");
    EXPECT_EQ(cmd::changePlayerType(12, 3), "");
    EXPECT_EQ(cmd::changePlayerType(2, -1), "");
    EXPECT_EQ(cmd::changePlayerTypeGoalie(1), "(change_player_type 1 goalie)");
    EXPECT_EQ(cmd::coachSay("hello team"), "(say (freeform \"hello team\"))");
    EXPECT_EQ(cmd::coachSay(std::string(129, 'a')), "");
    EXPECT_EQ(cmd::coachSay("bad\"quote"), "");
    EXPECT_EQ(
        cmd::coachSayClang("(info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 10 10))))))"),
        "(say (info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 10 10)))))))");
    EXPECT_EQ(cmd::coachSayClang("(info (1)"), "");
    EXPECT_EQ(cmd::coachSayClang("info"), "");
    EXPECT_EQ(cmd::eye(true), "(eye on)");
    EXPECT_EQ(cmd::eye(false), "(eye off)");
    EXPECT_EQ(cmd::look(), "(look)");
    EXPECT_EQ(cmd::checkBall(), "(check_ball)");
    EXPECT_EQ(cmd::teamNames(), "(team_names)");
    EXPECT_EQ(cmd::coachBye(), "(bye)");
    EXPECT_EQ(cmd::coachDone(), "(done)");
}

TEST(CoachCommands, TeamGraphic) {
    const std::vector<std::string> xpm = {"8 8 1 1",  "a c #ff0000", "aaaaaaaa", "aaaaaaaa",
                                          "aaaaaaaa", "aaaaaaaa",    "aaaaaaaa", "aaaaaaaa",
                                          "aaaaaaaa", "aaaaaaaa"};
    EXPECT_EQ(cmd::teamGraphic(0, 0, xpm),
              "(team_graphic (0 0 \"8 8 1 1\" \"a c #ff0000\" \"aaaaaaaa\" \"aaaaaaaa\" "
              "\"aaaaaaaa\" \"aaaaaaaa\" \"aaaaaaaa\" \"aaaaaaaa\" \"aaaaaaaa\" \"aaaaaaaa\"))");
    EXPECT_EQ(cmd::teamGraphic(32, 0, xpm), "");
    EXPECT_EQ(cmd::teamGraphic(0, 8, xpm), "");
    EXPECT_EQ(cmd::teamGraphic(0, 0, {}), "");
    EXPECT_EQ(cmd::teamGraphic(0, 0, {"bad\"line"}), "");
}
