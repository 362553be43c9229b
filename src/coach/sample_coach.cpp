#include "sample_coach.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "protocol/command.h"
#include "team_graphic.h"

namespace ss2d {

namespace {
// Whether one more player may wear type `id` when `wearing` already do (or have used it): the
// server's pt_max, which the default type escapes only with allow_mult_default_type.
bool typeHasRoom(int id, int wearing, const PlayerParam& pp) {
    return (id == 0 && pp.allow_mult_default_type) || wearing < pp.pt_max;
}
}  // namespace

std::array<int, 12> SampleCoach::assignTypes(const PlayerTypes& types, const ServerParam& sp,
                                             const PlayerParam& pp) {
    std::array<int, 12> out{};
    out.fill(0);
    // Faster first; among equals, the one that tires less. The default type is one of them:
    // without allow_mult_default_type it too is worn by at most pt_max players (at the first
    // kick-off the server gives each player the coach left alone the lowest type left, the
    // goalie first: Team::assignPlayerTypes()), so every field player gets the best type
    // left, not only those a type faster than the default is left for.
    std::vector<int> ids(static_cast<std::size_t>(std::max(0, types.size())));
    std::iota(ids.begin(), ids.end(), 0);
    auto score = [&](int id) {
        const PlayerType* t = types.get(id);
        return t ? t->realSpeedMax(sp) + 0.002 * (t->stamina_inc_max - 45.0) : -1.0;
    };
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return score(a) > score(b); });
    std::map<int, int> used;
    used[0] = 1;  // the goalie keeps the default type
    for (int unum : kPriority) {
        for (int id : ids) {
            if (score(id) < 0.0 || !typeHasRoom(id, used[id], pp)) continue;
            out[static_cast<std::size_t>(unum)] = id;
            ++used[id];
            break;
        }
    }
    return out;
}

std::vector<std::pair<int, int>> SampleCoach::typeChanges(std::array<int, 12> current,
                                                          const std::array<int, 12>& plan,
                                                          int type_count, const PlayerParam& pp) {
    // Before kick-off the server refuses a type that pt_max teammates already wear, so the
    // changes go in an order where each type is free when asked for; a ring of players who
    // want each other's types is broken by parking one of them on a type nobody wants.
    std::map<int, int> held;
    for (int u = 1; u <= 11; ++u) ++held[current[static_cast<std::size_t>(u)]];
    auto room = [&](int id) { return typeHasRoom(id, held[id], pp); };
    auto move = [&](int u, int id, std::vector<std::pair<int, int>>& out) {
        int& now = current[static_cast<std::size_t>(u)];
        --held[now];
        ++held[id];
        now = id;
        out.emplace_back(u, id);
    };
    std::vector<std::pair<int, int>> out;
    std::vector<int> pending;
    for (int u = 1; u <= 11; ++u) {
        if (plan[static_cast<std::size_t>(u)] != current[static_cast<std::size_t>(u)])
            pending.push_back(u);
    }
    while (!pending.empty()) {
        auto it = std::find_if(pending.begin(), pending.end(),
                               [&](int u) { return room(plan[static_cast<std::size_t>(u)]); });
        if (it != pending.end()) {
            move(*it, plan[static_cast<std::size_t>(*it)], out);
            pending.erase(it);
            continue;
        }
        int park = -1;
        for (int id = 0; id < type_count && park < 0; ++id) {
            const bool wanted = std::any_of(pending.begin(), pending.end(), [&](int u) {
                return plan[static_cast<std::size_t>(u)] == id;
            });
            if (!wanted && room(id)) park = id;
        }
        if (park < 0) break;  // nowhere to park: the rest keep their types
        move(pending.front(), park, out);
    }
    return out;
}

std::optional<SampleCoach::Substitute> SampleCoach::chooseSubstitute(
    const CoachWorld& world, const std::array<int, 12>& fresh_since,
    const std::array<int, 64>& type_uses, int now) {
    const GameState& g = world.game();
    int tired = 0;
    double lowest = kTiredFraction;
    for (int unum = 2; unum <= 11; ++unum) {
        const auto heard = world.teammateStamina(unum);
        if (!heard || now - heard->time > kStaminaFreshness) continue;
        // Said before his substitution reached him (a say is heard a cycle later).
        if (heard->time <= fresh_since[static_cast<std::size_t>(unum)] + 2) continue;
        if (world.teammate(unum).goalie) continue;
        if (heard->fraction < lowest) {
            lowest = heard->fraction;
            tired = unum;
        }
    }
    if (tired == 0) return std::nullopt;
    auto usedUp = [&](int type) {
        return type < 0 || type >= static_cast<int>(type_uses.size()) ||
               !typeHasRoom(type, type_uses[static_cast<std::size_t>(type)], g.player_param);
    };
    const int own = world.teammate(tired).type;
    if (!usedUp(own)) return Substitute{tired, own};
    // Another type: unused for substitutions, and room for it on the field (fewer than
    // pt_max of ours wear it, or the default with allow_mult_default_type).
    int best = -1;
    for (int id = 0; id < g.player_types.size(); ++id) {
        if (usedUp(id)) continue;
        int on_field = 0;
        for (int u = 1; u <= 11; ++u) on_field += world.teammate(u).type == id ? 1 : 0;
        if (!typeHasRoom(id, on_field, g.player_param)) continue;
        if (best < 0 || g.player_types.get(id)->realSpeedMax(g.server_param) >
                            g.player_types.get(best)->realSpeedMax(g.server_param)) {
            best = id;
        }
    }
    if (best < 0) return std::nullopt;
    return Substitute{tired, best};
}

