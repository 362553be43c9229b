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
    s.ours.push_back({wm.self().unum, wm.self().pos, typeOf(wm.self().type), wm.self().goalie, 0});
    for (const PlayerObject* p : wm.teammates()) {
        if (p->unum == 0 || p->pos_count > max_pos_count) continue;
        s.ours.push_back({p->unum, p->pos, typeOf(p->type), p->goalie, p->pos_count});
    }
    for (const PlayerObject* p : wm.opponents()) {
        if (p->pos_count > max_pos_count) continue;
        s.theirs.push_back({p->unum, p->pos, typeOf(p->type), p->goalie, p->pos_count});
    }
    return s;
}

}  // namespace ss2d::chain
