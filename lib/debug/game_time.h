#pragma once

#include <ostream>

namespace ss2d {

// Simulation time as rcssserver counts it: the cycle, and how many cycles the clock has been
// stopped at that cycle (set plays stop the clock; the server still steps the world).
struct GameTime {
    int cycle = -1;
    int stopped = 0;

    constexpr bool operator==(const GameTime& o) const {
        return cycle == o.cycle && stopped == o.stopped;
    }
    constexpr bool operator!=(const GameTime& o) const { return !(*this == o); }
    constexpr bool operator<(const GameTime& o) const {
        return cycle < o.cycle || (cycle == o.cycle && stopped < o.stopped);
    }
};

inline std::ostream& operator<<(std::ostream& os, const GameTime& t) {
    return os << t.cycle << ',' << t.stopped;
}

}  // namespace ss2d
