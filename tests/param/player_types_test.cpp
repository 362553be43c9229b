#include "param/player_types.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

TEST(PlayerTypesTest, StartsWithEighteenDefaults) {
    ServerParam sp;
    sp.player_decay = 0.45;  // defaults must be built from the given server params
    const PlayerTypes types(sp);
    ASSERT_EQ(types.size(), 18);
    for (int id = 0; id < 18; ++id) {
        const PlayerType* t = types.get(id);
        ASSERT_NE(t, nullptr);
        EXPECT_EQ(t->id, id);
        EXPECT_DOUBLE_EQ(t->player_decay, 0.45);
        EXPECT_FALSE(types.received(id));
    }
}

TEST(PlayerTypesTest, GetIsBoundsChecked) {
    const PlayerTypes types;
    EXPECT_EQ(types.get(-1), nullptr);
    EXPECT_EQ(types.get(18), nullptr);
    EXPECT_FALSE(types.received(-1));
    EXPECT_FALSE(types.received(18));
}

TEST(PlayerTypesTest, SetStoresByIdAndRejectsOutOfRange) {
    PlayerTypes types;
    PlayerType t;
    t.id = 3;
    t.player_decay = 0.35;
    EXPECT_TRUE(types.set(t));
    EXPECT_TRUE(types.received(3));
    EXPECT_DOUBLE_EQ(types.get(3)->player_decay, 0.35);
    EXPECT_DOUBLE_EQ(types.get(2)->player_decay, 0.4);

    t.id = 18;
    EXPECT_FALSE(types.set(t));
    t.id = -1;
    EXPECT_FALSE(types.set(t));
    EXPECT_EQ(types.size(), 18);
}

TEST(PlayerTypesTest, ResizeAndReset) {
    PlayerTypes types;
    const ServerParam sp;
    PlayerType t;
    t.id = 5;
    t.kickable_margin = 0.65;
    ASSERT_TRUE(types.set(t));

    EXPECT_FALSE(types.resize(0, sp));
    EXPECT_FALSE(types.resize(-4, sp));
    EXPECT_FALSE(types.resize(PlayerTypes::kMaxCount + 1, sp));
    EXPECT_EQ(types.size(), 18);

    ASSERT_TRUE(types.resize(20, sp));
    EXPECT_EQ(types.size(), 20);
    ASSERT_NE(types.get(19), nullptr);
    EXPECT_EQ(types.get(19)->id, 19);
    EXPECT_FALSE(types.received(19));
    EXPECT_DOUBLE_EQ(types.get(5)->kickable_margin, 0.65);  // kept
    EXPECT_TRUE(types.received(5));

    ASSERT_TRUE(types.resize(4, sp));
    EXPECT_EQ(types.get(5), nullptr);

    types.reset(sp);
    EXPECT_EQ(types.size(), 4);
    EXPECT_FALSE(types.received(3));
    EXPECT_DOUBLE_EQ(types.get(3)->kickable_margin, 0.7);
    EXPECT_EQ(types.get(3)->id, 3);
}

}  // namespace
}  // namespace ss2d
