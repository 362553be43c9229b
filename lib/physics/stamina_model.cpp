#include "physics/stamina_model.h"

#include <algorithm>

namespace ss2d {

StaminaModel::StaminaModel(const ServerParam& sp, const PlayerType& type)
    : stamina_max_(sp.stamina_max),
      extra_stamina_(type.extra_stamina),
      inc_max_(type.stamina_inc_max),
      effort_max_(type.effort_max),
      effort_min_(type.effort_min),
      effort_dec_thr_(sp.effort_dec_thr),
      effort_dec_(sp.effort_dec),
      effort_inc_thr_(sp.effort_inc_thr),
      effort_inc_(sp.effort_inc),
      recover_dec_thr_(sp.recover_dec_thr),
      recover_dec_(sp.recover_dec),
      recover_min_(sp.recover_min),
      capacity_init_(sp.stamina_capacity) {}

StaminaState StaminaModel::initial() const {
    return {stamina_max_, effort_max_, 1.0, capacity_init_};
}

double StaminaModel::consume(StaminaState& s, double need) const {
    if (!(need > 0.0)) return 0.0;
    const double used = std::min(need, available(s));
    s.stamina = std::max(0.0, s.stamina - used);
    return used;
}

double StaminaModel::recoveryGain(const StaminaState& s) const {
    double inc = std::min(s.recovery * inc_max_, stamina_max_ - s.stamina);
    if (capacity_init_ >= 0.0) inc = std::min(inc, s.capacity);
    return inc;
}

void StaminaModel::recover(StaminaState& s) const {
    // The three threshold rules all look at the stamina before this recovery.
    if (s.stamina <= recover_dec_thr_ * stamina_max_) {
        if (s.recovery > recover_min_) s.recovery -= recover_dec_;
        if (s.recovery < recover_min_) s.recovery = recover_min_;
    }
    if (s.stamina <= effort_dec_thr_ * stamina_max_) {
        if (s.effort > effort_min_) s.effort -= effort_dec_;
        if (s.effort < effort_min_) s.effort = effort_min_;
    }
    if (s.stamina >= effort_inc_thr_ * stamina_max_) {
        if (s.effort < effort_max_) {
            s.effort += effort_inc_;
            if (s.effort > effort_max_) s.effort = effort_max_;
        }
    }
    const double inc = recoveryGain(s);
    s.stamina = std::min(s.stamina + inc, stamina_max_);
    if (capacity_init_ >= 0.0) s.capacity = std::max(0.0, s.capacity - inc);
}

StaminaState StaminaModel::afterCycles(const StaminaState& s, double need, int n) const {
    StaminaState r = s;
    for (int i = 0; i < n; ++i) {
        consume(r, need);
        recover(r);
    }
    return r;
}

int StaminaModel::cyclesAbove(const StaminaState& s, double need, double threshold,
                              int max_cycles) const {
    StaminaState r = s;
    for (int i = 0; i < max_cycles; ++i) {
        consume(r, need);
        recover(r);
        if (r.stamina < threshold) return i;
    }
    return max_cycles;
}

double StaminaModel::sustainableNeed(const StaminaState& s) const {
    double inc = s.recovery * inc_max_;
    if (capacity_init_ >= 0.0) inc = std::min(inc, s.capacity);
    return std::max(0.0, inc);
}

}  // namespace ss2d
