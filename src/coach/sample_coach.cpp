#include "sample_coach.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "protocol/command.h"

namespace ss2d {

std::array<int, 12> SampleCoach::assignTypes(const PlayerTypes& types, const ServerParam& sp,
                                             const PlayerParam& pp) {
    std::array<int, 12> out{};
    out.fill(0);
    // Faster first; among equals, the one that tires less.
    std::vector<int> ids(static_cast<std::size_t>(std::max(0, types.size() - 1)));
    std::iota(ids.begin(), ids.end(), 1);
    auto score = [&](int id) {
        const PlayerType* t = types.get(id);
        return t->realSpeedMax(sp) + 0.002 * (t->stamina_inc_max - 45.0);
    };
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return score(a) > score(b); });
    const double default_score = score(0);
    std::map<int, int> used;
    std::size_t next = 0;
    for (int unum : kPriority) {
        while (next < ids.size() && used[ids[next]] >= pp.pt_max) ++next;
        if (next >= ids.size() || score(ids[next]) <= default_score) break;
        out[static_cast<std::size_t>(unum)] = ids[next];
        ++used[ids[next]];
    }
    return out;
}

void SampleCoach::decide(std::vector<std::string>& commands) {
    const GameState& g = game();
    if (!types_assigned_ && g.mode == PlayMode::BeforeKickOff && g.player_types.received(1)) {
        const auto plan = assignTypes(g.player_types, g.server_param, g.player_param);
        for (int unum = 2; unum <= 11; ++unum) {
            if (plan[static_cast<std::size_t>(unum)] != 0) {
                commands.push_back(
                    command::changePlayerType(unum, plan[static_cast<std::size_t>(unum)]));
            }
        }
        types_assigned_ = true;
        debugLog().text(DebugLog::kTeam, "assigned " + std::to_string(commands.size()) + " types");
    }
}

}  // namespace ss2d
