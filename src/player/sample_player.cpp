#include "sample_player.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "action/action.h"
#include "chain_action/state_builder.h"
#include "comm/say_codec.h"
#include "defense.h"
#include "geom/angle_deg.h"
#include "physics/catch_model.h"
#include "physics/tackle_model.h"
#include "protocol/command.h"
#include "unmark.h"

namespace ss2d {

std::vector<std::unique_ptr<chain::Generator>> SamplePlayer::restartGenerators() {
    // A restart is one touch: pass, shoot or clear, no dribble or hold.
    std::vector<std::unique_ptr<chain::Generator>> g;
    g.push_back(std::make_unique<chain::PassGenerator>());
    g.push_back(std::make_unique<chain::ShootGenerator>());
    g.push_back(std::make_unique<chain::ClearGenerator>());
    return g;
}

bool SamplePlayer::ourSetPlay() const {
    const PlayMode m = game().mode;
    if (m == PlayMode::PlayOn || m == PlayMode::BeforeKickOff) return false;
    return playModeSide(m) == game().side;
}

bool SamplePlayer::theirSetPlay() const {
    const PlayMode m = game().mode;
    if (m == PlayMode::PlayOn || m == PlayMode::BeforeKickOff) return false;
    const Side s = playModeSide(m);
    return s != Side::Neutral && s != game().side;
}

double SamplePlayer::nearestOpponentToBall() const {
    double best = 1e3;
    for (const PlayerObject* p : world().opponents()) {
        if (p->pos_count < 5) best = std::min(best, p->dist_from_ball);
    }
    return best;
}

void SamplePlayer::turn(double angle, CommandBuffer& commands) {
    // Relative turn; the skill allows for the inertia of our own player type.
    TurnToAngle{AngleDeg(world().self().body + angle), 0.5}.execute(world(), commands);
}

void SamplePlayer::scan(CommandBuffer& commands) {
    // Ball lost: widest view, and turn (body and neck) to sweep the field.
    if (world().self().view_width != ViewWidth::Wide) {
        commands.setView(command::changeView(ViewWidth::Wide));
    }
    turn(60.0, commands);
    NeckScan().execute(world(), commands);
}

void SamplePlayer::lookAtBall(CommandBuffer& commands) {
    if (!world().ball().known()) return;
    // View width by the ball's distance and the play, then a neck that keeps the ball in view
    // and looks at the stalest nearby players (aimed from this cycle's body command).
    if (look_point_) {
        // Looking before a kick (the ball at our feet is felt anyway): the narrow cone, so
        // the see comes next cycle.
        if (world().self().view_width != ViewWidth::Narrow) {
            commands.setView(command::changeView(ViewWidth::Narrow));
        }
        NeckToPoint{*look_point_}.execute(world(), commands);
        look_point_.reset();
        return;
    }
    ChangeView().execute(world(), commands);
    NeckBallAndPlayers().execute(world(), commands);
}

bool SamplePlayer::isDefender() const {
    return Strategy::isDefenderRole(strategy_.role(game().unum));
}

int SamplePlayer::unumOf(const InterceptResult& r) const {
    return world().players()[static_cast<std::size_t>(r.id)].unum;
}

double SamplePlayer::positioningPower(const Vector2D& target) {
    // A player can sustain a dash of about what his recovery gives back each cycle
    // (stamina_inc_max * recovery); the rest of the tank is for the moments that matter. Those
    // moments: the ball behind us or near our goal while it is theirs (get goal-side),
    // standing offside, and our attack upfield (Strategy::runsIntoAttack()). Below half a
    // tank we jog until it refills to 80% (hysteresis).
    const SelfObject& self = world().self();
    const ServerParam& sp = game().server_param;
    const double stamina = self.stamina / sp.stamina_max;
    if (stamina < 0.45) recovering_ = true;
    if (stamina > 0.8) recovering_ = false;
    const double inc = selfPlayerType(world()).stamina_inc_max * self.recovery;
    const BallObject& ball = world().ball();
    const bool their_ball = !Strategy::ourBall(world());
    const double behind = self.pos.x - target.x;  // > 0: we are upfield of our place
    const bool defender = isDefender();
    const bool goal_side_needed = their_ball && behind > 1.5 && ball.pos.x < self.pos.x + 3.0 &&
                                  (defender || ball.pos.x < -20.0);
    if (goal_side_needed) return sp.max_dash_power;
    if (!their_ball && self.pos.x > world().offsideLineX() + 0.5) return sp.max_dash_power;
    const double dist = self.pos.dist(target);
    if (Strategy::runsIntoAttack(strategy_.role(game().unum), !their_ball, ball.pos, self.pos,
                                 target, stamina)) {
        return sp.max_dash_power;
    }
    if (recovering_) return std::max(0.0, inc - 20.0);
    if (dist < 2.0) return std::min(inc, sp.max_dash_power);
    if (!their_ball && ball.pos.x > self.pos.x + 25.0)
        return std::min(inc * 1.1, sp.max_dash_power);
    return std::min(inc * (their_ball && defender ? 1.4 : 1.0), sp.max_dash_power);
}

void SamplePlayer::goTo(const Vector2D& target, double tolerance, double power,
                        CommandBuffer& commands) {
    GoToOptions o;
    o.tolerance = tolerance;
    o.max_power = power;
    // A back dash costs twice the stamina (the server charges -2 x power): only for a short
    // step or when it is worth it (sprinting), never for a long jog backward.
    o.back_dash =
        power >= game().server_param.max_dash_power || world().self().pos.dist(target) < 5.0;
    if (GoToPoint(target, o).execute(world(), commands)) return;
    // Arrived: face the ball only when the neck alone cannot keep it in view.
    if (world().ball().known()) {
        const SelfObject& self = world().self();
        const double to_ball =
            ((world().ball().pos - self.pos).th() - AngleDeg(self.body)).degree();
        if (std::fabs(to_ball) > 100.0) turn(to_ball, commands);
    }
}

bool SamplePlayer::restartLock() {
    // Whoever restarts play must not touch the ball again before another player has
    // (free_kick_fault). The ball within another player's reach (he has played it, or can),
    // or a new set play, lifts the lock; merely being nearer does not (a teammate nearer a
    // ball that rolls back to the taker has not touched it).
    if (set_play_kick_cycle_ < 0) return false;
    bool someone_touched = false;
    for (const PlayerObject& p : world().players()) {
        if (p.pos_count <= 1 && world().kickableBy(p)) someone_touched = true;
    }
    // A set play begun after our kick (not the same goal kick still running: the ball not yet
    // out of the area, where a kick after a dash is a fault too).
    const bool new_restart = game().mode != PlayMode::PlayOn && mode_since_ > set_play_kick_cycle_;
    if (someone_touched || new_restart || game().time.cycle - set_play_kick_cycle_ > 100) {
        set_play_kick_cycle_ = -1;
        return false;
    }
    return true;
}

const KickTable& SamplePlayer::kickTable() {
    const PlayerType& type = selfPlayerType(world());
    if (!kick_table_ || kick_table_->typeId() != type.id) {
        kick_table_ = std::make_unique<KickTable>(game().server_param, type);
    }
    return *kick_table_;
}

bool SamplePlayer::kickTowardGoal(CommandBuffer& commands) {
    if (!world().selfKickable() || world().ball().pos_count > 2) return false;
    if (restartLock()) return false;
    const bool set_play = game().mode != PlayMode::PlayOn;
    if (set_play) set_play_kick_cycle_ = game().time.cycle;
    const Vector2D goal(52.5, 0.0);
    const Vector2D from = world().ball().pos;
    const double dist_goal = from.dist(goal);
    // Shoot from close (as fast as the kick table allows); in play, dribble toward the goal;
    // at a restart (one touch only) push the ball forward 15 m.
    if (dist_goal < 25.0) {
        SmartKick shoot;
        shoot.table = &kickTable();
        shoot.target = Vector2D(52.5, std::clamp(from.y, -4.0, 4.0));
        shoot.speed = 3.0;
        if (shoot.execute(world(), commands)) return true;
    }
    if (!set_play) {
        Dribble d;
        d.table = &kickTable();
        d.target = from + (goal - from).setLength(std::min(dist_goal, 10.0));
        if (d.execute(world(), commands)) return true;
    }
    SmartKick pass;
    pass.table = &kickTable();
    pass.target = from + (goal - from).setLength(15.0);
    pass.speed = 1.6;
    pass.max_kicks = set_play ? 1 : 3;
    if (pass.execute(world(), commands)) return true;
    return ClearBall().execute(world(), commands);
}

bool SamplePlayer::execute(const chain::Action& a, CommandBuffer& commands, int max_kicks) {
    const bool set_play = game().mode != PlayMode::PlayOn;
    // An opponent about to reach the ball leaves time for one kick only.
    if (chain::oneKickPressed(world())) max_kicks = 1;
    switch (a.kind) {
        case chain::Kind::Pass:  // the chain::sendsBall() kinds
        case chain::Kind::LeadPass:
        case chain::Kind::ThroughPass:
        case chain::Kind::Cross:
        case chain::Kind::Shoot: {
            SmartKick kick;
            kick.table = &kickTable();
            kick.target = a.target;
            // A shot gets all the speed the kicks can give; pressed (one kick), what the
            // planner expected of that one kick.
            const bool full_shot = a.kind == chain::Kind::Shoot && max_kicks > 1;
            kick.speed = full_shot ? 3.0 : a.first_speed;
            kick.max_kicks =
                set_play ? 1 : std::min(max_kicks, a.kind == chain::Kind::Shoot ? 2 : 3);
            return kick.execute(world(), commands);
        }
        case chain::Kind::Dribble:
        case chain::Kind::SelfPass: {
            Dribble d;
            d.table = &kickTable();
            d.target = a.target;
            // A self pass runs as far as the planner saw (a cycle to kick, then the dashes).
            if (a.kind == chain::Kind::SelfPass) d.max_dashes = std::max(d.max_dashes, a.duration);
            return d.execute(world(), commands);
        }
        case chain::Kind::Hold: {
            HoldBall hold;
            hold.table = &kickTable();
            return hold.execute(world(), commands);
        }
        case chain::Kind::Clear:
            return ClearBall().execute(world(), commands);
    }
    return false;
}

bool SamplePlayer::playTheBall(CommandBuffer& commands) {
    if (!world().selfKickable() || world().ball().pos_count > 2) return false;
    if (restartLock()) return false;
    if (game().mode == PlayMode::PlayOn && Strategy::teammateOnBall(world())) return false;
    const bool set_play = game().mode != PlayMode::PlayOn;
    // A kick sequence under way (a pass that needs two or three kicks) is finished as planned:
    // planning again between the kicks would pull the ball toward another target each time.
    // A dribble is kept for its turn and kick too: planned afresh each cycle, it flips between
    // directions (each needing a turn first) and the ball never moves; unless pressed (then
    // the search decides) or there already.
    const bool dribble_done = committed_ && chain::keepsBall(committed_->action.kind) &&
                              (chain::oneKickPressed(world()) ||
                               committed_->action.target.dist(world().ball().pos) < 1.5);
    if (committed_ && !dribble_done && committed_->cycle + 1 == game().time.cycle &&
        committed_->kicks_left > 0) {
        const chain::Action a = committed_->action;
        committed_->cycle = game().time.cycle;
        const int allowed = committed_->kicks_left--;
        debugLog().text(DebugLog::kActionChain, "continue " + chain::kindName(a.kind));
        if (execute(a, commands, allowed)) return true;
    }
    committed_.reset();
    chain::Context ctx(game().server_param);
    // Held for more than a few cycles in a row: every further cycle of it counts against
    // holding again (without it a holder with no pass on waits until he is tackled).
    if (game().time.cycle - last_hold_cycle_ > 2) hold_streak_ = 0;
    ctx.setHoldPenalty(kHoldPenaltyPerCycle * std::max(0, hold_streak_ - kFreeHoldCycles));
    // At a restart the others stand still at their places: older sightings still hold.
    const chain::State root = chain::rootState(world(), set_play ? 30 : 10);
    // In our own third a ball lost is a shot against us: only a sure pass or dribble, or a
    // hold while nobody is near (the risky check below clears instead of anything less).
    const bool own_third = world().ball().pos.x < kDefensiveZoneX;
    // There, too, the plan starts with a pass or dribble we would risk: searched for among
    // those alone, not thrown away afterwards for a clear. Against helios-base most of our
    // balls lost in our third came from those clears (19 of 24 lost by a field player's kick
    // in three games followed a dribble planned with 1 cycle of margin).
    if (world().ball().pos.x < kOwnThirdSafeX) ctx.setFirstMoveMargin(kOwnThirdSafeMargin);
    const auto result = (set_play ? restart_search_ : search_).search(root, ctx);
    // There the ball is held only while nobody is near, and not for long.
    const bool may_hold = nearestOpponentToBall() > 6.0 && hold_streak_ < kMaxFallbackHold;
    if (own_third && !set_play && result.path.empty() && may_hold) {
        HoldBall hold;
        hold.table = &kickTable();
        if (hold.execute(world(), commands)) {
            noteHold(true);
            return true;
        }
    }
    if (!result.path.empty()) {
        const chain::Action& first = result.path.front();
        debugLog().text(DebugLog::kActionChain,
                        "chain " + chain::kindName(first.kind) + " to " + std::to_string(first.to) +
                            " value " + std::to_string(result.value) + " nodes " +
                            std::to_string(result.nodes) + " work " + std::to_string(result.work) +
                            " ms " + std::to_string(result.elapsed_ms) + " cycles " +
                            std::to_string(first.duration) + " speed " +
                            std::to_string(first.first_speed) + " margin " +
                            std::to_string(first.safety_margin) + " depth " +
                            std::to_string(result.path.size()));
        debugLog().line(DebugLog::kActionChain, world().ball().pos.x, world().ball().pos.y,
                        first.target.x, first.target.y, "red");
        const chain::PassReport& pr = ctx.passReport();
        debugLog().text(DebugLog::kActionChain,
                        "passes ahead " + std::to_string(pr.ahead) + " kept " +
                            std::to_string(pr.passes) + " contested " +
                            std::to_string(pr.contested) + " blind " + std::to_string(pr.blind) +
                            " out_of_range " + std::to_string(pr.out_of_range) + " offside " +
                            std::to_string(pr.offside) + " stale " + std::to_string(pr.stale));
        // From our own third a risky pass or dribble is a gift: only a clearly safe one (2
        // cycles of margin; at 3 most plans were cleared, and the clears were what they won
        // back there: against helios-base 7.2 goals a game over 4 paired runs of 10, against
        // 7.7). The search plans no other there (firstMoveMargin above); what is left to
        // refuse is a hold with them near, which is cleared instead (below).
        const bool risky =
            world().ball().pos.x < kOwnThirdSafeX && first.kind == chain::Kind::Hold && !may_hold;
        // A goal kick must leave our area in one go: the taker may not kick it again after a
        // dash before it has (free_kick_fault), and nobody else may play it there.
        const bool goal_kick =
            game().mode == PlayMode::GoalKickLeft || game().mode == PlayMode::GoalKickRight;
        const bool stays_in_area =
            goal_kick && ServerParam::inOurPenaltyArea(first.target.x, first.target.y, 1.0);
        if (!risky && !stays_in_area && first.kind != chain::Kind::Hold &&
            first.kind != chain::Kind::Shoot && lookBeforeKick(first.target, commands)) {
            return true;
        }
        if (!risky && !stays_in_area && execute(first, commands)) {
            if (set_play) set_play_kick_cycle_ = game().time.cycle;
            noteHold(first.kind == chain::Kind::Hold);
            if ((chain::sendsBall(first.kind) || chain::keepsBall(first.kind)) && !set_play)
                committed_ = Commitment{first, game().time.cycle, 2};
            if (first.to != 0 && first.to != game().unum) {
                announced_pass_ = comm::PassItem{first.to, first.target};
            }
            return true;
        }
    }
    // Nothing planned, or the plan too risky here: in our half the ball goes long and wide,
    // never 15 m up the middle.
    if (world().ball().pos.x < 0.0) {
        const ActionContext actx(world());
        const auto [lo, hi] = set_play && goalie()
                                  ? Strategy::goalieRestartClearDirs(world().ball().pos)
                                  : std::pair(-ClearBall::kMaxDir, ClearBall::kMaxDir);
        if (const auto clear = ClearBall::plan(actx, lo, hi)) {
            const Vector2D to = world().ball().pos + Vector2D::polar2vector(20.0, clear->first);
            if (lookBeforeKick(to, commands)) return true;
            sendKick(clear->second, commands);
            if (set_play) set_play_kick_cycle_ = game().time.cycle;
            return true;
        }
    }
    return kickTowardGoal(commands);
}

bool SamplePlayer::lookBeforeKick(const Vector2D& target, CommandBuffer& commands) {
    // Against helios-base our kicks toward a player we had not looked at for 6+ cycles were
    // lost 57% of the time (12% when seen within 5), and most were made with their nearest 4+
    // cycles away. So a kick down a lane not looked at lately, with a cycle to spare, waits:
    // keep the ball and look there (the neck, or a turn when it is behind us), and decide
    // again next cycle with the new sight. Once per spell at the ball (after a hold, no more).
    // With the goalie's catch-rule and near-post changes: 5.2 goals against a game over 5
    // paired runs of 10 (seeds 16-20), against 7.6 for the code before.
    if (game().mode != PlayMode::PlayOn || hold_streak_ != 0) return false;
    const InterceptResult* opp = world().fastestOpponent();
    if (opp && opp->cycle < kLookSpareCycles) return false;
    const Vector2D& ball = world().ball().pos;
    const double dir = (target - ball).th().degree();
    if (world().dirCounts().meanAround(dir, 15.0) < kLookUnseenCycles) return false;
    const ServerParam& sp = game().server_param;
    const double rel = AngleDeg::normalize(dir - world().self().body);
    const bool neck_reaches =
        std::fabs(rel) <= sp.maxneckang + visibleHalfAngle(ViewWidth::Narrow) - 5.0;
    if (neck_reaches) {
        HoldBall hold;
        hold.table = &kickTable();
        if (!hold.execute(world(), commands)) return false;
    } else {
        // Behind us: a turn, only with time to spare and the ball still at our feet after it.
        if (opp && opp->cycle < kLookTurnSpareCycles) return false;
        const SelfObject& me = world().self();
        const Vector2D ball_next = ball + world().ball().vel;
        const double keep = selfPlayerType(world()).kickableArea(sp) - 0.25;
        if (ball_next.dist(me.pos + me.vel) > keep) return false;
        TurnToAngle{AngleDeg(dir), 1.0}.execute(world(), commands);
        if (commands.body().empty()) return false;
    }
    noteHold(true);
    look_point_ = ball + Vector2D::polar2vector(15.0, AngleDeg(dir));
    debugLog().text(DebugLog::kActionChain, "look before the kick toward " + std::to_string(dir));
    return true;
}

void SamplePlayer::decide(CommandBuffer& commands) {
    const PlayMode mode = game().mode;
    if (mode != last_mode_) {
        last_mode_ = mode;
        mode_since_ = game().time.cycle;
        goalie_moved_ = false;
    }
    if (mode == PlayMode::BeforeKickOff || mode == PlayMode::GoalLeft ||
        mode == PlayMode::GoalRight) {
        const Vector2D p = homePosition();
        if (world().self().pos.dist(p) > 0.5) commands.setBody(command::move(p.x, p.y));
        lookAtBall(commands);
        return;
    }
    if (isPenaltyShootoutMode(mode)) {
        playPenalty(commands);
        lookAtBall(commands);
        return;
    }
    if (world().self().pos_count > 10) {
        scan(commands);
        return;
    }
    const SelfObject& self = world().self();
    debugLog().text(DebugLog::kWorld, "self " + std::to_string(self.pos.x) + " " +
                                          std::to_string(self.pos.y) + " body " +
                                          std::to_string(self.body) + " ball " +
                                          std::to_string(world().ball().pos.x) + " " +
                                          std::to_string(world().ball().pos.y));
    if (debugLog().enabled(DebugLog::kWorld)) {
        const BallObject& b = world().ball();
        const InterceptResult* m = world().fastestTeammate();
        const InterceptResult* o = world().fastestOpponent();
        auto who = [&](const InterceptResult* r) {
            if (!r) return std::string("-");
            const PlayerObject& p = world().players()[static_cast<std::size_t>(r->id)];
            return std::to_string(p.unum) + "@" + std::to_string(r->cycle) + "/pc" +
                   std::to_string(p.pos_count);
        };
        debugLog().text(DebugLog::kWorld,
                        "icpt self " + std::to_string(world().selfInterceptCycle()) + " mate " +
                            who(m) + " opp " + who(o) + " bvel " + std::to_string(b.vel.x) + " " +
                            std::to_string(b.vel.y) + " bpc " + std::to_string(b.pos_count) +
                            " bvc " + std::to_string(b.vel_count));
    }
    if (!world().ball().known() || world().ball().pos_count > 5) {
        scan(commands);
        return;
    }
    trackLastTouch();
    if (goalie()) {
        decideGoalie(commands);
    } else {
        decideFieldPlayer(commands);
    }
    // After the body command: the neck aims from where the body will be and face.
    lookAtBall(commands);
    say(commands);
}

void SamplePlayer::trackLastTouch() {
    // Who played the ball last, as far as we can see: the nearest other player who has it
    // within reach, or who is seen tackling next to it (the server counts a tackle as a kick
    // for the back-pass rule). While it is within our own reach the answer stands (a back
    // pass stays one until somebody else plays the ball); a loose ball keeps it too.
    if (game().mode != PlayMode::PlayOn) {
        last_touch_ours_ = false;
        return;
    }
    if (world().ball().pos_count > 1 || world().selfKickable()) return;
    double best = 1e9;
    for (const PlayerObject& p : world().players()) {
        // An opponent at the ball is looked at less than the ball: a few cycles old, his
        // place still says he may have played it (and then a catch is no back pass).
        const int max_count = p.side == world().self().side ? 1 : 3;
        if (p.pos_count > max_count || p.side == Side::Neutral) continue;
        const bool tackled = p.tackling && p.dist_from_ball < game().server_param.tackle_dist;
        if (!world().kickableBy(p) && !tackled) continue;
        if (p.dist_from_ball < best) {
            best = p.dist_from_ball;
            last_touch_ours_ = p.side == world().self().side;
        }
    }
}

double SamplePlayer::staminaToReport() const {
    // With the half's capacity spent the tank never refills: report it empty, whatever is
    // left in it, so the coach knows this player needs a substitute.
    const SelfObject& self = world().self();
    const ServerParam& sp = game().server_param;
    if (sp.stamina_capacity > 0.0 && self.capacity < 0.05 * sp.stamina_capacity) return 0.0;
    return self.stamina / sp.stamina_max;
}

bool SamplePlayer::tiredReportDue() const {
    // A tired player away from the ball tells the coach (and the team) now and then; staggered
    // by number so two tired players do not compete for the same cycle.
    if (staminaToReport() >= 0.3) return false;
    return (game().time.cycle + 7 * game().unum) % 20 == 0;
}

void SamplePlayer::say(CommandBuffer& commands) {
    if (share_sight_) {
        shareSight(commands);
        return;
    }
    sayBall(commands);
}

void SamplePlayer::sayBall(CommandBuffer& commands) {
    // Only the player at the ball speaks (each teammate hears one message a cycle): the pass
    // he just played (the receiver learns where to go), else the ball as he sees it.
    std::vector<comm::Item> items;
    if (announced_pass_) {
        items.push_back(*announced_pass_);
        announced_pass_.reset();
    } else {
        const BallObject& ball = world().ball();
        if (atBall() && ball.seen_count == 0 && ball.dist_from_self <= 30.0) {
            items.push_back(comm::BallItem{ball.pos, ball.vel, 0});
        } else if (!tiredReportDue()) {
            return;
        }
    }
    items.push_back(comm::StaminaItem{staminaToReport()});
    sendSay(items, commands);
}

bool SamplePlayer::atBall() const {
    const InterceptResult* mate = world().fastestTeammate();
    return world().selfKickable() || !mate || world().selfInterceptCycle() <= mate->cycle;
}

std::vector<std::size_t> SamplePlayer::sendSay(const std::vector<comm::Item>& items,
                                               CommandBuffer& commands) const {
    const std::size_t size = static_cast<std::size_t>(game().server_param.say_msg_size);
    const auto encoded = comm::encode(items, size);
    if (encoded.text.empty()) return {};
    const std::string cmd = command::say(encoded.text, size);
    if (cmd.empty()) return {};
    commands.setSay(cmd);
    return encoded.included;
}

void SamplePlayer::shareSight(CommandBuffer& commands) {
    // A listener hears one teammate a cycle: the one he attends to if that one speaks, else
    // one of the speakers at random (rcssserver's hear rules). So the cycles are shared: in
    // even ones only the player at the ball speaks (the ball, as with --talk ball); in odd
    // ones everyone tells the players he sees now nearest the ball (self included), not those
    // he told of lately. In the fullstate "shared" mode the team's pooled sight held
    // helios-base to 2.5 goals a game, against 6.3 with each player's own (6 games each).
    const InterceptResult* mate = world().fastestTeammate();
    const bool at_ball = atBall();
    // Attention to a teammate who has the ball: his pass is announced when he kicks.
    const SelfObject& self = world().self();
    const int attend = !at_ball && mate && mate->cycle == 0 ? unumOf(*mate) : 0;
    if (attend != 0 && !(self.focus_side == self.side && self.focus_unum == attend)) {
        commands.setAttention(command::attentionto(command::Team::Our, attend));
    } else if (attend == 0 && self.focus_side != Side::Neutral) {
        commands.setAttention(command::attentiontoOff());
    }
    if (game().time.cycle % 2 == 0 && !announced_pass_) {
        if (at_ball || tiredReportDue()) sayBall(commands);
        return;
    }
    std::vector<comm::Item> items;
    if (announced_pass_) {
        items.push_back(*announced_pass_);
        announced_pass_.reset();
    }
    if (tiredReportDue()) items.push_back(comm::StaminaItem{staminaToReport()});
    const int now = game().time.cycle;
    const std::size_t first_player = items.size();
    for (const comm::PlayerItem& p : sight_teller_.candidates(world(), now)) items.push_back(p);
    for (std::size_t i : sendSay(items, commands)) {
        if (i >= first_player) sight_teller_.told(std::get<comm::PlayerItem>(items[i]), now);
    }
}

bool SamplePlayer::tackle(CommandBuffer& commands) {
    // A tackle is a touch too: not by the player who restarted play (free_kick_fault).
    if (game().mode != PlayMode::PlayOn || world().selfKickable() || restartLock()) return false;
    const double prob = TackleToward::probability(world());
    if (prob <= 0.0) return false;
    const BallObject& ball = world().ball();
    bool opp_controls = false;
    for (const PlayerObject* o : world().opponents()) {
        if (o->pos_count <= 2 && world().kickableBy(*o)) opp_controls = true;
    }
    const InterceptResult* opp = world().fastestOpponent();
    const int mine = world().selfInterceptCycle();
    const bool opp_first = opp && opp->cycle <= mine;
    // A tackle freezes us for tackle_cycles: only when the ball is theirs (or soon will be),
    // and the surer the tackle must be the less is at stake.
    if (!opp_controls && !opp_first) return false;
    // Any tackle, won or lost, freezes us for tackle_cycles: a lost one leaves the dribbler a
    // free run past a defender who cannot move, and a won one against a dribbler who kicks in
    // the same cycle goes where the server's sum of both sends it. At 0.8 two tackles in three
    // gave the ball straight back. Only a near-certain tackle, but for the last chance before
    // a shot.
    const bool last_chance = ball.pos.dist(Vector2D(-ServerParam::PITCH_HALF_LENGTH, 0.0)) < 20.0;
    const double need = last_chance ? kLastChanceTackleProb : kTackleProb;
    if (prob < need) return false;
    // The direction that gives the ball to one of us, or keeps it from them longest.
    const SelfObject& self = world().self();
    const TackleModel tm(game().server_param, selfPlayerType(world()));
    const Vector2D rel = TackleModel::relativeBall(self.pos, AngleDeg(self.body), ball.pos);
    std::vector<Vector2D> mates, opps;
    for (const PlayerObject* p : world().teammates()) {
        if (p->pos_count <= 5) mates.push_back(p->pos);
    }
    for (const PlayerObject* p : world().opponents()) {
        if (p->pos_count <= 5) opps.push_back(p->pos);
    }
    const TackleChoice choice = chooseTackleDirection(
        game().server_param, ball.pos, ball.vel,
        [&](double d) { return tm.accel(d, AngleDeg(self.body), rel); }, mates, opps);
    debugLog().text(DebugLog::kAction, "tackle p=" + std::to_string(prob) + " dir " +
                                           std::to_string(choice.dir) +
                                           (choice.to_teammate ? " to a teammate" : ""));
    commands.setBody(command::tackle(choice.dir, std::nullopt));
    return true;
}

Vector2D SamplePlayer::defensivePosition(const Vector2D& home) const {
    // The back line stays goal-side of every attacker near its lane, so a ball played
    // behind it finds a defender first; never above the formation's line, and never down on
    // the goal line for an attacker out by the byline (that one is marked from inside).
    const BallObject& ball = world().ball();
    Vector2D target = home;
    double line = home.x;
    for (const PlayerObject* o : world().opponents()) {
        if (o->goalie || o->pos_count > 10) continue;
        if (std::fabs(o->pos.y - home.y) > 12.0) continue;
        line = std::min(line, o->pos.x - 2.0);
    }
    target.x = std::min(home.x, std::max(line, kDeepestLine));
    // And goal-side of the ball itself while it is outside our area.
    if (ball.pos.x > -ServerParam::PENALTY_AREA_X) {
        target.x = std::max(std::min(target.x, ball.pos.x - 2.0), kDeepestLine);
    }
    return target;
}

Vector2D SamplePlayer::unmarkedPosition(const Vector2D& home) {
    const InterceptResult* mate = world().fastestTeammate();
    if (!mate || mate->cycle > world().selfInterceptCycle()) {
        last_unmark_.reset();
        return home;
    }
    const int holder = unumOf(*mate);
    if (holder <= 0 || holder == game().unum) return home;
    const chain::State s = chain::teammateRootState(world(), holder, mate->point);
    const chain::Context ctx(game().server_param);
    UnmarkOptions o;
    o.previous = last_unmark_;
    const auto spot = unmarkSpot(s, ctx, game().unum, home, o);
    last_unmark_ = spot ? std::optional<Vector2D>(spot->pos) : std::nullopt;
    if (!spot) return home;
    debugLog().circle(DebugLog::kAction, spot->pos.x, spot->pos.y, 0.4, "green");
    debugLog().text(DebugLog::kAction, "unmark margin " + std::to_string(spot->margin));
    return spot->pos;
}

std::optional<Vector2D> SamplePlayer::markTarget() const {
    const BallObject& ball = world().ball();
    // The one of us first to the ball presses it; he marks nobody.
    int presser = game().unum;
    const InterceptResult* mate = world().fastestTeammate();
    if (mate && mate->cycle < world().selfInterceptCycle()) {
        presser = unumOf(*mate);
    }
    std::vector<MarkCandidate> markers;
    for (int u = 2; u <= 11; ++u) {
        const std::string& role = strategy_.role(u);
        const double range = Strategy::isDefenderRole(role) ? 15.0 : role == "OH" ? 10.0 : 0.0;
        if (range <= 0.0 || u == presser) continue;
        markers.push_back({u, strategy_.homePosition(world(), u), range});
    }
    // The dangerous ones: in our half, not far ahead of the ball, not the man on the ball
    // (the presser's, or the blocker's).
    std::vector<Vector2D> opps;
    for (const PlayerObject* o : world().opponents()) {
        if (o->goalie || o->pos_count > 8 || o->dist_from_ball < 3.0) continue;
        if (o->pos.x > std::min(0.0, ball.pos.x + 15.0)) continue;
        opps.push_back(o->pos);
    }
    for (const auto& [unum, oi] : assignMarkers(markers, opps)) {
        if (unum == game().unum) return markPoint(opps[static_cast<std::size_t>(oi)], ball.pos);
    }
    return std::nullopt;
}

bool SamplePlayer::headingIntoOurGoal() const {
    const BallObject& ball = world().ball();
    if (game().mode != PlayMode::PlayOn || ball.vel.x > -0.5) return false;
    const double t = (-ServerParam::PITCH_HALF_LENGTH - ball.pos.x) / ball.vel.x;
    const double y = ball.pos.y + ball.vel.y * t;
    return std::fabs(y) <= 0.5 * game().server_param.goal_width + 2.0;
}

bool SamplePlayer::goalieInterceptShot(CommandBuffer& commands) {
    // A ball on its way into our goal: meet it where we can catch it first.
    if (!headingIntoOurGoal()) return false;
    if (GoalieSave().execute(world(), commands)) {
        debugLog().text(DebugLog::kAction, "goalie save");
        return true;
    }
    InterceptOptions o;
    o.catch_area = true;
    return Intercept(o).execute(world(), commands);
}

void SamplePlayer::playPenalty(CommandBuffer& commands) {
    // Shoot-out (the server's PenaltyRef): both teams shoot at the goal of the announced field
    // side. The taking team's taker stands at the ball and shoots; everybody else waits in the
    // centre circle; the defending goalie on his line. With pen_coach_moves_players the server
    // fixes the places at the end of the setup anyway, so being close is enough.
    const GameState& g = game();
    const PlayMode m = g.mode;
    const Side taking = playModeSide(m);
    const bool setup = m == PlayMode::PenaltySetupLeft || m == PlayMode::PenaltySetupRight;
    if (setup && taking == g.side && m != last_penalty_setup_) ++our_penalties_;
    last_penalty_setup_ = setup ? m : PlayMode::PlayOn;
    const Side field = g.penalty_field_side == Side::Neutral ? g.side : g.penalty_field_side;
    // The goal's x in our team frame: the field side's end.
    const double gx = (field == g.side ? -1.0 : 1.0) * ServerParam::PITCH_HALF_LENGTH;
    const Vector2D goal(gx, 0.0);
    const BallObject& ball = world().ball();
    const bool ours = taking == g.side;
    if (goalie()) {
        if (ours) {
            goTo(Vector2D(gx > 0 ? 51.5 : -51.5, 25.0), 1.0, 60.0, commands);
            return;
        }
        // Their kick: on our line; once it is taken, catch what comes.
        const CatchModel cm(g.server_param, selfPlayerType(world()));
        const SelfObject& self = world().self();
        const bool taken = m == PlayMode::PenaltyTakenLeft || m == PlayMode::PenaltyTakenRight;
        if (taken && ball.known()) {
            // A catch outside the penalty area is a foul (a goal for them): there the ball
            // is kicked away instead, which the rules allow the goalie.
            const bool in_area = std::fabs(ball.pos.x - gx) < ServerParam::PENALTY_AREA_LENGTH &&
                                 std::fabs(ball.pos.y) < ServerParam::PENALTY_AREA_HALF_WIDTH;
            const double dir = cm.dirToward(self.pos, AngleDeg(self.body), ball.pos);
            if (in_area && self.catch_ban == 0 &&
                cm.probability(self.pos, AngleDeg(self.body), dir, ball.pos) >= 0.8) {
                commands.setBody(command::catchBall(dir));
                return;
            }
            if (world().selfKickable()) {
                SmartKick away;
                away.table = &kickTable();
                away.target = Vector2D(gx > 0 ? gx - 40.0 : gx + 40.0, ball.pos.y > 0 ? 30 : -30);
                away.speed = 3.0;
                if (away.execute(world(), commands)) return;
            }
            if (Intercept().execute(world(), commands)) return;
        }
        const Vector2D line(gx > 0 ? gx - 1.0 : gx + 1.0,
                            ball.known() ? std::clamp(ball.pos.y * 0.2, -2.0, 2.0) : 0.0);
        goTo(line, 0.5, 100.0, commands);
        return;
    }
    // Our taker this time: numbers 11, 10, ... 2 in turn (the server refuses a repeat taker).
    const int taker = 11 - (std::max(1, our_penalties_) - 1) % 10;
    if (!ours || game().unum != taker) {
        const double a = (game().unum * 36.0) * M_PI / 180.0;
        goTo(Vector2D(4.0 * std::cos(a), 4.0 * std::sin(a)), 1.0, 60.0, commands);
        return;
    }
    if (!world().selfKickable()) {
        GoToOptions o;
        o.tolerance = 0.5;
        GoToPoint(ball.pos, o).execute(world(), commands);
        return;
    }
    if (setup) {
        TurnToPoint{goal, 5.0}.execute(world(), commands);
        return;
    }
    // Ready: shoot for the corner away from their goalie, or take the ball closer first.
    // The ball starts pen_dist_x (42.5 m) from the goal, a run-in: dribble in, and shoot from
    // close or as soon as their goalie comes near. (He may wait up to pen_max_goalie_dist_x
    // off his line, so "near" is usually 20-30 m out; 3 of 13 went in against helios-base.)
    double keeper_y = 0.0, keeper_dist = 1e3;
    for (const PlayerObject* o : world().opponents()) {
        if (!o->goalie) continue;
        keeper_y = o->pos.y;
        keeper_dist = o->dist_from_ball;
    }
    const double post = 0.5 * g.server_param.goal_width - 0.8;
    const Vector2D aim(gx, keeper_y > 0.0 ? -post : post);
    if (ball.pos.dist(aim) > 17.0 && keeper_dist > 7.0) {
        Dribble d;
        d.table = &kickTable();
        d.target = ball.pos + (aim - ball.pos).setLength(8.0);
        if (d.execute(world(), commands)) return;
    }
    SmartKick shot;
    shot.table = &kickTable();
    shot.target = aim;
    shot.speed = 3.0;
    if (!shot.execute(world(), commands)) ClearBall().execute(world(), commands);
}

bool SamplePlayer::takeSetPlay(CommandBuffer& commands) {
    if (!ourSetPlay() || !world().ball().known()) return false;
    const PlayMode m = game().mode;
    // Goal kicks and the free kick after a catch are the goalie's; the rest go to the field
    // player nearest the ball.
    // A free kick on the edge of our area: players who see the ball a few centimetres apart
    // could each take it for the other's. If nobody has taken it after kSetPlayHandOver
    // cycles, it is a field player's whatever the goalie thinks.
    const bool handed_over = game().time.cycle - mode_since_ > kSetPlayHandOver;
    const bool goalie_restart =
        m == PlayMode::GoalKickLeft || m == PlayMode::GoalKickRight ||
        ((m == PlayMode::FreeKickLeft || m == PlayMode::FreeKickRight) && !handed_over &&
         ServerParam::inOurPenaltyArea(world().ball().pos.x, world().ball().pos.y));
    bool taker = goalie_restart ? goalie() : !goalie();
    if (taker && !goalie_restart) {
        const double mine = world().ball().dist_from_self;
        for (const PlayerObject* p : world().teammates()) {
            if (p->goalie || p->unum == 1 || p->pos_count > 5) continue;
            if (p->dist_from_ball < mine - 0.3 ||
                (std::fabs(p->dist_from_ball - mine) <= 0.3 && p->unum < game().unum)) {
                taker = false;
            }
        }
    }
    // Our kick taken and nobody else has played it: not ours to chase (free_kick_fault).
    if (!taker || restartLock()) return false;
    if (goalie() && goalie_restart && goalieMoveAfterCatch(commands)) return true;
    if (!world().selfKickable()) {
        GoToOptions o;
        o.tolerance = 0.5;
        GoToPoint(world().ball().pos, o).execute(world(), commands);
        return true;
    }
    const bool kick_off = m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight;
    auto matesSeen = [&] {
        int n = 0;
        for (const PlayerObject* p : world().teammates()) n += p->pos_count <= 3 ? 1 : 0;
        return n;
    };
    const bool look_back = kick_off && game().time.cycle - mode_since_ < 40 && matesSeen() < 3;
    const int wait = goalie_restart ? kGoalieRestartWait : kRestartWait;
    if (look_back || (!kick_off && game().time.cycle - mode_since_ < wait)) {
        // Give the others time to take their places; face the opponent goal meanwhile. At
        // the kick-off everyone of ours is behind: face them, or nobody is there to pass to
        // and the ball goes forward to them.
        TurnToPoint{Vector2D(kick_off ? -52.5 : 52.5, 0.0), 10.0}.execute(world(), commands);
        return true;
    }
    return playTheBall(commands) || kickTowardGoal(commands) ||
           ClearBall().execute(world(), commands);
}

bool SamplePlayer::goalieMoveAfterCatch(CommandBuffer& commands) {
    // The free kick after a catch: the goalie may move with the ball in his hands
    // (goalie_max_moves times) anywhere the ball stays in the area. One move to a front
    // corner of the area takes the kick about 12 m upfield and out of the middle, where the
    // ball was caught among their forwards. Only with the ball in his hands (a
    // free kick for a foul in our area is no catch: the server ignores the move there).
    const PlayMode m = game().mode;
    if (m != PlayMode::FreeKickLeft && m != PlayMode::FreeKickRight) return false;
    if (goalie_moved_ || game().server_param.goalie_max_moves == 0) return false;
    if (game().time.cycle - mode_since_ > 2 || !world().selfKickable()) return false;
    if (world().ball().vel.r() > 0.1) return false;
    const Vector2D spot = Strategy::goalieRestartSpot(world());
    goalie_moved_ = true;
    if (world().self().pos.dist(spot) < 3.0) return false;
    commands.setBody(command::move(spot.x, spot.y));
    debugLog().text(DebugLog::kAction, "goalie moves with the ball to " + std::to_string(spot.x) +
                                           " " + std::to_string(spot.y));
    return true;
}

void SamplePlayer::decideGoalie(CommandBuffer& commands) {
    const BallObject& ball = world().ball();
    const bool in_our_area = ServerParam::inOurPenaltyArea(ball.pos.x, ball.pos.y);
    // Back-pass rule: a ball a teammate kicked to us may not be caught (indirect free kick for
    // them); it is played with the feet like any field player's ball.
    // A ball on its way into our goal is caught whoever played it last: our guess of the last
    // touch can be wrong (an opponent's kick seen late), and a free kick is better than a goal.
    const bool back_pass =
        last_touch_ours_ && game().server_param.back_passes && !headingIntoOurGoal();
    // Nor may the goalie who restarted play touch the ball again, catch included, before
    // somebody else has (free_kick_fault).
    if (!back_pass && ball.pos_count <= 1 && !restartLock() &&
        GoalieCatch().execute(world(), commands)) {
        return;
    }
    if (takeSetPlay(commands)) return;
    if (!back_pass && in_our_area && goalieInterceptShot(commands)) return;
    if (game().mode == PlayMode::PlayOn && in_our_area && ball.dist_from_self < 8.0) {
        // At his feet (not to be caught) with an opponent coming: away at once. A goalie who
        // dribbles or passes short in front of an empty goal is a goal.
        if (world().selfKickable() && nearestOpponentToBall() < 10.0 && !restartLock() &&
            ClearBall().execute(world(), commands)) {
            return;
        }
        if (playTheBall(commands)) return;
        // Out to a loose ball only when he gets there first of us, or when they would beat
        // our fastest field player to it and he would not be late: a goalie who follows his
        // own pass out leaves an empty goal behind the defender who lost it.
        const int mine = world().selfInterceptCycle();
        const InterceptResult* mate = world().fastestTeammate();
        const InterceptResult* opp = world().fastestOpponent();
        const bool goalie_first = !mate || mine < mate->cycle;
        const bool rescue = mate && opp && opp->cycle < mate->cycle && mine <= opp->cycle;
        if (mine < InterceptTable::kHorizon && (goalie_first || rescue)) {
            InterceptOptions o;
            o.catch_area = !back_pass;
            if (Intercept(o).execute(world(), commands)) return;
            goTo(ball.pos, 0.5, 100.0, commands);
            return;
        }
    }
    // Stand where the fewest shots get past him, near the line from the goal centre to the ball.
    GoalieMove move;
    move.tolerance =
        ball.dist_from_self < 25.0 ? 0.5 : 1.0;  // near: every decimetre of angle counts
    // Full power: the cover point moves with every pass across the box, and a goalie who
    // jogs after it is still on his way when the shot comes (the goalie's stamina is seldom
    // short: he runs little).
    move.max_power = game().server_param.max_dash_power;
    move.execute(world(), commands);
}

void SamplePlayer::decideFieldPlayer(CommandBuffer& commands) {
    const BallObject& ball = world().ball();
    if (takeSetPlay(commands)) return;
    if (ourSetPlay()) {
        goTo(homePosition(), 1.0, positioningPower(homePosition()), commands);
        return;
    }
    if (playTheBall(commands)) return;
    if (theirSetPlay()) {
        // Keep the required distance at their set play.
        Vector2D home = homePosition();
        if (home.dist(ball.pos) < 10.0) home = ball.pos + (home - ball.pos).setLength(10.0);
        goTo(home, 1.0, positioningPower(home), commands);
        return;
    }
    if (tackle(commands)) return;
    // Go for the ball when no teammate gets there sooner, to where we would meet it; a pass
    // announced to us is ours to meet whatever the others' estimate. Close to the ball, a
    // second man presses too when the ball is theirs.
    const int mine = world().selfInterceptCycle();
    const InterceptResult* mate = world().fastestTeammate();
    const InterceptResult* opp = world().fastestOpponent();
    const auto pass = world().heardPass();
    const bool pass_to_me =
        pass && pass->receiver == game().unum && game().time.cycle - pass->time.cycle <= 20;
    const bool their_ball = !Strategy::ourBall(world());
    const bool fastest = !mate || mine <= mate->cycle;
    const bool support_press = their_ball && mate && mine <= mate->cycle + 2 && mine <= 4 &&
                               ball.pos.x < 0.0 && opp && opp->cycle <= 1;
    // We win the race to the ball (or it is no race): intercept.
    const bool we_win = !opp || mine <= opp->cycle;
    auto intercept = [&]() {
        if (Intercept().execute(world(), commands)) return;
        const auto* me = world().intercept().fastest([](int id) { return id == -1; });
        goTo(me ? me->point : ball.pos, 0.5, 100.0, commands);
    };
    // Close to the ball everyone goes; further away the fastest of us, unless they get there
    // clearly first (then the blocker below stands in the way instead).
    const bool go = pass_to_me || mine <= 3 || (fastest && (we_win || mine < opp->cycle + 3));
    if (go && mine < InterceptTable::kHorizon && !restartLock()) {
        debugLog().text(DebugLog::kAction, "intercept mine " + std::to_string(mine) + " opp " +
                                               std::to_string(opp ? opp->cycle : -1));
        intercept();
        return;
    }
    if (their_ball && opp) {
        // They will have the ball: whoever of us first gets onto the dribbler's way to our
        // goal stands there (he must go round, or into a tackle); chasing him from behind
        // loses the race every time he kicks the ball on.
        const auto plan = planBlock(game().server_param, opp->point, opp->cycle,
                                    Vector2D(-ServerParam::PITCH_HALF_LENGTH, 0.0),
                                    fieldBlockers(world()), 40, 0.85);
        if (plan && plan->unum == game().unum &&
            (plan->point.dist(homePosition()) < 25.0 || plan->point.x < 0.0)) {
            debugLog().circle(DebugLog::kBlock, plan->point.x, plan->point.y, 0.5, "blue");
            debugLog().text(DebugLog::kAction, "block at cycle " + std::to_string(plan->cycle));
            goTo(plan->point, 0.5, 100.0, commands);
            return;
        }
    }
    if ((fastest || support_press) && mine < InterceptTable::kHorizon && !restartLock()) {
        debugLog().text(DebugLog::kAction, "chase mine " + std::to_string(mine));
        intercept();
        return;
    }
    if (their_ball) {
        if (const auto spot = markTarget()) {
            const double power = positioningPower(*spot);
            debugLog().circle(DebugLog::kBlock, spot->x, spot->y, 0.3, "orange");
            debugLog().text(DebugLog::kAction, "mark " + std::to_string(spot->x) + " " +
                                                   std::to_string(spot->y) + " power " +
                                                   std::to_string(power));
            goTo(*spot, 0.5, power, commands);
            return;
        }
    }
    Vector2D target =
        their_ball || isDefender() ? homePosition() : unmarkedPosition(homePosition());
    // Defenders stay goal-side of the attackers near their lane even while we attack: the
    // ball lost upfield is otherwise played behind them.
    if (isDefender()) target = defensivePosition(target);
    // Never wait in an offside position: a pass to us there is a free kick for them.
    if (!their_ball)
        target.x = std::min(target.x, std::max(world().offsideLineX() - 0.8, ball.pos.x));
    const double power = positioningPower(target);
    debugLog().text(DebugLog::kAction, "position " + std::to_string(target.x) + " " +
                                           std::to_string(target.y) + " power " +
                                           std::to_string(power));
    goTo(target, their_ball ? 1.0 : 3.0, power, commands);
}

}  // namespace ss2d
