// All heterogeneous player types of the current match, indexed by id.
//
// Until the server's "(player_type ...)" messages arrive every slot holds the
// default type (built from the server parameters), so lookups always succeed
// for ids in range.
#pragma once

#include <vector>

#include "param/player_type.h"
#include "param/server_param.h"

namespace ss2d {

class PlayerTypes {
  public:
    static constexpr int kDefaultCount = 18;  // player::player_types in rcssserver 19
    static constexpr int kMaxCount = 1000;    // sanity bound for a received player_types

    explicit PlayerTypes(const ServerParam& sp = ServerParam{});

    // Every slot back to the default type built from `sp`, none marked received.
    void reset(const ServerParam& sp);
    // Changes the number of types (player_param's player_types). New slots get the
    // default type; existing ones are kept. False (and no change) if count is
    // outside [1, kMaxCount].
    bool resize(int count, const ServerParam& sp);

    // Stores `type` under type.id. False (and no change) if the id is out of range.
    bool set(const PlayerType& type);
    // nullptr if the id is out of range.
    const PlayerType* get(int id) const;
    // Whether set() has stored a type for this id since the last reset.
    bool received(int id) const;

    int size() const { return static_cast<int>(types_.size()); }

  private:
    bool inRange(int id) const { return id >= 0 && id < size(); }

    std::vector<PlayerType> types_;
    std::vector<bool> received_;
};

}  // namespace ss2d
