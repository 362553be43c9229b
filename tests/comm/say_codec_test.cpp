#include "comm/say_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "protocol/command.h"

namespace ss2d::comm {
namespace {

// Encodes one item and decodes it back; fails the test if either step fails.
template <typename T>
T roundTrip(const T& item) {
    const EncodeResult e = encode({item});
    EXPECT_EQ(e.included.size(), 1u);
    const auto items = decode(e.text);
    EXPECT_TRUE(items.has_value()) << e.text;
    if (!items || items->size() != 1 || !std::holds_alternative<T>(items->front())) {
        ADD_FAILURE() << "'" << e.text << "' did not decode to the one item";
        return T{};
    }
    return std::get<T>(items->front());
}

TEST(SayCodec, TheAlphabetHasSixtyFourPlainSayCharacters) {
    const std::string_view a = alphabet();
    ASSERT_EQ(a.size(), 64u);
    EXPECT_EQ(std::set<char>(a.begin(), a.end()).size(), 64u);
    EXPECT_TRUE(command::isValidSayText(a));
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(symbolValue(a[i]), static_cast<int>(i));
    }
    for (char c : std::string(" ()\"'\\\n\0", 8)) EXPECT_EQ(symbolValue(c), -1);
}

TEST(SayCodec, ItemSizesFollowTheLayout) {
    EXPECT_EQ(itemBits(BallItem{}), 43u);                  // 3 + 20 + 17 + 3
    EXPECT_EQ(itemBits(PassItem{5, {}}), 23u);             // 3 + 4 + 16
    EXPECT_EQ(itemBits(PlayerItem{true, 5, {}, 0}), 27u);  // 3 + 5 + 16 + 3
    EXPECT_EQ(itemBits(StaminaItem{}), 8u);                // 3 + 5
    EXPECT_EQ(messageChars(43), 9u);                       // check + ceil(43 / 6)
    EXPECT_EQ(messageChars(43 + 8), 10u);
    EXPECT_EQ(messageChars(54), 10u);
    EXPECT_EQ(messageChars(55), 11u);
    EXPECT_EQ(encode({BallItem{}}).text.size(), 9u);
    EXPECT_EQ(encode({StaminaItem{}}).text.size(), 3u);
}

TEST(SayCodec, BallRoundTripsToATenthOfAMetreAndFiftiethOfAMetrePerCycle) {
    const std::vector<BallItem> cases = {
        {{-55.0, -40.0}, {-3.0, -3.0}, 0},
        {{55.0, 40.0}, {3.0, 3.0}, 7},
        {{0.0, 0.0}, {0.0, 0.0}, 3},
        {{12.34, -5.67}, {1.234, -2.999}, 1},
        {{-0.049, 0.051}, {0.0099, -0.011}, 2},
    };
    for (const BallItem& b : cases) {
        const BallItem d = roundTrip(b);
        EXPECT_NEAR(d.pos.x, b.pos.x, 0.05 + 1e-9);
        EXPECT_NEAR(d.pos.y, b.pos.y, 0.05 + 1e-9);
        EXPECT_NEAR(d.vel.x, b.vel.x, 0.01 + 1e-9);
        EXPECT_NEAR(d.vel.y, b.vel.y, 0.01 + 1e-9);
        EXPECT_EQ(d.age, b.age);
    }
    // Grid points come back exactly (to rounding).
    const BallItem d = roundTrip(BallItem{{-12.3, 33.3}, {0.42, -1.06}, 0});
    EXPECT_NEAR(d.pos.x, -12.3, 1e-9);
    EXPECT_NEAR(d.pos.y, 33.3, 1e-9);
    EXPECT_NEAR(d.vel.x, 0.42, 1e-9);
    EXPECT_NEAR(d.vel.y, -1.06, 1e-9);
}

TEST(SayCodec, OutOfRangeValuesAreClampedToTheEdges) {
    const BallItem b = roundTrip(BallItem{{80.0, -60.0}, {5.0, -4.0}, 12});
    EXPECT_NEAR(b.pos.x, 55.0, 1e-9);
    EXPECT_NEAR(b.pos.y, -40.0, 1e-9);
    EXPECT_NEAR(b.vel.x, 3.0, 1e-9);
    EXPECT_NEAR(b.vel.y, -3.0, 1e-9);
    EXPECT_EQ(b.age, 7);
    EXPECT_EQ(roundTrip(BallItem{{}, {}, -4}).age, 0);

    const PlayerItem p = roundTrip(PlayerItem{false, 4, {-70.0, 45.0}, 0});
    EXPECT_NEAR(p.pos.x, -56.0, 1e-9);
    EXPECT_NEAR(p.pos.y, 40.0, 1e-9);
    EXPECT_NEAR(roundTrip(StaminaItem{-0.5}).fraction, 0.0, 1e-12);
    EXPECT_NEAR(roundTrip(StaminaItem{1.7}).fraction, 1.0, 1e-12);
}

TEST(SayCodec, PlayerRoundTripsToTwoTenthsOfAMetre) {
    const std::vector<PlayerItem> cases = {
        {true, 1, {-56.0, -40.0}, 0},  {true, 11, {56.0, 40.0}, 7}, {false, 1, {0.0, 0.0}, 1},
        {false, 11, {-33.3, 21.9}, 4}, {true, 6, {0.19, -0.21}, 2},
    };
    for (const PlayerItem& p : cases) {
        const PlayerItem d = roundTrip(p);
        EXPECT_EQ(d.ours, p.ours);
        EXPECT_EQ(d.unum, p.unum);
        EXPECT_NEAR(d.pos.x, p.pos.x, 0.2 + 1e-9);
        EXPECT_NEAR(d.pos.y, p.pos.y, 0.2 + 1e-9);
        EXPECT_EQ(d.age, p.age);
    }
}

TEST(SayCodec, PassRoundTripsReceiverAndTarget) {
    for (int r : {1, 6, 11}) {
        const PassItem d = roundTrip(PassItem{r, {56.0, -40.0}});
        EXPECT_EQ(d.receiver, r);
        EXPECT_NEAR(d.target.x, 56.0, 1e-9);
        EXPECT_NEAR(d.target.y, -40.0, 1e-9);
    }
    const PassItem d = roundTrip(PassItem{9, {23.45, -7.77}});
    EXPECT_NEAR(d.target.x, 23.45, 0.2 + 1e-9);
    EXPECT_NEAR(d.target.y, -7.77, 0.2 + 1e-9);
}

TEST(SayCodec, StaminaIsSentInThirtyOneSteps) {
    EXPECT_NEAR(roundTrip(StaminaItem{0.0}).fraction, 0.0, 1e-12);
    EXPECT_NEAR(roundTrip(StaminaItem{1.0}).fraction, 1.0, 1e-12);
    // 0.3 * 31 = 9.3 -> level 9 -> 9 / 31.
    EXPECT_NEAR(roundTrip(StaminaItem{0.3}).fraction, 9.0 / 31.0, 1e-12);
    for (double f = 0.0; f <= 1.0; f += 0.01) {
        EXPECT_NEAR(roundTrip(StaminaItem{f}).fraction, f, 1.0 / 62.0 + 1e-12);
    }
}

TEST(SayCodec, ItemsThatCannotBeSentAreLeftOut) {
    const double nan = std::nan("");
    EXPECT_EQ(itemBits(BallItem{{nan, 0.0}, {}, 0}), 0u);
    EXPECT_EQ(itemBits(BallItem{{}, {0.0, INFINITY}, 0}), 0u);
    EXPECT_EQ(itemBits(PassItem{0, {}}), 0u);
    EXPECT_EQ(itemBits(PassItem{12, {}}), 0u);
    EXPECT_EQ(itemBits(PlayerItem{true, 0, {}, 0}), 0u);
    EXPECT_EQ(itemBits(PlayerItem{false, 12, {}, 0}), 0u);
    EXPECT_EQ(itemBits(StaminaItem{nan}), 0u);

    EXPECT_TRUE(encode({PassItem{0, {}}}).text.empty());
    EXPECT_TRUE(encode({}).text.empty());
    const EncodeResult e = encode({PlayerItem{true, 0, {}, 0}, StaminaItem{0.5}});
    EXPECT_EQ(e.included, (std::vector<std::size_t>{1}));
}

TEST(SayCodec, TenCharactersHoldBallAndStaminaButNotBallAndPass) {
    const BallItem ball{{10.0, 5.0}, {1.0, 0.5}, 0};
    const PassItem pass{9, {30.0, -10.0}};
    const PlayerItem mate{true, 4, {-10.0, 3.0}, 1};
    const PlayerItem opp{false, 7, {20.0, -3.0}, 2};
    const StaminaItem stamina{0.8};

    EncodeResult e = encode({ball, stamina});
    EXPECT_EQ(e.text.size(), 10u);
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0, 1}));

    // 43 + 23 bits > 54: the pass waits, the lower-priority stamina still fits.
    e = encode({ball, pass, stamina});
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0, 2}));
    e = encode({pass, ball, mate});
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0, 2}));  // 23 + 27 = 50 bits
    e = encode({mate, opp, stamina});
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0, 1}));  // 54 bits exactly
    EXPECT_EQ(e.text.size(), 10u);
    e = encode({stamina, pass, mate, ball});
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0, 1}));  // 8 + 23 = 31, then 27 > 23 left

    // One character less: the ball alone (9 characters).
    e = encode({ball, stamina}, 9);
    EXPECT_EQ(e.included, (std::vector<std::size_t>{0}));
    EXPECT_TRUE(encode({ball}, 8).text.empty());
    EXPECT_TRUE(encode({stamina}, 1).text.empty());
    EXPECT_TRUE(encode({stamina}, 0).text.empty());

    // A larger say_msg_size takes everything, in order.
    e = encode({ball, pass, mate, opp, stamina}, 30);
    EXPECT_EQ(e.included.size(), 5u);
    const auto items = decode(e.text);
    ASSERT_TRUE(items);
    ASSERT_EQ(items->size(), 5u);
    EXPECT_TRUE(std::holds_alternative<BallItem>((*items)[0]));
    EXPECT_TRUE(std::holds_alternative<PassItem>((*items)[1]));
    EXPECT_EQ(std::get<PlayerItem>((*items)[2]).unum, 4);
    EXPECT_EQ(std::get<PlayerItem>((*items)[3]).unum, 7);
    EXPECT_FALSE(std::get<PlayerItem>((*items)[3]).ours);
    EXPECT_TRUE(std::holds_alternative<StaminaItem>((*items)[4]));
}

