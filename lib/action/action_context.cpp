#include "action/action_context.h"

namespace ss2d {

namespace {
constexpr int kThreatMaxAge = 5;
}  // namespace

const PlayerType& selfPlayerType(const WorldModel& world) {
    const PlayerTypes& types = world.game().player_types;
    if (const PlayerType* t = types.get(world.self().type)) return *t;
    return *types.get(0);
}

PlayerState selfState(const WorldModel& world) {
    const SelfObject& s = world.self();
    PlayerState p;
    p.pos = s.pos;
    p.vel = s.vel;
    p.body = AngleDeg(s.body);
    p.neck = s.neck;
    p.stamina = s.stamina;
    p.effort = s.effort;
    p.recovery = s.recovery;
    p.capacity = s.capacity;
    return p;
}

ActionContext::ActionContext(const WorldModel& world)
    : ActionContext(world.game().server_param, selfPlayerType(world), selfState(world),
                    BallState{world.ball().pos, world.ball().vel}) {
    const ServerParam& sp = world.game().server_param;
    for (const PlayerObject* o : world.opponents()) {
        if (o->pos_count > kThreatMaxAge) continue;
        const PlayerType* t = world.game().player_types.get(o->type < 0 ? 0 : o->type);
        const PlayerType& ot = t ? *t : type_;
        Threat th;
        th.pos = o->pos + o->vel;
        th.radius = ot.kickableArea(sp);
        // Unseen for a while: he may be a little further on.
        th.step = ot.dashAccelMax(sp);
        th.radius += th.step * std::min(o->pos_count, 2);
        if (o->goalie) th.radius = std::max(th.radius, ot.reliableCatchableArea(sp));
        threats_.push_back(th);
    }
    dir_count_ = world.dirCounts();
}

ActionContext::ActionContext(const ServerParam& sp, const PlayerType& type, const PlayerState& self,
                             const BallState& ball)
    : sp_(&sp), type_(type), player_(sp, type), kick_(sp, type), self_(self), ball_(ball) {}

}  // namespace ss2d
