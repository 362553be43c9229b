// What every skill needs about self, built once per decision from the world model: the
// parameters, our player type, the physics models for it, and self and ball as physics states.
// Everything is in our team's frame (we attack +x), like the world model.
#pragma once

#include <vector>

#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/ball_model.h"
#include "physics/kick_model.h"
#include "physics/player_model.h"
#include "world/world_model.h"

namespace ss2d {

// An opponent as the kick skills see him: where he will be and how far he reaches.
struct Threat {
    Vector2D pos;           // predicted position next cycle
    double radius = 1.085;  // kickable area of his type
    double step = 0.6;      // how much further he may get each cycle (his dash accel)
};

class ActionContext {
  public:
    // `world` must outlive the context (it keeps a reference to the parameters).
    explicit ActionContext(const WorldModel& world);
    // For tests: explicit parameters and states.
    ActionContext(const ServerParam& sp, const PlayerType& type, const PlayerState& self,
                  const BallState& ball);

    const ServerParam& sp() const { return *sp_; }
    const PlayerType& type() const { return type_; }
    const PlayerModel& player() const { return player_; }
    const KickModel& kick() const { return kick_; }
    const BallModel& ballModel() const { return kick_.ball(); }
    const PlayerState& self() const { return self_; }
    const BallState& ball() const { return ball_; }
    double kickableArea() const { return kick_.kickableArea(); }
    bool kickable() const { return kick_.isKickable(self_.pos, ball_.pos); }
    // Kick rate for the ball where it is now.
    double kickRate() const { return kick_.kickRate(self_.pos, self_.body, ball_.pos); }

    // Opponents known well enough to matter (seen within the last few cycles).
    const std::vector<Threat>& threats() const { return threats_; }
    // Cycles since each direction was last in our view cone, as the world model counts them
    // (all 0 for a context built without a world).
    const DirCounts& dirCounts() const { return dir_count_; }
    int dirCount(double dir_deg) const { return dir_count_.at(dir_deg); }
    void setThreats(std::vector<Threat> t) { threats_ = std::move(t); }
    void setDirCounts(const DirCounts& c) { dir_count_ = c; }

  private:
    const ServerParam* sp_;
    PlayerType type_;
    PlayerModel player_;
    KickModel kick_;
    PlayerState self_;
    BallState ball_;
    std::vector<Threat> threats_;
    DirCounts dir_count_;
};

// Our player type as the world model knows it (type 0 if unknown).
const PlayerType& selfPlayerType(const WorldModel& world);
// Self as a physics state (pos, vel, body, neck, stamina).
PlayerState selfState(const WorldModel& world);

}  // namespace ss2d
