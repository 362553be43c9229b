#include "world/coach_world.h"

#include <cmath>

#include "comm/say_codec.h"
#include "geom/angle_deg.h"
#include "protocol/overloaded.h"

namespace ss2d {

void CoachWorld::inferOpponentType(Player& p) {
    // A running player's after-decay speed tops out at realSpeedMax * decay, a number each
    // type has its own of; take the type whose top fits the fastest sight best (not below it).
    double best_gap = 1e9;
    int best = -1;
    for (int id = 0; id < game_.player_types.size(); ++id) {
        const PlayerType* t = game_.player_types.get(id);
        const double top = t->realSpeedMax(game_.server_param) * t->player_decay;
        const double gap = top - p.max_speed_seen;
        if (gap < -0.02) continue;  // he ran faster than this type can
        if (gap < best_gap) {
            best_gap = gap;
            best = id;
        }
    }
    // Only a player seen near his top speed tells his type.
    if (best >= 0 && best_gap < 0.03) {
        p.type = best;
        p.type_known = true;
    }
}

void CoachWorld::handle(const CoachMessage& message) {
    std::visit(Overloaded{
                   [&](const CoachInitMessage& m) { game_.side = m.side; },
                   [&](const ServerParamMessage& m) { game_.server_param.apply(m.values); },
                   [&](const PlayerParamMessage& m) { game_.player_param.apply(m.values); },
                   [&](const PlayerTypeMessage& m) { game_.applyPlayerType(m); },
                   [&](const SeeGlobalMessage& m) {
                       game_.advanceClock(m.time);
                       if (m.ball) {
                           ball_pos_ = frame(m.ball->x, m.ball->y);
                           ball_vel_ = frame(m.ball->vx, m.ball->vy);
                       }
                       for (const GlobalPlayer& gp : m.players) {
                           if (gp.unum < 1 || gp.unum > 11) continue;
                           const bool ours = gp.team == game_.team_name;
                           if (!ours) their_name_ = gp.team;
                           Player& p =
                               (ours ? ours_ : theirs_)[static_cast<std::size_t>(gp.unum - 1)];
                           p.seen = true;
                           p.goalie = gp.goalie;
                           p.pos = frame(gp.x, gp.y);
                           p.vel = frame(gp.vx, gp.vy);
                           p.body = game_.side == Side::Right ? AngleDeg::normalize(gp.body + 180.0)
                                                              : gp.body;
                           p.neck = gp.neck;
                           p.kicking = gp.kicking;
                           p.tackling = gp.tackling;
                           p.card = gp.card;
                           p.max_speed_seen = std::max(p.max_speed_seen, p.vel.r());
                           if (!ours && !p.type_known) inferOpponentType(p);
                       }
                   },
                   [&](const ChangePlayerTypeMessage& m) {
                       if (m.unum < 1 || m.unum > 11) return;
                       if (m.type) {
                           ours_[static_cast<std::size_t>(m.unum - 1)].type = *m.type;
                       } else {
                           // An opponent changed: forget what we knew, watch him run again.
                           Player& p = theirs_[static_cast<std::size_t>(m.unum - 1)];
                           p.type_known = false;
                           p.max_speed_seen = 0.0;
                       }
                   },
                   [&](const OkMessage& m) {
                       // (ok change_player_type UNUM TYPE): our own change went through.
                       if (m.command == "change_player_type" && m.args.size() >= 2) {
                           const int unum = std::atoi(m.args[0].c_str());
                           const int type = std::atoi(m.args[1].c_str());
                           if (unum >= 1 && unum <= 11)
                               ours_[static_cast<std::size_t>(unum - 1)].type = type;
                       }
                   },
                   [&](const CoachHearMessage& m) {
                       if (m.source == CoachHearSource::Referee) {
                           game_.applyReferee(m.event, m.play_mode, m.event_side, m.event_number);
                       } else if (m.source == CoachHearSource::Player && m.unum >= 1 &&
                                  m.unum <= 11 && m.team == game_.team_name) {
                           // Our players' say messages (lib/comm); anything else is noise.
                           if (const auto items = comm::decode(m.text)) {
                               for (const comm::Item& item : *items) {
                                   if (const auto* st = std::get_if<comm::StaminaItem>(&item)) {
                                       heard_stamina_[static_cast<std::size_t>(m.unum - 1)] =
                                           HeardStamina{st->fraction, m.time};
                                   }
                               }
                           }
                       }
                   },
                   [&](const auto&) {},
               },
               message);
}

}  // namespace ss2d
