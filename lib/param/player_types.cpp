#include "param/player_types.h"

namespace ss2d {

PlayerTypes::PlayerTypes(const ServerParam& sp)
    : types_(static_cast<std::size_t>(kDefaultCount)),
      received_(static_cast<std::size_t>(kDefaultCount), false) {
    reset(sp);
}

void PlayerTypes::reset(const ServerParam& sp) {
    const PlayerType def = PlayerType::makeDefault(sp);
    for (std::size_t i = 0; i < types_.size(); ++i) {
        types_[i] = def;
        types_[i].id = static_cast<int>(i);
        received_[i] = false;
    }
}

bool PlayerTypes::resize(int count, const ServerParam& sp) {
    if (count < 1 || count > kMaxCount) return false;
    const std::size_t old_size = types_.size();
    const std::size_t new_size = static_cast<std::size_t>(count);
    types_.resize(new_size);
    received_.resize(new_size, false);
    if (new_size > old_size) {
        const PlayerType def = PlayerType::makeDefault(sp);
        for (std::size_t i = old_size; i < new_size; ++i) {
            types_[i] = def;
            types_[i].id = static_cast<int>(i);
        }
    }
    return true;
}

bool PlayerTypes::set(const PlayerType& type) {
    if (!inRange(type.id)) return false;
    const auto i = static_cast<std::size_t>(type.id);
    types_[i] = type;
    received_[i] = true;
    return true;
}

const PlayerType* PlayerTypes::get(int id) const {
    if (!inRange(id)) return nullptr;
    return &types_[static_cast<std::size_t>(id)];
}

bool PlayerTypes::received(int id) const {
    return inRange(id) && received_[static_cast<std::size_t>(id)];
}

}  // namespace ss2d
