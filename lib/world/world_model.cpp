#include "world/world_model.h"

#include <algorithm>
#include <cmath>

#include "comm/say_codec.h"
#include "geom/angle_deg.h"
#include "physics/kick_model.h"
#include "physics/stamina_model.h"
#include "protocol/markers.h"
#include "protocol/overloaded.h"
#include "world/observation.h"

namespace ss2d {

namespace {

constexpr double kDirSd = 1.0 / std::sqrt(12.0);  // a rounded direction, in degrees
constexpr int kForget = 1000;
// Players keep running: an unseen player goes on with his last step for this many cycles.
constexpr int kStepCycles = 10;
// An unseen player is forgotten after this many cycles, and left out of the intercept table
// after kInterceptMaxPosCount (where he may have gone by then decides nothing).
constexpr int kForgetPlayerCycles = 30;
constexpr int kInterceptMaxPosCount = 10;
// How long a player tracked through sights without a number keeps the one last seen.
constexpr int kUnumMemory = 30;
// A heard player without a tracked number takes over an unnamed track this near.
constexpr double kHeardMatchDist = 3.0;

// The middle of the values the server truncates (toward zero) to the integer `v`.
double untruncate(double v) {
    return v > 0.0 ? v + 0.5 : v < 0.0 ? v - 0.5 : 0.0;
}

// Whether `p` lies within `half_deg` of the direction `head_deg` seen from `from`.
bool withinCone(const Vector2D& from, double head_deg, double half_deg, const Vector2D& p) {
    return std::fabs(AngleDeg::normalize((p - from).th().degree() - head_deg)) < half_deg;
}

bool ballPlacedAtCentre(PlayMode m) {
    return m == PlayMode::BeforeKickOff || m == PlayMode::KickOffLeft ||
           m == PlayMode::KickOffRight || m == PlayMode::GoalLeft || m == PlayMode::GoalRight;
}

}  // namespace

std::optional<FullstateUse> parseFullstateUse(std::string_view name) {
    if (name == "none") return FullstateUse::None;
    if (name == "all") return FullstateUse::All;
    if (name == "players") return FullstateUse::Players;
    if (name == "seen") return FullstateUse::Seen;
    if (name == "shared") return FullstateUse::Shared;
    if (name == "shared-ball") return FullstateUse::SharedAtBall;
    if (name == "ball") return FullstateUse::Ball;
    if (name == "opponents") return FullstateUse::Opponents;
    if (name == "teammates") return FullstateUse::Teammates;
    return std::nullopt;
}

double SelfObject::head() const {
    return AngleDeg::normalize(body + neck);
}

WorldModel::WorldModel() {
    dir_count_.fill(kForget);
}

void WorldModel::configure(const std::string& team_name, bool goalie, bool trust_fullstate) {
    game_.team_name = team_name;
    self_.goalie = goalie;
    fullstate_use_ = trust_fullstate ? FullstateUse::All : FullstateUse::None;
}

void WorldModel::handle(const PlayerMessage& message) {
    std::visit(Overloaded{
                   [&](const InitMessage& m) {
                       game_.side = m.side;
                       game_.unum = m.unum;
                       if (m.mode) game_.mode = *m.mode;
                       setSelf(m.side, m.unum, self_.goalie);
                   },
                   [&](const ReconnectMessage& m) {
                       game_.side = m.side;
                       if (m.mode) game_.mode = *m.mode;
                       setSelf(m.side, game_.unum, self_.goalie);
                   },
                   [&](const ServerParamMessage& m) { game_.server_param.apply(m.values); },
                   [&](const PlayerParamMessage& m) { game_.player_param.apply(m.values); },
                   [&](const PlayerTypeMessage& m) { game_.applyPlayerType(m); },
                   [&](const SenseBodyMessage& m) {
                       game_.advanceClock(m.time);
                       onSenseBody(m);
                   },
                   [&](const SeeMessage& m) { onSee(m); },
                   [&](const HearMessage& m) {
                       if (m.source == HearSource::Referee) {
                           game_.applyReferee(m.event, m.play_mode, m.event_side, m.event_number);
                       }
                       onHear(m);
                   },
                   [&](const FullStateMessage& m) { onFullState(m); },
                   [&](const ChangePlayerTypeMessage& m) { onChangePlayerType(m); },
                   [&](const ScoreMessage& m) {
                       game_.our_score = m.our;
                       game_.their_score = m.opp;
                   },
                   [&](const auto&) {},
               },
               message);
}

void WorldModel::setSelf(Side side, int unum, bool goalie) {
    self_.side = side;
    self_.unum = unum;
    self_.goalie = goalie;
}

Vector2D WorldModel::toTeamFrame(const Vector2D& global) const {
    return self_.side == Side::Right ? Vector2D(-global.x, -global.y) : global;
}

double WorldModel::toTeamFrameDir(double global_deg) const {
    return self_.side == Side::Right ? AngleDeg::normalize(global_deg + 180.0) : global_deg;
}

const PlayerType& WorldModel::selfType() const {
    const PlayerType* t = game_.player_types.get(self_.type);
    return t ? *t : *game_.player_types.get(0);
}

void WorldModel::onSenseBody(const SenseBodyMessage& m) {
    const ServerParam& sp = game_.server_param;
    const PlayerType& type = selfType();
    ball_filter_.configure(sp.ball_decay, sp.ball_rand);
    // The see of this cycle came first and has already moved the world one step.
    const bool already_stepped = m.time == stepped_by_see_;

    // Which of last cycle's commands did the server carry out? Its counters tell.
    const bool kicked = m.kick_count > last_counts_[0] && last_kick_;
    const bool dashed = m.dash_count > last_counts_[1] && last_dash_;
    const bool turned = m.turn_count > last_counts_[2] && last_turn_;
    const bool moved = m.move_count > last_counts_[3] && last_move_;
    last_counts_[0] = m.kick_count;
    last_counts_[1] = m.dash_count;
    last_counts_[2] = m.turn_count;
    last_counts_[3] = m.move_count;
    (void)dashed;  // its effect arrives through the measured velocity

    // --- Self ---
    const double prev_speed = self_.speed;
    double turn = 0.0, turn_err = 0.0;
    if (turned) {
        turn = type.effectiveTurn(last_turn_->moment, prev_speed);
        turn_err = std::fabs(turn) * sp.player_rand + 0.1;
    }
    self_.body = AngleDeg::normalize(self_.body + turn);
    // The server truncates the neck angle to whole degrees (toward zero). turn_neck has no
    // noise, so the neck we commanded is exact: keep it while it agrees with the report.
    double neck = self_.neck;
    if (m.turn_neck_count > last_turn_neck_count_ && last_turn_neck_) {
        neck = std::clamp(
            neck + std::clamp(last_turn_neck_->moment, sp.minneckmoment, sp.maxneckmoment),
            sp.minneckang, sp.maxneckang);
    }
    last_turn_neck_count_ = m.turn_neck_count;
    self_.neck = std::trunc(neck) == m.head_angle ? neck : untruncate(m.head_angle);
    self_.speed = m.speed_amount;
    self_.vel =
        Vector2D::polar2vector(m.speed_amount, AngleDeg(self_.head() + untruncate(m.speed_dir)));
    // The reported velocity is after this step's decay: the step itself was vel / decay.
    const Vector2D step = self_.vel / type.player_decay;
    const bool collided = m.collision_ball || m.collision_player || m.collision_post;
    // Quantisation of speed (0.01) and direction (1 degree), scaled by 1/decay.
    const double step_err =
        (0.006 + m.speed_amount * 0.009) / type.player_decay + (collided ? 0.3 : 0.0);
    if (moved) {
        self_.pos = Vector2D(last_move_->x, last_move_->y);  // move takes our own frame
        localizer_.setPose(
            self_.side == Side::Right ? Vector2D(-self_.pos.x, -self_.pos.y) : self_.pos,
            AngleDeg::normalize(self_.body + (self_.side == Side::Right ? 180.0 : 0.0)), 0.02);
    } else if (!already_stepped) {
        self_.pos += step;
        const Vector2D global_step = self_.side == Side::Right ? Vector2D(-step.x, -step.y) : step;
        localizer_.predict(global_step, step_err, turn, turn_err);
    }
    self_.pos_error = std::min(1e3, self_.pos_error + step_err);
    self_.body_error = std::min(180.0, self_.body_error + turn_err);
    // sense_body reports stamina, effort and capacity; recovery is not sent, so it follows the
    // stamina model: it only falls, when stamina drops below recover_dec_thr of the maximum.
    {
        const StaminaModel stamina_model(sp, type);
        StaminaState s{m.stamina, m.effort, self_.recovery, m.capacity.value_or(self_.capacity)};
        const double before = s.recovery;
        stamina_model.recover(s);
        self_.recovery = std::min(before, s.recovery);
    }
    self_.stamina = m.stamina;
    self_.effort = m.effort;
    if (m.capacity) self_.capacity = *m.capacity;
    self_.view_width = m.view_width;
    self_.view_quality = m.view_quality;
    self_.arm = m.arm;
    self_.tackle_expires = m.tackle_expires;
    self_.card = m.card;
    self_.collision_ball = m.collision_ball;
    self_.collision_player = m.collision_player;
    self_.collision_post = m.collision_post;
    self_.foul_charged = m.foul_charged;
    self_.focus_side = m.focus_side;
    self_.focus_unum = m.focus_unum;
    if (self_.catch_ban > 0) --self_.catch_ban;

    // --- Ball ---
    if (already_stepped) {
        // predicted when the see came
    } else if (ballPlacedAtCentre(game_.mode)) {
        ball_filter_.reset({0.0, 0.0}, 1e-4, {0.0, 0.0}, 1e-6);
        ball_.pos_count = std::min(ball_.pos_count, 0);
    } else if (const auto spot = refereeBallSpot(); spot && game_.mode != last_mode_) {
        // The referee puts the ball on a known spot for corners and goal kicks.
        ball_filter_.reset(*spot, 0.01, {0.0, 0.0}, 1e-6);
    } else if (game_.mode != PlayMode::PlayOn && ball_filter_.valid()) {
        // Set plays: the ball lies still where the referee put it.
        ball_filter_.reset(ball_filter_.pos(), std::pow(ball_filter_.posStdDev(), 2), {0.0, 0.0},
                           1e-6);
    } else if (kicked && ball_filter_.valid()) {
        // Our kick, through the one kick model: rate from the ball's distance and angle.
        const KickModel kick(sp, type);
        const Vector2D kicker = self_.pos - step;
        const AngleDeg body_then(AngleDeg::normalize(self_.body - turn));
        const double rate = kick.kickRate(kicker, body_then, ball_filter_.pos());
        const Vector2D a = kick.accel(last_kick_->power, last_kick_->dir, body_then, rate);
        const double noise = kick.noiseMax(last_kick_->power, kicker, body_then, ball_filter_.pos(),
                                           ball_filter_.vel());
        ball_filter_.predict(a, noise * noise / 2.0 + 0.0025);
    } else {
        ball_filter_.predict();
    }
    if (m.collision_ball && ball_filter_.valid()) {
        // The server bounces the ball back off a player: we only know it is near us.
        ball_filter_.reset(ball_filter_.pos(), 0.25, ball_filter_.vel() * -0.1, 0.04);
    }
    if (!already_stepped) {
        ++ball_.pos_count;
        ++ball_.vel_count;
        ++ball_.seen_count;
        ++self_.pos_count;
    }

    if (!already_stepped) stepPlayers();
    last_mode_ = game_.mode;

    last_kick_.reset();
    last_dash_.reset();
    last_turn_.reset();
    last_move_.reset();
    last_tackle_.reset();
    last_catch_.reset();
    last_turn_neck_.reset();
    last_sense_time_ = m.time;

    if (ball_filter_.valid()) {
        ball_.pos = ball_filter_.pos();
        ball_.vel = ball_filter_.vel();
        ball_.dist_from_self = ball_.pos.dist(self_.pos);
    }
    updateLines();
}

std::optional<Vector2D> WorldModel::refereeBallSpot() const {
    const ServerParam& sp = game_.server_param;
    const PlayMode m = game_.mode;
    const bool ours = playModeSide(m) == self_.side;
    // Which side of the field: where the ball was last believed to be.
    const double y_sign = ball_filter_.valid() && ball_filter_.pos().y < 0.0 ? -1.0 : 1.0;
    if (m == PlayMode::CornerKickLeft || m == PlayMode::CornerKickRight) {
        const double x = (ours ? 1.0 : -1.0) * (ServerParam::PITCH_HALF_LENGTH - sp.ckick_margin);
        return Vector2D(x, y_sign * (ServerParam::PITCH_HALF_WIDTH - sp.ckick_margin));
    }
    if (m == PlayMode::GoalKickLeft || m == PlayMode::GoalKickRight) {
        const double x = (ours ? -1.0 : 1.0) * ServerParam::GOAL_AREA_X;
        return Vector2D(x, y_sign * ServerParam::GOAL_AREA_HALF_WIDTH);
    }
    return std::nullopt;
}

void WorldModel::onHeardBall(const Vector2D& pos, const Vector2D& vel, int age) {
    // A teammate's report beats our own only when ours is older.
    if (ball_.pos_count <= age && ball_filter_.valid()) return;
    BallState s{pos, vel};
    const BallModel model(game_.server_param);
    for (int i = 0; i < age; ++i) s = model.step(s);
    ball_filter_.reset(s.pos, 0.25 + 0.1 * age, s.vel, 0.01 + 0.01 * age);
    ball_.pos = s.pos;
    ball_.vel = s.vel;
    ball_.pos_count = age;
    ball_.vel_count = age;
    ball_.dist_from_self = ball_.pos.dist(self_.pos);
}

void WorldModel::onHeardPlayer(Side side, int unum, const Vector2D& pos, int age) {
    if (unum < 1 || unum > 11 || (side == self_.side && unum == self_.unum)) return;
    const double var = 0.25 + 0.1 * age;
    PlayerObject* track = nullptr;
    for (PlayerObject& p : players_) {
        if (p.side == side && p.unum == unum) track = &p;
    }
    if (!track) {
        // A player we follow without his number (or his team) may be this one.
        double best = kHeardMatchDist;
        for (PlayerObject& p : players_) {
            if (p.unum != 0 || (p.side != side && p.side != Side::Neutral)) continue;
            const double d = p.pos.dist(pos);
            if (d < best) {
                best = d;
                track = &p;
            }
        }
    }
    if (!track) {
        players_.emplace_back();
        track = &players_.back();
        track->pos_count = kForget;
    }
    if (track->pos_count <= age) return;  // ours is fresher
    track->side = side;
    track->unum = unum;
    track->unum_count = age;
    // A position without a velocity: the old one belongs to an older place.
    if (track->pos.dist(pos) > 1.0) track->vel = Vector2D(0.0, 0.0);
    track->pos = pos;
    track->pos_count = age;
    track->pos_var = var;
}

void WorldModel::stepUnseen(PlayerObject& p, double decay) {
    if (p.pos_count < kStepCycles) p.pos += p.vel / decay;
    ++p.pos_count;
    ++p.vel_count;
    ++p.body_count;
    ++p.unum_count;
    p.pos_var += 0.8 + p.vel.r2();
}

void WorldModel::stepPlayers() {
    // Carried by their last step (players decay their velocity by player_decay each step).
    const double decay = selfType().player_decay;
    for (PlayerObject& p : players_) stepUnseen(p, decay);
    dir_count_.age(kForget);
    players_.erase(
        std::remove_if(players_.begin(), players_.end(),
                       [](const PlayerObject& p) { return p.pos_count > kForgetPlayerCycles; }),
        players_.end());
}

void WorldModel::stepAheadOfSenseBody() {
    // A see for a cycle whose sense_body has not come yet: move everything one step on what we
    // know (our last velocity, no command effects), loosely; the sense_body will not step again.
    const double decay = selfType().player_decay;
    const Vector2D step = self_.vel / decay;
    self_.pos += step;
    const Vector2D global_step = self_.side == Side::Right ? Vector2D(-step.x, -step.y) : step;
    localizer_.predict(global_step, 0.7, 0.0, 5.0);
    ++self_.pos_count;
    ball_filter_.predict();
    ++ball_.pos_count;
    ++ball_.vel_count;
    ++ball_.seen_count;
    stepPlayers();
}

void WorldModel::onCommandsSent(const std::vector<PlayerCommand>& commands) {
    for (const PlayerCommand& c : commands) {
        if (const auto* d = std::get_if<DashCommand>(&c)) last_dash_ = *d;
        if (const auto* t = std::get_if<TurnCommand>(&c)) last_turn_ = *t;
        if (const auto* k = std::get_if<KickCommand>(&c)) last_kick_ = *k;
        if (const auto* mv = std::get_if<MoveCommand>(&c)) last_move_ = *mv;
        if (const auto* tk = std::get_if<TackleCommand>(&c)) last_tackle_ = *tk;
        if (const auto* tn = std::get_if<TurnNeckCommand>(&c)) last_turn_neck_ = *tn;
        if (const auto* ct = std::get_if<CatchCommand>(&c)) {
            last_catch_ = *ct;
            self_.catch_ban = game_.server_param.catch_ban_cycle;
        }
    }
}

void WorldModel::onSee(const SeeMessage& m) {
    last_see_time_ = m.time;
    if (last_sense_time_ >= 0 && m.time > last_sense_time_ && m.time != stepped_by_see_) {
        stepAheadOfSenseBody();
        stepped_by_see_ = m.time;
    }
    updateSelfFromSight(m);
    markSeenDirections();
    updateBallFromSight(m);
    updatePlayersFromSight(m);
    removeGhosts(m);
    updateLines();
}

void WorldModel::updateSelfFromSight(const SeeMessage& m) {
    const ServerParam& sp = game_.server_param;
    std::vector<LandmarkSighting> landmarks;
    landmarks.reserve(m.flags.size());
    for (const SeenFlag& f : m.flags) {
        if (f.id < 0 || !f.has_dist) continue;
        const Marker& mk = markers()[static_cast<std::size_t>(f.id)];
        landmarks.push_back({{mk.x, mk.y}, seenDistanceRange(f.dist, sp.quantize_step_l), f.dir});
    }
    std::optional<LineSighting> line;
    for (const SeenLine& l : m.lines) {
        // Two lines are seen only from outside the field; the nearer one is enough.
        if (!line) line = LineSighting{l.which, l.dir};
    }
    if (!localizer_.update(landmarks, line, self_.neck)) return;
    self_.pos = toTeamFrame(localizer_.position());
    self_.body = toTeamFrameDir(localizer_.bodyDir());
    self_.pos_error = localizer_.positionSpread();
    self_.body_error = localizer_.bodySpread();
    self_.pos_count = 0;
}

void WorldModel::updateBallFromSight(const SeeMessage& m) {
    if (!m.ball || !m.ball->has_dist) return;
    const ServerParam& sp = game_.server_param;
    const SeenBall& b = *m.ball;
    const Interval range = seenDistanceRange(b.dist, sp.quantize_step);
    const double dist = range.mid();
    const double dir = AngleDeg::normalize(self_.head() + b.dir);
    const Vector2D unit = Vector2D::polar2vector(1.0, AngleDeg(dir));
    BallFilter::Observation obs;
    obs.pos = self_.pos + unit * dist;
    const double self_sd = std::min(self_.pos_error, 1.0) * 0.5 + 0.02;
    obs.pos_cov = sightCovariance(dist, uniformStdDev(range), dir, kDirSd, self_sd);
    if (b.dist_change && b.dir_change) {
        // Radial speed comes as dist * round0.02(radial / dist); angular speed to 0.1 degree.
        const Vector2D perp(-unit.y, unit.x);
        const double radial = *b.dist_change;
        const double tangential = *b.dir_change * M_PI / 180.0 * dist;
        obs.has_vel = true;
        obs.vel = self_.vel + unit * radial + perp * tangential;
        const double radial_sd = 0.02 * dist / std::sqrt(12.0) + std::fabs(radial) * 0.05;
        const double tang_sd =
            0.1 / std::sqrt(12.0) * M_PI / 180.0 * dist + std::fabs(tangential) * 0.05;
        Eigen::Matrix2d R;
        R << unit.x, perp.x, unit.y, perp.y;
        Eigen::Matrix2d D = Eigen::Matrix2d::Zero();
        D(0, 0) = radial_sd * radial_sd + 1e-4;
        D(1, 1) = tang_sd * tang_sd + 1e-4;
        obs.vel_cov = R * D * R.transpose();
    }
    ball_filter_.update(obs);
    ball_.pos = ball_filter_.pos();
    ball_.vel = ball_filter_.vel();
    ball_.pos_count = 0;
    ball_.seen_count = 0;
    if (obs.has_vel) ball_.vel_count = 0;
    ball_.dist_from_self = ball_.pos.dist(self_.pos);
}

void WorldModel::updatePlayersFromSight(const SeeMessage& m) {
    const ServerParam& sp = game_.server_param;
    struct Sight {
        const SeenPlayer* seen;
        Vector2D pos;
        Vector2D unit;
        double dist;
        double var;
        Side side;
        int unum;
    };
    std::vector<Sight> sights;
    for (const SeenPlayer& s : m.players) {
        if (!s.has_dist) continue;
        const Interval range = seenDistanceRange(s.dist, sp.quantize_step);
        const double dist = range.mid();
        const double dir = AngleDeg::normalize(self_.head() + s.dir);
        const Vector2D unit = Vector2D::polar2vector(1.0, AngleDeg(dir));
        Side side = Side::Neutral;
        if (s.team) {
            side = *s.team == game_.team_name
                       ? self_.side
                       : (self_.side == Side::Left ? Side::Right : Side::Left);
        }
        sights.push_back(
            {&s, self_.pos + unit * dist, unit, dist,
             std::pow(uniformStdDev(range), 2) + std::pow(dist * kDirSd * M_PI / 180.0, 2) + 0.01,
             side, s.unum.value_or(0)});
    }

    // Assign sights to tracked players, cheapest pairs first: a named match (same side and
    // number) is certain; otherwise the distance from the prediction, within how far the
    // player could have gone since we last saw him, in units of that reach.
    struct Pair {
        double cost;
        std::size_t sight, tracked;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < sights.size(); ++i) {
        const Sight& s = sights[i];
        for (std::size_t j = 0; j < players_.size(); ++j) {
            const PlayerObject& p = players_[j];
            if (s.side != Side::Neutral && p.side != Side::Neutral && p.side != s.side) continue;
            if (s.unum != 0 && p.unum != 0 && p.unum != s.unum) continue;
            const double d = p.pos.dist(s.pos);
            if (s.unum != 0 && p.unum == s.unum && p.side == s.side) {
                pairs.push_back({-1.0, i, j});
                continue;
            }
            const double reach =
                1.0 + 0.7 * std::min(p.pos_count, 15) + 2.5 * std::sqrt(s.var + p.pos_var);
            if (d > reach) continue;
            pairs.push_back({d / reach, i, j});
        }
    }
    std::sort(pairs.begin(), pairs.end(),
              [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    std::vector<int> assigned(sights.size(), -1);
    std::vector<bool> taken(players_.size(), false);
    for (const Pair& pr : pairs) {
        if (assigned[pr.sight] >= 0 || taken[pr.tracked]) continue;
        assigned[pr.sight] = static_cast<int>(pr.tracked);
        taken[pr.tracked] = true;
    }

    for (std::size_t i = 0; i < sights.size(); ++i) {
        const Sight& s = sights[i];
        if (assigned[i] < 0) {
            PlayerObject fresh;
            fresh.pos = s.pos;
            fresh.pos_var = s.var;
            fresh.pos_count = 1;  // marks "new" for the blend below
            players_.push_back(fresh);
            assigned[i] = static_cast<int>(players_.size()) - 1;
        }
        PlayerObject& p = players_[static_cast<std::size_t>(assigned[i])];
        if (s.side != Side::Neutral) p.side = s.side;
        if (s.unum != 0) {
            p.unum = s.unum;
            p.unum_count = 0;
        } else if (p.unum != 0 && p.unum_count > kUnumMemory) {
            // Followed too long through sights without a number: in a crowd the track may
            // have jumped to another player, so the number is no longer known.
            p.unum = 0;
        }
        if (s.seen->goalie) p.goalie = true;

        // Blend the prediction with the sight by their variances.
        const Vector2D before = p.pos;
        const double w = p.pos_var / (p.pos_var + s.var);
        p.pos = before + (s.pos - before) * w;
        p.pos_var = (1.0 - w) * p.pos_var;
        if (s.seen->dist_change && s.seen->dir_change) {
            const Vector2D perp(-s.unit.y, s.unit.x);
            p.vel = self_.vel + s.unit * *s.seen->dist_change +
                    perp * (*s.seen->dir_change * M_PI / 180.0 * s.dist);
            p.vel_count = 0;
        } else if (p.pos_count > 0 && p.pos_count <= 2) {
            // No velocity in the sight: none rather than one from successive positions, whose
            // noise is larger than a player's step (and exact velocities are worth little:
            // fullstate players without them or bodies held helios-base to 3.7 goals, with 2.0).
            p.vel = Vector2D(0.0, 0.0);
        }
        if (s.seen->body_dir) {
            p.body = AngleDeg::normalize(self_.head() + *s.seen->body_dir);
            p.body_count = 0;
        }
        if (s.seen->head_dir && s.seen->body_dir) {
            p.neck = AngleDeg::normalize(*s.seen->head_dir - *s.seen->body_dir);
        }
        if (s.seen->point_dir) p.point_dir = AngleDeg::normalize(self_.head() + *s.seen->point_dir);
        p.tackling = s.seen->tackling;
        p.kicking = s.seen->kicking;
        p.pos_count = 0;
        p.dist_from_self = p.pos.dist(self_.pos);
    }
}

void WorldModel::markSeenDirections() {
    const double half = visibleHalfAngle(self_.view_width);
    for (int i = 0; i < kDirSectors; ++i) {
        const double centre = DirCounts::sectorCentre(i);
        // Wholly inside the cone: its centre half a sector from the edge.
        if (std::fabs(AngleDeg::normalize(centre - self_.head())) <= half - kDirSectorDeg * 0.5) {
            dir_count_[i] = 0;
        }
    }
}

bool WorldModel::inViewCone(const Vector2D& p, double margin_deg) const {
    return withinCone(self_.pos, self_.head(), visibleHalfAngle(self_.view_width) - margin_deg, p);
}

void WorldModel::removeGhosts(const SeeMessage& m) {
    (void)m;
    // A player we believe stands well inside our view and within sight range, but was not in
    // this see, is not there.
    players_.erase(std::remove_if(players_.begin(), players_.end(),
                                  [&](const PlayerObject& p) {
                                      if (p.pos_count == 0) return false;
                                      const double d = p.pos.dist(self_.pos);
                                      const double slack = std::sqrt(p.pos_var) * 2.0 + 1.0;
                                      if (d < 2.0) return true;  // felt within visible_distance
                                      return d < 40.0 &&
                                             inViewCone(p.pos, 5.0 + AngleDeg::rad2deg(
                                                                         slack / std::max(d, 1.0)));
                                  }),
                   players_.end());
}

const InterceptTable& WorldModel::intercept() const {
    if (intercept_generation_ == generation_) return intercept_;
    const ServerParam& sp = game_.server_param;
    std::vector<Interceptor> who;
    who.reserve(players_.size() + 1);
    Interceptor me;
    me.id = -1;
    me.pos = self_.pos;
    me.vel = self_.vel;
    me.body = self_.body;
    me.type = &selfType();
    me.control_radius = me.type->kickableArea(sp);
    who.push_back(me);
    for (std::size_t i = 0; i < players_.size(); ++i) {
        const PlayerObject& p = players_[i];
        if (p.pos_count > kInterceptMaxPosCount) continue;
        Interceptor o;
        o.id = static_cast<int>(i);
        o.pos = p.pos;
        o.vel = p.vel;
        if (p.body && p.body_count <= 2) o.body = p.body;
        o.type = game_.player_types.get(p.type < 0 ? 0 : p.type);
        if (!o.type) o.type = game_.player_types.get(0);
        o.control_radius = o.type->kickableArea(sp);
        o.pos_count = p.pos_count;
        who.push_back(o);
    }
    intercept_.compute(sp, ball_.pos, ball_.vel, who);
    intercept_generation_ = generation_;
    return intercept_;
}

int WorldModel::selfInterceptCycle() const {
    const auto* r = intercept().fastest([](int id) { return id == -1; });
    return r ? r->cycle : 1000;
}

const InterceptResult* WorldModel::fastestTeammate() const {
    return intercept().fastest([this](int id) {
        return id >= 0 && players_[static_cast<std::size_t>(id)].side == self_.side;
    });
}

const InterceptResult* WorldModel::fastestOpponent() const {
    return intercept().fastest([this](int id) {
        return id >= 0 && players_[static_cast<std::size_t>(id)].side != self_.side &&
               players_[static_cast<std::size_t>(id)].side != Side::Neutral;
    });
}

void WorldModel::updateLines() {
    ++generation_;
    applyTeammateTypes();  // a track may have been given his number since
    std::vector<double> opp_x, our_x;
    for (const PlayerObject& p : players_) {
        if (p.pos_count > 30) continue;
        if (p.side == self_.side)
            our_x.push_back(p.pos.x);
        else if (p.side != Side::Neutral)
            opp_x.push_back(p.pos.x);
    }
    our_x.push_back(self_.pos.x);
    std::sort(opp_x.begin(), opp_x.end(), std::greater<double>());
    std::sort(our_x.begin(), our_x.end());
    const double ball_x = ball_.known() ? ball_.pos.x : 0.0;
    const double second_opp = opp_x.size() >= 2 ? opp_x[1] : (opp_x.empty() ? 0.0 : opp_x[0]);
    offside_line_x_ = std::max({0.0, second_opp, ball_x});
    const double second_our = our_x.size() >= 2 ? our_x[1] : our_x[0];
    our_defence_line_x_ = std::min({0.0, second_our, ball_x});
    for (PlayerObject& p : players_) {
        p.dist_from_self = p.pos.dist(self_.pos);
        p.dist_from_ball = ball_.known() ? p.pos.dist(ball_.pos) : 1e3;
    }
}

void WorldModel::onHear(const HearMessage& m) {
    if (m.source == HearSource::Teammate && m.unum && m.has_text) {
        onTeammateSaid(*m.unum, m.dir.value_or(0.0), m.text);
    }
}

void WorldModel::onTeammateSaid(int unum, double dir, std::string_view text) {
    (void)dir;
    if (unum < 1 || unum > 11) return;
    const auto items = comm::decode(text);
    if (!items) return;  // not our format, or garbled
    // Said last cycle, heard now: every fact is one cycle older than the sender's knowledge.
    const Side theirs = self_.side == Side::Left ? Side::Right : Side::Left;
    for (const comm::Item& item : *items) {
        std::visit(Overloaded{
                       [&](const comm::BallItem& b) { onHeardBall(b.pos, b.vel, b.age + 1); },
                       [&](const comm::PlayerItem& p) {
                           if (self_.side == Side::Neutral) return;
                           onHeardPlayer(p.ours ? self_.side : theirs, p.unum, p.pos, p.age + 1);
                       },
                       [&](const comm::PassItem& p) {
                           heard_pass_ = HeardPass{unum, p.receiver, p.target, game_.time};
                       },
                       [&](const comm::StaminaItem& s) {
                           teammate_stamina_[static_cast<std::size_t>(unum)] =
                               s.fraction * game_.server_param.stamina_max;
                       },
                   },
                   item);
    }
}

double WorldModel::teammateStamina(int unum) const {
    if (unum < 1 || unum > 11) return -1.0;
    return teammate_stamina_[static_cast<std::size_t>(unum)];
}

void WorldModel::onChangePlayerType(const ChangePlayerTypeMessage& m) {
    // With a type it is one of ours (an opponent's change names no type).
    if (!m.type || m.unum < 1 || m.unum > 11) return;
    if (m.unum == self_.unum) self_.type = *m.type;
    teammate_types_[static_cast<std::size_t>(m.unum)] = *m.type;
    applyTeammateTypes();
}

void WorldModel::applyTeammateTypes() {
    for (PlayerObject& p : players_) {
        if (p.side != self_.side || p.unum < 1 || p.unum > 11) continue;
        const int t = teammate_types_[static_cast<std::size_t>(p.unum)];
        if (t >= 0) p.type = t;
    }
}

bool WorldModel::inSightOfTeam(const FullStateMessage& m, const FullStatePlayer& who,
                               bool teammates_too) const {
    const Vector2D pos = toTeamFrame({who.x, who.y});
    const double near = game_.server_param.visible_distance;
    if (pos.dist(self_.pos) < near || inViewCone(pos, 0.0)) return true;
    if (!teammates_too) return false;
    for (const FullStatePlayer& mate : m.players) {
        if (mate.side != self_.side || mate.unum == self_.unum || &mate == &who) continue;
        const Vector2D at = toTeamFrame({mate.x, mate.y});
        if (at.dist(pos) < near || withinCone(at, toTeamFrameDir(mate.body) + mate.neck,
                                              visibleHalfAngle(ViewWidth::Normal), pos)) {
            return true;
        }
    }
    return false;
}

void WorldModel::onFullState(const FullStateMessage& m) {
    if (fullstate_use_ == FullstateUse::None) return;
    // The server's truth: taken as is (for debugging and for training without noise), or only
    // a part of it (the players, one side of them, the ball), to measure what exact knowledge
    // of that part is worth.
    const bool all = fullstate_use_ == FullstateUse::All;
    if (all) dir_count_.fill(0);  // every direction known, as if looked at this cycle
    if (all || fullstate_use_ == FullstateUse::Ball) {
        ball_filter_.reset(toTeamFrame({m.ball_x, m.ball_y}), 1e-6,
                           toTeamFrame({m.ball_vx, m.ball_vy}), 1e-6);
        ball_.pos = ball_filter_.pos();
        ball_.vel = ball_filter_.vel();
        ball_.pos_count = ball_.vel_count = ball_.seen_count = 0;
    }
    if (fullstate_use_ == FullstateUse::Ball) {
        ball_.dist_from_self = ball_.pos.dist(self_.pos);
        updateLines();
        return;
    }
    // Opponents / Teammates: that side exact, the other as our senses have it (tracks whose
    // side we do not know go with the opponents: most of them are far, and not ours to pass to).
    const bool opponents_only = fullstate_use_ == FullstateUse::Opponents;
    const bool teammates_only = fullstate_use_ == FullstateUse::Teammates;
    std::vector<PlayerObject> sensed;
    if (opponents_only || teammates_only) {
        for (const PlayerObject& p : players_) {
            if ((p.side == self_.side) == opponents_only) sensed.push_back(p);
        }
    }
    players_.clear();
    const double decay = selfType().player_decay;
    // SharedAtBall: the ball (from our own senses) near enough to be ours to play.
    const bool team_sight = fullstate_use_ == FullstateUse::Shared ||
                            (fullstate_use_ == FullstateUse::SharedAtBall && ball_.known() &&
                             ball_.pos.dist(self_.pos) < kAtBallDist);
    for (const FullStatePlayer& fp : m.players) {
        const Vector2D pos = toTeamFrame({fp.x, fp.y});
        const Vector2D vel = toTeamFrame({fp.vx, fp.vy});
        const double body = toTeamFrameDir(fp.body);
        if (fp.side == self_.side && fp.unum == self_.unum) {
            if (!all) continue;  // self from our own senses
            self_.pos = pos;
            self_.vel = vel;
            self_.body = body;
            self_.pos_count = 0;
            self_.pos_error = 0.0;
            self_.body_error = 0.0;
            localizer_.setPose(Vector2D(fp.x, fp.y), fp.body, 0.001);
            continue;
        }
        PlayerObject p;
        p.side = fp.side;
        p.unum = fp.unum;
        p.goalie = fp.goalie;
        p.type = fp.type;
        p.pos = pos;
        p.vel = vel;
        p.body = body;
        p.neck = fp.neck;
        p.pos_count = p.vel_count = p.body_count = p.unum_count = 0;
        p.pos_var = 0.0;
        if (fullstate_use_ == FullstateUse::Seen || fullstate_use_ == FullstateUse::Shared ||
            fullstate_use_ == FullstateUse::SharedAtBall) {
            // Perfect sight with the coverage we (or the team) have: the truth as of the last
            // cycle he was in view, carried on as an unseen player is.
            if (fp.unum < 1 || fp.unum > 11 || fp.side == Side::Neutral) continue;
            auto& memory =
                fullstate_memory_[fp.side == Side::Left ? 0 : 1][static_cast<std::size_t>(fp.unum)];
            if (inSightOfTeam(m, fp, team_sight)) {
                memory = p;
            } else if (memory) {
                stepUnseen(*memory, decay);
            }
            if (memory && memory->pos_count <= kForgetPlayerCycles) players_.push_back(*memory);
            continue;
        }
        if ((opponents_only && fp.side == self_.side) ||
            (teammates_only && fp.side != self_.side)) {
            continue;
        }
        players_.push_back(p);
    }
    players_.insert(players_.end(), sensed.begin(), sensed.end());
    updateLines();
}

std::vector<const PlayerObject*> WorldModel::teammates() const {
    std::vector<const PlayerObject*> out;
    for (const PlayerObject& p : players_)
        if (p.side == self_.side) out.push_back(&p);
    return out;
}

std::vector<const PlayerObject*> WorldModel::opponents() const {
    std::vector<const PlayerObject*> out;
    for (const PlayerObject& p : players_) {
        if (p.side != self_.side && p.side != Side::Neutral) out.push_back(&p);
    }
    return out;
}

bool WorldModel::selfKickable() const {
    return ball_.known() && ball_.dist_from_self < selfType().kickableArea(game_.server_param);
}

bool WorldModel::selfCatchable() const {
    if (!self_.goalie || self_.catch_ban > 0 || !ball_.known()) return false;
    return ball_.dist_from_self < selfType().reliableCatchableArea(game_.server_param);
}

bool WorldModel::selfTackleable() const {
    if (!ball_.known() || self_.tackle_expires > 0) return false;
    const Vector2D rel = (ball_.pos - self_.pos).rotatedVector(AngleDeg(-self_.body));
    const ServerParam& sp = game_.server_param;
    return rel.x <= sp.tackle_dist && rel.x >= -sp.tackle_back_dist &&
           std::fabs(rel.y) <= sp.tackle_width * 0.5;
}

bool WorldModel::kickableBy(const PlayerObject& p) const {
    if (!ball_.known()) return false;
    const PlayerType* t = game_.player_types.get(p.type < 0 ? 0 : p.type);
    return p.pos.dist(ball_.pos) < (t ? t->kickableArea(game_.server_param) : 1.085);
}

}  // namespace ss2d