TEST(SayCodec, EveryMessageIsAValidSayCommand) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(-60.0, 60.0), y(-45.0, 45.0), v(-3.5, 3.5), u(0, 1);
    std::uniform_int_distribution<int> unum(1, 11), age(0, 9);
    for (int i = 0; i < 2000; ++i) {
        const std::vector<Item> items = {
            PassItem{unum(rng), {x(rng), y(rng)}},
            PlayerItem{u(rng) < 0.5, unum(rng), {x(rng), y(rng)}, age(rng)},
            BallItem{{x(rng), y(rng)}, {v(rng), v(rng)}, age(rng)},
            StaminaItem{u(rng)},
        };
        const std::string text = encode(items).text;
        ASSERT_FALSE(text.empty());
        ASSERT_LE(text.size(), command::kDefaultSayMsgSize);
        EXPECT_TRUE(command::isValidSayText(text)) << text;
        EXPECT_EQ(command::say(text), "(say \"" + text + "\")");
        EXPECT_EQ(text.find_first_of(" ()\""), std::string::npos);
        ASSERT_TRUE(decode(text)) << text;
    }
}

// A few messages of every kind, to be broken.
std::vector<std::string> sampleMessages() {
    return {
        encode({BallItem{{10.0, 5.0}, {1.0, 0.5}, 0}, StaminaItem{0.8}}).text,
        encode({BallItem{{-52.0, 30.1}, {-2.0, 0.02}, 3}}).text,
        encode({PassItem{9, {30.0, -10.0}}, PlayerItem{true, 4, {-10.0, 3.0}, 1}}).text,
        encode({PlayerItem{false, 11, {50.0, 30.0}, 0}, PlayerItem{true, 1, {-50.0, 0.0}, 7}}).text,
        encode({StaminaItem{0.1}}).text,
        encode({PassItem{2, {0.0, 0.0}}}).text,
    };
}

