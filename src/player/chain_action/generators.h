#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chain_action/chain_state.h"
#include "physics/ball_model.h"

namespace ss2d::chain {

struct Candidate {
    Action action;
    State result;
};

// Why the teammates upfield of the ball (5 m or more) got no pass from the root state: one count
// per teammate, by the first reason (a debug-log line for every search; no effect on the search).
struct PassReport {
    int ahead = 0;         // teammates 5 m or more upfield of the ball (not the goalie)
    int stale = 0;         // not seen or heard of lately
    int offside = 0;       // beyond the offside line
    int blind = 0;         // safe by what we know, but down a lane not looked at lately
    int contested = 0;     // every pass to him: an opponent reaches the ball's path first
    int out_of_range = 0;  // no pass to try (too far, too fast to control, off the field)
    int passes = 0;        // at least one pass kept
};

// What every generator may use: parameters, the ball model, and the reach test.
class Context {
  public:
    explicit Context(const ServerParam& sp);

    const ServerParam& sp() const { return sp_; }
    const BallModel& ball() const { return ball_; }
    // Cycles for `p` to get within his kickable area of `target` (dash table, one turn when
    // far); staleness credited to opponents by the caller.
    int reachCycles(const Player& p, const Vector2D& target) const;
    // The distance `p` covers in `dashes` dashes from a standstill (his dash table).
    double dashDistance(const Player& p, int dashes) const;
    // reachCycles(p, target) <= cycles, in constant time (no dash-table search).
    bool reachesWithin(const Player& p, const Vector2D& target, int cycles) const;
    // Cycles for a teammate to be at `target` ready to receive: a cycle to react (he learns of
    // the pass when he sees the kick or hears it), the turns his body direction and speed need
    // (inertia), then the dashes.
    int receiverCycles(const Player& p, const Vector2D& target) const;
    // The first cycle at which some opponent can reach the ball travelling from `from` with
    // `first_speed` toward `to` (checked at every cycle up to `steps`), or a large number.
    // Each is credited his staleness, up to kStaleCredit cycles (uncertainty of his position),
    // and, for a pass from beyond our own third, a cycle of caution. A ball that leaves `delay`
    // cycles from now (a kick to prepare it first) gives everyone that many cycles more.
    int opponentReach(const State& s, const Vector2D& from, const Vector2D& to, double first_speed,
                      int steps, int delay = 0) const;
    // The same along a path already built (ballPath() from `from`, `len` metres along `dir`).
    int opponentReach(const State& s, const Vector2D& from, const Vector2D& dir, double len,
                      const std::vector<Vector2D>& path, int delay) const;
    // Where the ball is k = 1..steps cycles after leaving `from` with `first_speed` along the
    // unit vector `dir`, stopping after `len` metres.
    std::vector<Vector2D> ballPath(const Vector2D& from, const Vector2D& dir, double len,
                                   double first_speed, int steps) const;
    // For one opponent `o`: the first cycle k (1..path's length, below `limit`) at which he,
    // reacting `reaction` cycles late and credited `credit` cycles, reaches the ball at
    // path[k - 1] (a ballPath()); else `limit`.
    int pathReach(const Player& o, const std::vector<Vector2D>& path, int limit, int reaction,
                  int credit) const;

    // Reach estimates computed so far: the planner's unit of work. A budget in these units
    // stops the search at the same point in a live game and in its replay, which a CPU-time
    // budget cannot.
    long work() const { return work_; }

    // Taken off a chain that starts by holding the ball: the holder has held it for a while
    // already, and waiting longer for a better chance only lets them close in.
    double holdPenalty() const { return hold_penalty_; }
    void setHoldPenalty(double p) { hold_penalty_ = p; }

    // A chain's first pass or dribble needs this many cycles of safety margin (0: any);
    // holds, shots and clears are not held to it. The player sets it in our own third, where
    // he would not risk a thinner one (he cleared instead, and the clears were what they won
    // back there).
    int firstMoveMargin() const { return first_move_margin_; }
    void setFirstMoveMargin(int cycles) { first_move_margin_ = cycles; }

    // Filled by the pass generator from the root state (time 0); like work(), it is kept
    // by a const context.
    const PassReport& passReport() const { return pass_report_; }
    PassReport& passTally() const { return pass_report_; }

  private:
    const DashDistanceTable& dashTable(const PlayerType& type) const;
    // His kickable area, or a goalie's reliable catch area inside his penalty area.
    double reachRadius(const Player& p) const;

