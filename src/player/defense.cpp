#include "defense.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

std::optional<BlockPlan> planBlock(const ServerParam& sp, const Vector2D& start, int start_cycle,
                                   const Vector2D& goal, const std::vector<Blocker>& blockers,
                                   int horizon, double dribble_speed) {
    const Vector2D to_goal = goal - start;
    if (to_goal.r() < 1e-6) return std::nullopt;
    const Vector2D dir = to_goal / to_goal.r();
    std::vector<DashDistanceTable> tables;
    tables.reserve(blockers.size());
    for (const Blocker& b : blockers) tables.push_back(b.type->dashDistanceTable(sp));
    for (int k = 0; k <= horizon; ++k) {
        const double along = std::min(to_goal.r(), dribble_speed * k);
        const Vector2D p = start + dir * along;
        const int arrival = start_cycle + k;
        std::optional<BlockPlan> best;
        for (std::size_t i = 0; i < blockers.size(); ++i) {
            const Blocker& b = blockers[i];
            const double dist = b.pos.dist(p) - b.type->kickableArea(sp);
            const int reach =
                dist <= 0.0 ? 0 : tables[i].cyclesToCover(dist) + (dist > 1.0 ? 1 : 0);
            // He must be there no later than the dribbler.
            if (reach > arrival) continue;
            if (!best || reach < best->cycle || (reach == best->cycle && b.unum < best->unum)) {
                best = BlockPlan{b.unum, p, reach};
            }
        }
        if (best) return best;
    }
    return std::nullopt;
}

std::vector<Blocker> fieldBlockers(const WorldModel& wm) {
    const GameState& g = wm.game();
    auto typeOf = [&](int id) {
        const PlayerType* t = g.player_types.get(id < 0 ? 0 : id);
        return t ? t : g.player_types.get(0);
    };
    std::vector<Blocker> out;
    if (!wm.self().goalie) out.push_back({wm.self().unum, wm.self().pos, typeOf(wm.self().type)});
    for (const PlayerObject* p : wm.teammates()) {
        if (p->goalie || p->unum == 0 || p->pos_count > 5) continue;
        out.push_back({p->unum, p->pos, typeOf(p->type)});
    }
    return out;
}

std::optional<Vector2D> markSpot(const WorldModel& wm, const Vector2D& home, double radius) {
    const Vector2D goal(-ServerParam::PITCH_HALF_LENGTH, 0.0);
    const PlayerObject* target = nullptr;
    double best = radius;
    for (const PlayerObject* o : wm.opponents()) {
        if (o->pos_count > 5 || o->goalie) continue;
        const double d = o->pos.dist(home);
        if (d < best) {
            best = d;
            target = o;
        }
    }
    if (!target) return std::nullopt;
    // Between him and our goal, a step and a half away: first to a pass toward goal.
    const Vector2D to_goal = goal - target->pos;
    return target->pos + to_goal * (1.5 / std::max(1.5, to_goal.r()));
}

}  // namespace ss2d