std::array<int, 12> SampleCoach::keepAbsentTypes(std::array<int, 12> plan,
                                                 const std::array<int, 12>& current,
                                                 const std::array<bool, 12>& here) {
    // The server refuses a change for a player not connected.
    for (std::size_t unum = 1; unum < plan.size(); ++unum) {
        if (!here[unum]) plan[unum] = current[unum];
    }
    return plan;
}

void SampleCoach::countKickOffTypes(const CoachWorld& world, std::array<int, 64>& used) {
    for (int unum = 1; unum <= 11; ++unum) {
        const int type = world.teammate(unum).type;
        if (type >= 0 && type < static_cast<int>(used.size())) {
            ++used[static_cast<std::size_t>(type)];
        }
    }
}

void SampleCoach::decide(std::vector<std::string>& commands) {
    const GameState& g = game();
    if (!kick_off_counted_ && g.mode != PlayMode::BeforeKickOff) {
        countKickOffTypes(world(), type_uses_);
        kick_off_counted_ = true;
    }
    if (!graphic_sent_ && config().use_team_graphic && g.mode == PlayMode::BeforeKickOff) {
        for (auto& c : teamGraphicCommands()) commands.push_back(std::move(c));
        graphic_sent_ = true;
    }
    // Substitutions: at a stoppage of normal time, one at a time.
    // half_time is in seconds; the clock counts simulator steps.
    const int normal_end = g.server_param.half_time * 1000 /
                           std::max(1, g.server_param.simulator_step) *
                           g.server_param.nr_normal_halfs;
    const bool stoppage = g.mode != PlayMode::PlayOn && g.mode != PlayMode::BeforeKickOff &&
                          g.mode != PlayMode::TimeOver;
    // Only late in the game: every half starts with full tanks, and a substitute is worth most
    // when the others run dry (the stamina capacity of the second half).
    if (stoppage && g.time.cycle >= normal_end * 7 / 10 && g.time.cycle < normal_end &&
        subs_ < g.player_param.subs_max && g.time.cycle - last_sub_cycle_ > 5) {
        if (const auto sub = chooseSubstitute(world(), fresh_since_, type_uses_, g.time.cycle)) {
            commands.push_back(command::changePlayerType(sub->unum, sub->type));
            ++subs_;
            last_sub_cycle_ = g.time.cycle;
            fresh_since_[static_cast<std::size_t>(sub->unum)] = g.time.cycle;
            if (sub->type >= 0 && sub->type < static_cast<int>(type_uses_.size())) {
                ++type_uses_[static_cast<std::size_t>(sub->type)];
            }
            debugLog().text(DebugLog::kTeam, "substitute " + std::to_string(sub->unum) + " type " +
                                                 std::to_string(sub->type));
        }
    }
    // Once the whole team is on the field, or after kTeamWaitCycles without it: a player who
    // connects later takes the lowest type left, whatever was planned for him.
    if (!types_assigned_ && g.mode == PlayMode::BeforeKickOff && g.player_types.received(1)) {
        ++team_wait_;
        std::array<bool, 12> here{};
        bool all_here = true;
        for (int unum = 1; unum <= 11; ++unum) {
            here[static_cast<std::size_t>(unum)] = world().teammate(unum).seen;
            all_here = all_here && world().teammate(unum).seen;
        }
        if (!all_here && team_wait_ < kTeamWaitCycles) return;
        std::array<int, 12> current{};
        for (int unum = 1; unum <= 11; ++unum)
            current[static_cast<std::size_t>(unum)] = world().teammate(unum).type;
        const auto plan = keepAbsentTypes(
            assignTypes(g.player_types, g.server_param, g.player_param), current, here);
        const auto changes = typeChanges(current, plan, g.player_types.size(), g.player_param);
        for (const auto& [unum, type] : changes) {
            commands.push_back(command::changePlayerType(unum, type));
        }
        types_assigned_ = true;
        debugLog().text(DebugLog::kTeam, "type changes " + std::to_string(changes.size()) +
                                             " after " + std::to_string(team_wait_) + " cycles" +
                                             (all_here ? "" : ", some missing"));
    }
}

}  // namespace ss2d
