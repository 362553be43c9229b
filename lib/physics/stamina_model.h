// Stamina, effort, recovery and stamina capacity as rcssserver 19 updates them.
//
// Order inside one simulation step (stadium.cpp Stadium::step):
//   1. the dash command consumes stamina: need = min(need, stamina + extra_stamina),
//      stamina = max(0, stamina - need)        (see PlayerModel for the need)
//   2. objects move
//   3. recover() (Player::updateStamina), with the stamina left after step 1:
//      - stamina <= recover_dec_thr * stamina_max: recovery -= recover_dec (>= recover_min)
//      - stamina <= effort_dec_thr  * stamina_max: effort   -= effort_dec  (>= type effort_min)
//      - stamina >= effort_inc_thr  * stamina_max: effort   += effort_inc  (<= type effort_max)
//      - inc = min(recovery * stamina_inc_max, stamina_max - stamina), then
//        inc = min(inc, capacity) when stamina_capacity >= 0;
//        stamina += inc (<= stamina_max); capacity -= inc (>= 0)
// Recovery never increases during a half; everything is reset at half start.
#pragma once

#include "param/player_type.h"
#include "param/server_param.h"

namespace ss2d {

struct StaminaState {
    double stamina = 8000.0;
    double effort = 1.0;
    double recovery = 1.0;
    double capacity = 130600.0;  // remaining stamina_capacity
};

class StaminaModel {
  public:
    StaminaModel() : StaminaModel(ServerParam{}, PlayerType::makeDefault(ServerParam{})) {}
    StaminaModel(const ServerParam& sp, const PlayerType& type);

    double staminaMax() const { return stamina_max_; }
    double extraStamina() const { return extra_stamina_; }
    double staminaIncMax() const { return inc_max_; }
    double effortMax() const { return effort_max_; }
    double effortMin() const { return effort_min_; }

    // State at kick-off of a normal half (Player::recoverAll).
    StaminaState initial() const;

    // Step 1: take `need` (>= 0) from the stamina; returns what was actually
    // consumed (at most stamina + extra_stamina; the stamina floor is 0).
    double consume(StaminaState& s, double need) const;
    // Most a single dash may consume: stamina + extra_stamina.
    double available(const StaminaState& s) const { return s.stamina + extra_stamina_; }
    // Step 3, exactly as the server does it.
    void recover(StaminaState& s) const;
    // Stamina recover() would add for this state (ignores the threshold updates).
    double recoveryGain(const StaminaState& s) const;

    // One cycle consuming `need` stamina (a dash's need, see
    // PlayerModel::dashStaminaNeed) followed by the recovery.
    StaminaState afterCycle(const StaminaState& s, double need) const {
        StaminaState r = s;
        consume(r, need);
        recover(r);
        return r;
    }
    // n cycles each consuming `need`.
    StaminaState afterCycles(const StaminaState& s, double need, int n) const;
    // How many consecutive cycles consuming `need` keep the stamina (after the
    // recovery) >= threshold; stops counting at max_cycles.
    int cyclesAbove(const StaminaState& s, double need, double threshold, int max_cycles) const;
    // Largest need per cycle that the recovery fully replaces (no net loss):
    // recovery * stamina_inc_max, limited by the remaining capacity.
    double sustainableNeed(const StaminaState& s) const;

  private:
    double stamina_max_;
    double extra_stamina_;
    double inc_max_;
    double effort_max_;
    double effort_min_;
    double effort_dec_thr_;
    double effort_dec_;
    double effort_inc_thr_;
    double effort_inc_;
    double recover_dec_thr_;
    double recover_dec_;
    double recover_min_;
    double capacity_init_;  // server stamina_capacity; < 0 means unlimited
};

}  // namespace ss2d
