// Stamina model (Player::updateStamina) with v19 defaults: stamina_max 8000,
// stamina_inc_max 45, extra_stamina 50, thresholds 0.3 / 0.3 / 0.6 of 8000 =
// 2400 / 2400 / 4800, recover_dec 0.002, effort_dec 0.005, effort_inc 0.01.
#include "physics/stamina_model.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

TEST(StaminaModel, InitialState) {
    const StaminaModel m;
    const StaminaState s = m.initial();
    EXPECT_DOUBLE_EQ(s.stamina, 8000.0);
    EXPECT_DOUBLE_EQ(s.effort, 1.0);
    EXPECT_DOUBLE_EQ(s.recovery, 1.0);
    EXPECT_DOUBLE_EQ(s.capacity, 130600.0);
}

TEST(StaminaModel, FullPowerDashes) {
    const StaminaModel m;
    // Each cycle: -100, then +45 (the deficit is always >= 100): net -55.
    const StaminaState one = m.afterCycle(m.initial(), 100.0);
    EXPECT_NEAR(one.stamina, 7945.0, 1e-9);
    const StaminaState ten = m.afterCycles(m.initial(), 100.0, 10);
    EXPECT_NEAR(ten.stamina, 8000.0 - 550.0, 1e-9);
    EXPECT_NEAR(ten.capacity, 130600.0 - 450.0, 1e-9);
    EXPECT_DOUBLE_EQ(ten.effort, 1.0);
    // 8000 - 55 k >= 7000 holds up to k = 18.
    EXPECT_EQ(m.cyclesAbove(m.initial(), 100.0, 7000.0, 100), 18);
    EXPECT_EQ(m.cyclesAbove(m.initial(), 45.0, 7000.0, 100), 100);  // sustainable
    EXPECT_DOUBLE_EQ(m.sustainableNeed(m.initial()), 45.0);
}

TEST(StaminaModel, RecoveryDoesNotOverfill) {
    const StaminaModel m;
    StaminaState s = m.initial();
    s.stamina = 7980.0;
    m.recover(s);  // inc = min(45, 20) = 20: the capacity only pays what is used
    EXPECT_DOUBLE_EQ(s.stamina, 8000.0);
    EXPECT_DOUBLE_EQ(s.capacity, 130580.0);
}

TEST(StaminaModel, LowStaminaDecaysEffortAndRecovery) {
    const StaminaModel m;
    StaminaState s = m.initial();
    s.stamina = 2000.0;  // <= 2400
    m.recover(s);
    EXPECT_DOUBLE_EQ(s.recovery, 0.998);
    EXPECT_DOUBLE_EQ(s.effort, 0.995);
    EXPECT_NEAR(s.stamina, 2000.0 + 0.998 * 45.0, 1e-9);  // 2044.91
    // The thresholds see the stamina after the dash: 2450 - 100 = 2350 <= 2400.
    StaminaState t = m.initial();
    t.stamina = 2450.0;
    t = m.afterCycle(t, 100.0);
    EXPECT_DOUBLE_EQ(t.effort, 0.995);
    // Floors: recovery_min 0.5, effort_min 0.6.
    StaminaState f = m.initial();
    f.stamina = 0.0;
    f.recovery = 0.501;
    f.effort = 0.603;
    m.recover(f);
    EXPECT_DOUBLE_EQ(f.recovery, 0.5);
    EXPECT_DOUBLE_EQ(f.effort, 0.6);
}

TEST(StaminaModel, EffortRecoversAboveThreshold) {
    const StaminaModel m;
    StaminaState s = m.initial();
    s.stamina = 5000.0;  // >= 4800
    s.effort = 0.9;
    m.recover(s);
    EXPECT_NEAR(s.effort, 0.91, 1e-12);
    s.effort = 0.995;
    m.recover(s);
    EXPECT_DOUBLE_EQ(s.effort, 1.0);  // capped at effort_max
}

TEST(StaminaModel, ExtraStaminaAndFloor) {
    const StaminaModel m;
    StaminaState s = m.initial();
    s.stamina = 30.0;
    // need 100 > 30 + 50: uses 80, stamina floors at 0.
    EXPECT_DOUBLE_EQ(m.consume(s, 100.0), 80.0);
    EXPECT_DOUBLE_EQ(s.stamina, 0.0);
    EXPECT_DOUBLE_EQ(m.consume(s, -5.0), 0.0);
}

TEST(StaminaModel, Capacity) {
    const StaminaModel m;
    StaminaState s = m.initial();
    s.stamina = 5000.0;
    s.capacity = 10.0;
    m.recover(s);
    EXPECT_DOUBLE_EQ(s.stamina, 5010.0);
    EXPECT_DOUBLE_EQ(s.capacity, 0.0);
    m.recover(s);
    EXPECT_DOUBLE_EQ(s.stamina, 5010.0);  // nothing left to recover from
    // A negative server stamina_capacity means unlimited.
    ServerParam sp;
    sp.stamina_capacity = -1.0;
    const StaminaModel unlimited(sp, PlayerType::makeDefault(sp));
    StaminaState u = unlimited.initial();
    u.stamina = 5000.0;
    u.capacity = 0.0;
    unlimited.recover(u);
    EXPECT_DOUBLE_EQ(u.stamina, 5045.0);
}

TEST(StaminaModel, HeterogeneousType) {
    ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    t.stamina_inc_max = 46.6766;
    t.extra_stamina = 66.2858;
    t.effort_max = 0.934857;
    const StaminaModel m(sp, t);
    EXPECT_DOUBLE_EQ(m.initial().effort, 0.934857);
    StaminaState s = m.initial();
    s.stamina = 20.0;
    EXPECT_NEAR(m.consume(s, 100.0), 86.2858, 1e-12);
    EXPECT_NEAR(m.recoveryGain(m.afterCycle(m.initial(), 100.0)), 46.6766, 1e-12);
}

}  // namespace
}  // namespace ss2d
