#include "chain_action/state_builder.h"

namespace ss2d::chain {

State rootState(const WorldModel& wm, int max_pos_count) {
    const GameState& g = wm.game();
    auto typeOf = [&](int id) {
        const PlayerType* t = g.player_types.get(id < 0 ? 0 : id);
        return t ? t : g.player_types.get(0);
    };
    State s;
    s.ball = wm.ball().pos;
    s.holder = wm.self().unum;
    s.offside_x = wm.offsideLineX();
    s.ours.push_back({wm.self().unum, wm.self().pos, typeOf(wm.self().type), wm.self().goalie, 0,
                      wm.self().body, wm.self().vel});
    for (const PlayerObject* p : wm.teammates()) {
        if (p->unum == 0 || p->pos_count > max_pos_count) continue;
        Player mate{p->unum, p->pos, typeOf(p->type), p->goalie, p->pos_count, std::nullopt, {}};
        if (p->body && p->body_count <= 3) mate.body = *p->body;
        if (p->vel_count <= 3) mate.vel = p->vel;
        s.ours.push_back(mate);
    }
    for (const PlayerObject* p : wm.opponents()) {
        if (p->pos_count > max_pos_count) continue;
        s.theirs.push_back(
            {p->unum, p->pos, typeOf(p->type), p->goalie, p->pos_count, std::nullopt, {}});
    }
    return s;
}

}  // namespace ss2d::chain
