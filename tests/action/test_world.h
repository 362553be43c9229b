// Worlds for the skill tests: a WorldModel fed one fullstate (trusted as the truth), so self,
// ball and players are exactly what the test says. Side left: the team frame is the server's.
#pragma once

#include <vector>

#include "action/action_effector.h"
#include "geom/vector2d.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d::test {

struct ScenePlayer {
    Vector2D pos;
    Vector2D vel;
    double body = 0.0;
    bool goalie = false;
};

struct Scene {
    Vector2D self_pos;
    Vector2D self_vel;
    double body = 0.0;  // degrees, absolute
    double neck = 0.0;
    bool goalie = false;
    Vector2D ball;
    Vector2D ball_vel;
    std::vector<ScenePlayer> opponents;
    std::vector<ScenePlayer> teammates;
    std::vector<ScenePlayer> unknown;  // team and number unknown (Side::Neutral)
    PlayMode mode = PlayMode::PlayOn;
    double stamina = 8000.0;
    int time = 10;
};

inline WorldModel makeWorld(const Scene& s) {
    WorldModel wm;
    wm.configure("us", s.goalie, true);
    wm.setSelf(Side::Left, s.goalie ? 1 : 5, s.goalie);
    wm.game().side = Side::Left;
    wm.game().unum = s.goalie ? 1 : 5;
    wm.game().mode = s.mode;
    SenseBodyMessage sb;
    sb.time = s.time;
    sb.stamina = s.stamina;
    sb.effort = 1.0;
    sb.head_angle = s.neck;
    wm.game().advanceClock(s.time);
    wm.onSenseBody(sb);
    FullStateMessage fs;
    fs.time = s.time;
    fs.ball_x = s.ball.x;
    fs.ball_y = s.ball.y;
    fs.ball_vx = s.ball_vel.x;
    fs.ball_vy = s.ball_vel.y;
    FullStatePlayer me;
    me.side = Side::Left;
    me.unum = s.goalie ? 1 : 5;
    me.goalie = s.goalie;
    me.x = s.self_pos.x;
    me.y = s.self_pos.y;
    me.vx = s.self_vel.x;
    me.vy = s.self_vel.y;
    me.body = s.body;
    me.neck = s.neck;
    fs.players.push_back(me);
    int unum = 1;
    for (const ScenePlayer& o : s.opponents) {
        FullStatePlayer p;
        p.side = Side::Right;
        p.unum = unum++;
        p.goalie = o.goalie;
        p.x = o.pos.x;
        p.y = o.pos.y;
        p.vx = o.vel.x;
        p.vy = o.vel.y;
        p.body = o.body;
        fs.players.push_back(p);
    }
    unum = 6;
    for (const ScenePlayer& o : s.teammates) {
        FullStatePlayer p;
        p.side = Side::Left;
        p.unum = unum++;
        p.goalie = o.goalie;
        p.x = o.pos.x;
        p.y = o.pos.y;
        p.vx = o.vel.x;
        p.vy = o.vel.y;
        p.body = o.body;
        fs.players.push_back(p);
    }
    for (const ScenePlayer& o : s.unknown) {
        FullStatePlayer p;
        p.side = Side::Neutral;
        p.unum = 0;
        p.x = o.pos.x;
        p.y = o.pos.y;
        fs.players.push_back(p);
    }
    wm.onFullState(fs);
    return wm;
}

// One noise-free cycle: what the skill commanded, applied by the action effector.
inline Scene step(const Scene& s, const CommandBuffer& commands) {
    const WorldModel wm = makeWorld(s);
    const EffectPrediction e = predictEffect(wm, commands);
    Scene n = s;
    n.self_pos = e.self.pos;
    n.self_vel = e.self.vel;
    n.body = e.self.body.degree();
    n.neck = e.self.neck;
    n.stamina = e.self.stamina;
    n.ball = e.ball.pos;
    n.ball_vel = e.ball.vel;
    n.time = s.time + 1;
    for (ScenePlayer& o : n.opponents) {
        o.pos += o.vel;
        o.vel *= 0.4;
    }
    return n;
}

}  // namespace ss2d::test