    ServerParam sp_;
    BallModel ball_;
    mutable long work_ = 0;
    mutable PassReport pass_report_;
    double hold_penalty_ = 0.0;
    int first_move_margin_ = 0;
};

// An action generator proposes actions for the holder in state `s` and predicts their
// outcome. Add a generator by deriving from this and registering it with the search.
class Generator {
  public:
    virtual ~Generator() = default;
    virtual const char* name() const = 0;
    virtual void generate(const State& s, const Context& ctx,
                          std::vector<Candidate>& out) const = 0;
};

// Passes to each teammate: direct (to his feet), lead (ahead of him, toward goal), through (into
// space behind the defence). The ball's first speed makes it arrive slow enough to control; a
// pass is kept only if every opponent arrives later than the receiver on every cycle of the
// ball's path, and the receiver is there a cycle or two before the ball. None goes to our
// goalie or ends in or near our penalty area. Received in their final zone (x > 30), a pass
// that fails that rule is kept with its chance (Action::success, riskyPassChance()).
class PassGenerator final : public Generator {
  public:
    const char* name() const override { return "pass"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// The chance of a pass from s.ball along the unit vector `dir` for `len` metres, its ball at
// `path` (Context::ballPath(), a point a cycle), leaving `delay` cycles late, that some
// opponent may get to: by how many cycles before the ball the earliest gets to its way, 0.85
// (a cycle after it) down to 0.4 (2 before); 0 when one is earlier still.
double riskyPassChance(const State& s, const Context& ctx, const Vector2D& dir, double len,
                       const std::vector<Vector2D>& path, int delay);

// Short dribbles: the holder pushes the ball ahead and runs after it, in several directions
// (3 m, or 6 m when he already faces that way).
class DribbleGenerator final : public Generator {
  public:
    const char* name() const override { return "dribble"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// The chance of a shot whose path the goalie gets to `goalie_lead` cycles after the ball
// (< 0: before it); 0 when there is no shot to take.
double shotChance(int goalie_lead);

// Self passes: the holder kicks the ball about 8-16 m ahead into open space and runs onto it,
// the way a winger carries it up the flank (a dribble is a few metres at a time). Straight on
// (within 10 degrees of his body) and within 60 degrees of straight upfield, the ball meeting
// him just ahead of his full-speed run, and only where no opponent gets to any point of its
// way until kSelfPassMargin cycles after the ball: a ball that far from its owner belongs to
// whoever reaches it. Registered, not a default generator (defaultGeneratorNames()).
class SelfPassGenerator final : public Generator {
  public:
    const char* name() const override { return "self_pass"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// Crosses: from the last 22 m before their goal line, the ball played firmly toward a teammate
// near their goal, kept when he gets to some point of its way (reacting a cycle late) before
// any opponent does (the goalie with his catch area): he meets it on its way, where a pass's
// rule (nobody else near any point of the way until it stops at him) finds nothing in a
// packed box. The state after it is the receiver at the ball where he meets it.
class CrossGenerator final : public Generator {
  public:
    const char* name() const override { return "cross"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// Shots at points along the goal line between the posts, at full speed, that no field player
// of theirs reaches before the ball crosses the line; they react a cycle after the kick. The
// goalie's lead at the ball's path gives the shot's chance (Action::success, shotChance()):
// a shot he may well reach is still worth taking when nothing better is on.
class ShootGenerator final : public Generator {
  public:
    const char* name() const override { return "shoot"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// Keep the ball where it is (a plan may end here).
class HoldGenerator final : public Generator {
  public:
    const char* name() const override { return "hold"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

// Kick it long and wide, away from our goal: the last resort under pressure.
class ClearGenerator final : public Generator {
  public:
    const char* name() const override { return "clear"; }
    void generate(const State& s, const Context& ctx, std::vector<Candidate>& out) const override;
};

std::vector<std::unique_ptr<Generator>> defaultGenerators();
// The names of the registered generators ("pass", "dribble", ...), and of those the search
// runs by default (defaultGenerators(); the self pass is asked for by name).
std::vector<std::string> generatorNames();
std::vector<std::string> defaultGeneratorNames();
// Generators by name; nullopt (and the offending name in *unknown) for a name not registered.
std::optional<std::vector<std::unique_ptr<Generator>>> makeGenerators(
    const std::vector<std::string>& names, std::string* unknown);

}  // namespace ss2d::chain