TEST(SayCodec, AnySingleChangedCharacterIsRejected) {
    for (const std::string& m : sampleMessages()) {
        ASSERT_TRUE(decode(m)) << m;
        for (std::size_t i = 0; i < m.size(); ++i) {
            for (char c : alphabet()) {
                if (c == m[i]) continue;
                std::string bad = m;
                bad[i] = c;
                EXPECT_FALSE(decode(bad)) << m << " -> " << bad;
            }
            // A character a say allows but our alphabet does not.
            for (char c : std::string(" ().*/?<>_")) {
                std::string bad = m;
                bad[i] = c;
                EXPECT_FALSE(decode(bad)) << bad;
            }
        }
    }
}

TEST(SayCodec, CutOrLengthenedMessagesAreRejected) {
    for (const std::string& m : sampleMessages()) {
        for (std::size_t n = 0; n < m.size(); ++n) {
            EXPECT_FALSE(decode(m.substr(0, n))) << m << " cut to " << n;
            EXPECT_FALSE(decode(m.substr(m.size() - n))) << m << " missing its head";
        }
        for (char c : alphabet()) EXPECT_FALSE(decode(m + c)) << m << c;
        EXPECT_FALSE(decode(m + m)) << m;
    }
}

TEST(SayCodec, AnotherVersionsMessagesAreRejected) {
    for (int version : {0, 2, 3, 63}) {
        const std::string m =
            encode({BallItem{{1.0, 2.0}, {0.1, 0.2}, 1}, StaminaItem{0.5}}, 10, version).text;
        ASSERT_TRUE(decode(m, version)) << version;
        EXPECT_FALSE(decode(m)) << version;
    }
}

