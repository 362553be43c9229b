#include "chain_action/state_builder.h"

#include <algorithm>

#include "physics/kick_model.h"

namespace ss2d::chain {

bool oneKickPressed(const WorldModel& wm) {
    for (const PlayerObject* p : wm.opponents()) {
        if (p->pos_count <= 3 && p->dist_from_ball < kOneKickPressDist) return true;
    }
    for (const PlayerObject& p : wm.players()) {
        if (p.side == Side::Neutral && p.pos_count <= 1 && p.dist_from_ball < kOneKickPressDist)
            return true;
    }
    return false;
}

Vector2D unseenGoaliePosition(const Vector2D& ball) {
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    const Vector2D to_ball = ball - goal;
    const double d = to_ball.r();
    if (d < 1e-6) return goal;
    return goal + to_ball * (std::min(kUnseenGoalieOut, 0.5 * d) / d);
}

const PlayerType* unknownOpponentType(const GameState& g) {
    const PlayerType* quick = g.player_types.get(0);
    for (int id = 0; id < g.player_types.size(); ++id) {
        const PlayerType* t = g.player_types.get(id);
        if (t && t->realSpeedMax(g.server_param) > quick->realSpeedMax(g.server_param)) quick = t;
    }
    return quick;
}

State rootState(const WorldModel& wm, int max_pos_count) {
    const GameState& g = wm.game();
    auto typeOf = [&](int id) {
        const PlayerType* t = g.player_types.get(id < 0 ? 0 : id);
        return t ? t : g.player_types.get(0);
    };
    const PlayerType* quick = unknownOpponentType(g);
    auto opponentType = [&](int id) { return id >= 0 ? typeOf(id) : quick; };
    State s;
    s.ball = wm.ball().pos;
    s.holder = wm.self().unum;
    s.offside_x = wm.offsideLineX();
    // Pressed, the execution allows a single kick; else a faster pass takes more. Either way
    // the planner needs what one kick can do from here.
    s.one_kick = oneKickPressed(wm);
    if (wm.selfKickable()) {
        s.kick_speed_known = true;
        const KickModel km(g.server_param, *typeOf(wm.self().type));
        const double rate = km.kickRate(wm.self().pos, AngleDeg(wm.self().body), wm.ball().pos);
        for (int i = 0; i < 36; ++i) {
            const auto v = km.maxSpeedToward(wm.ball().vel, AngleDeg(-180.0 + 10.0 * i), rate);
            s.one_kick_speed[static_cast<std::size_t>(i)] = v ? *v : 0.0;
        }
    }
    s.view_known = true;
    s.dir_unseen = wm.dirCounts();
    s.ours.push_back({wm.self().unum, wm.self().pos, typeOf(wm.self().type), wm.self().goalie, 0,
                      wm.self().body, wm.self().vel});
    for (const PlayerObject* p : wm.teammates()) {
        if (p->unum == 0 || p->pos_count > max_pos_count) continue;
        Player mate{p->unum, p->pos, typeOf(p->type), p->goalie, p->pos_count, std::nullopt, {}};
        if (p->body && p->body_count <= 3) mate.body = *p->body;
        if (p->vel_count <= 3) mate.vel = p->vel;
        s.ours.push_back(mate);
    }
    // Every opponent the model still carries (it forgets them after 30 cycles unseen), not
    // only the recently seen: one left out was a free way through for every plan.
    for (const PlayerObject* p : wm.opponents()) {
        s.theirs.push_back(
            {p->unum, p->pos, opponentType(p->type), p->goalie, p->pos_count, std::nullopt, {}});
    }
    const bool goalie_known =
        std::any_of(s.theirs.begin(), s.theirs.end(), [](const Player& o) { return o.goalie; });
    if (!goalie_known) {
        s.theirs.push_back({0,
                            unseenGoaliePosition(s.ball),
                            opponentType(0),
                            true,
                            max_pos_count,
                            std::nullopt,
                            {}});
    }
    for (const PlayerObject& p : wm.players()) {
        if (p.side != Side::Neutral || p.pos_count > kUnknownMaxCount ||
            p.dist_from_ball > kUnknownNearBall) {
            continue;
        }
        s.theirs.push_back({0, p.pos, quick, false, p.pos_count, std::nullopt, {}});
    }
    return s;
}

State teammateRootState(const WorldModel& wm, int holder, const Vector2D& ball) {
    State s = rootState(wm);
    s.holder = holder;
    s.ball = ball;
    s.one_kick = false;
    s.kick_speed_known = false;
    s.view_known = false;
    return s;
}

}  // namespace ss2d::chain
