// The parameters every benchmark plays with: rcssserver 19's defaults and the default player
// type, built once.
#pragma once

#include "param/player_type.h"
#include "param/server_param.h"

namespace ss2d::bench {

inline const ServerParam& sp() {
    static const ServerParam s{};
    return s;
}

inline const PlayerType& type() {
    static const PlayerType t = PlayerType::makeDefault(sp());
    return t;
}

}  // namespace ss2d::bench