TEST(SayCodec, OtherTeamsTextIsRejected) {
    for (const char* text :
         {"",           "a",          "0",          "0000000000", "zzzzzzzzzz", "----------",
          "++++++++++", "ball 10 20", "(pass 7)",   "p3.0-12.5",  "Hello",      "GOGOGO",
          "b+12-34+05", "1234567890", "ABCDEFGHIJ", "yield_now",  "<><><>",     "???",
          "a/b*c",      "00",         "0000",       "..",         "x y"}) {
        EXPECT_FALSE(decode(text)) << text;
    }
}

TEST(SayCodec, RandomTextIsAlmostNeverTakenForAMessage) {
    std::mt19937 rng(2024);
    const std::string_view a = alphabet();
    std::uniform_int_distribution<int> symbol(0, 63), length(2, 10);
    int accepted = 0;
    const int tries = 100000;
    for (int i = 0; i < tries; ++i) {
        std::string text;
        const int n = length(rng);
        for (int k = 0; k < n; ++k) text.push_back(a[static_cast<std::size_t>(symbol(rng))]);
        const auto items = decode(text);
        if (!items) continue;
        ++accepted;
        // What does get through is still inside the documented ranges.
        for (const Item& item : *items) {
            if (const auto* b = std::get_if<BallItem>(&item)) {
                EXPECT_LE(std::abs(b->pos.x), 55.0 + 1e-9);
                EXPECT_LE(std::abs(b->pos.y), 40.0 + 1e-9);
                EXPECT_LE(std::abs(b->vel.x), 3.0 + 1e-9);
                EXPECT_LE(std::abs(b->vel.y), 3.0 + 1e-9);
                EXPECT_LE(b->age, 7);
            } else if (const auto* p = std::get_if<PlayerItem>(&item)) {
                EXPECT_GE(p->unum, 1);
                EXPECT_LE(p->unum, 11);
            } else if (const auto* q = std::get_if<PassItem>(&item)) {
                EXPECT_GE(q->receiver, 1);
                EXPECT_LE(q->receiver, 11);
            } else {
                const double f = std::get<StaminaItem>(item).fraction;
                EXPECT_GE(f, 0.0);
                EXPECT_LE(f, 1.0);
            }
        }
    }
    // The check alone lets 1 in 64 through (1562 here); the layout rules must stop at least
    // 95% of those (with this seed 12 get through).
    EXPECT_LT(accepted, tries / 64 / 20) << accepted;
}

TEST(SayCodec, ArbitraryBytesNeverCrashTheDecoder) {
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> byte(0, 255), length(0, 700);
    for (int i = 0; i < 3000; ++i) {
        std::string text(static_cast<std::size_t>(length(rng)), '\0');
        for (char& c : text) c = static_cast<char>(byte(rng));
        EXPECT_FALSE(decode(text));
    }
    EXPECT_FALSE(decode(std::string(kMaxMessageChars + 1, '0')));
}

}  // namespace
}  // namespace ss2d::comm
