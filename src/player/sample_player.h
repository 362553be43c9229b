#pragma once

#include <memory>

#include "action/kick_table.h"
#include "agent/player_agent.h"
#include "chain_action/chain_search.h"
#include "comm/say_codec.h"
#include "strategy.h"
#include "talk.h"

namespace ss2d {

// The team's player. For now a deliberately simple behaviour on the world model and the skills
// (lib/action): take the kick-off position, intercept the ball when nobody of ours gets there
// sooner, dribble toward the opponent goal and shoot from close, keep a shape otherwise; the
// goalie guards the goal and catches. The neck keeps the ball (and stale players) in view and
// the view width follows the ball's distance and the play.
class SamplePlayer final : public PlayerAgent {
  public:
    SamplePlayer(PlayerConfig config, Strategy strategy, chain::ChainSearch search = {})
        : PlayerAgent(std::move(config)),
          strategy_(std::move(strategy)),
          search_(std::move(search)) {}
    // Team talk: false, only the player at the ball speaks; true, everyone shares his sight
    // of the players too (--talk share).
    void setShareSight(bool share) { share_sight_ = share; }

  protected:
    void decide(CommandBuffer& commands) override;

  private:
    bool goalie() const { return config().goalie; }
    // Our role is a defender's (Strategy::isDefenderRole): he keeps goal-side.
    bool isDefender() const;
    // The uniform number of an intercept table entry's player (0 when unknown).
    int unumOf(const InterceptResult& r) const;
    // Where the formation of the situation puts us, for the ball's position.
    Vector2D homePosition() const { return strategy_.homePosition(world(), game().unum); }
    // The ball holder's plan: the chain-action search, its first action executed by the skills.
    bool playTheBall(CommandBuffer& commands);
    // Our restart: the taker walks to the ball, waits for the others, then plays it.
    bool takeSetPlay(CommandBuffer& commands);
    // `max_kicks` caps a kick sequence (what is left of one under way).
    bool execute(const chain::Action& action, CommandBuffer& commands, int max_kicks = 3);

    void decideGoalie(CommandBuffer& commands);
    // After a catch: the goalie moves with the ball to goalieRestartSpot() (once a free kick).
    bool goalieMoveAfterCatch(CommandBuffer& commands);
    bool goalie_moved_ = false;
    void playPenalty(CommandBuffer& commands);
    void decideFieldPlayer(CommandBuffer& commands);
    bool kickTowardGoal(CommandBuffer& commands);
    // Built for our player type on first use (and again if the type changes).
    const KickTable& kickTable();
    void goTo(const Vector2D& target, double tolerance, double power, CommandBuffer& commands);
    double positioningPower(const Vector2D& target);
    // Tackle the ball away from an opponent when the success probability is high enough.
    bool tackle(CommandBuffer& commands);
    static constexpr double kTackleProb = 0.95;
    static constexpr double kLastChanceTackleProb = 0.7;  // within 20 m of our goal
    // Defenders: the home position pulled goal-side of the attackers near it (marking is
    // markTarget()'s).
    Vector2D defensivePosition(const Vector2D& home) const;
    // Their ball: the spot of the opponent this player marks in the team's assignment, if any.
    std::optional<Vector2D> markTarget() const;
    // Our ball, off the ball: a spot near home the holder can pass to (unmark.h), or home.
    Vector2D unmarkedPosition(const Vector2D& home);
    bool goalieInterceptShot(CommandBuffer& commands);
    // The ball (in play) crosses our goal line between the posts, give or take 2 m.
    bool headingIntoOurGoal() const;
    // The say message of this cycle (lib/comm), if we have something worth telling.
    void say(CommandBuffer& commands);
    void sayBall(CommandBuffer& commands);
    void shareSight(CommandBuffer& commands);
    // The fastest of us to the ball by our table, or the one who has it: he tells the ball.
    bool atBall() const;
    // Encodes and sets the say; the indices of the items that went in (none if nothing did).
    std::vector<std::size_t> sendSay(const std::vector<comm::Item>& items,
                                     CommandBuffer& commands) const;
    bool share_sight_ = false;
    SightTeller sight_teller_;
    double staminaToReport() const;
    bool tiredReportDue() const;
    void turn(double angle, CommandBuffer& commands);
    void scan(CommandBuffer& commands);
    void lookAtBall(CommandBuffer& commands);
    bool ourSetPlay() const;
    bool theirSetPlay() const;
    bool restartLock();
    double nearestOpponentToBall() const;

    Strategy strategy_;
    chain::ChainSearch search_;
    chain::ChainSearch restart_search_{
        restartGenerators(), chain::FieldEvaluator(), {2, 300, 40000, 30.0}};
    static std::vector<std::unique_ptr<chain::Generator>> restartGenerators();
    // The kick sequence being played (the chain's first action), continued next cycle.
    struct Commitment {
        chain::Action action;
        int cycle = 0;       // when the last kick of it was sent
        int kicks_left = 0;  // kicks it may still take
    };
    std::optional<Commitment> committed_;
    // Consecutive cycles the ball was held (HoldBall), for the chain's hold penalty.
    static constexpr double kHoldPenaltyPerCycle = 2.0;
    static constexpr int kFreeHoldCycles = 2;
    static constexpr int kMaxFallbackHold = 10;  // own third, nothing found: then clear
    int hold_streak_ = 0;
    int last_hold_cycle_ = -100;
    void noteHold(bool held) {
        hold_streak_ = held ? hold_streak_ + 1 : 0;
        last_hold_cycle_ = held ? game().time.cycle : -100;
    }
    bool recovering_ = false;
    int our_penalties_ = 0;  // our kicks of the shoot-out so far (this one included)
    PlayMode last_penalty_setup_ = PlayMode::PlayOn;
    // Whether a teammate (not self) played the ball last (the goalie's back-pass rule).
    bool last_touch_ours_ = false;
    void trackLastTouch();
    static constexpr int kSetPlayHandOver = 40;  // see takeSetPlay()
    // Cycles a restart waits for the others to take their places; the goalie's (goal kick,
    // free kick after a catch) longer, as his teammates run 20-30 m upfield to theirs.
    static constexpr int kRestartWait = 15;
    static constexpr int kGoalieRestartWait = 40;
    // Behind this x the ball is passed or cleared, never dribbled (see playTheBall()).
    static constexpr double kDefensiveZoneX = -30.0;
    std::optional<Vector2D> last_unmark_;
    // The deepest a defender stands in open play (a step in front of the goal area line).
    static constexpr double kDeepestLine = -46.5;
    int set_play_kick_cycle_ = -1;  // when we last restarted play with a kick
    int mode_since_ = 0;            // cycle the current play mode began
    PlayMode last_mode_ = PlayMode::BeforeKickOff;
    // Where the neck looks this cycle instead of its usual choice (set by lookBeforeKick).
    std::optional<Vector2D> look_point_;
    bool lookBeforeKick(const Vector2D& target, CommandBuffer& commands);
    static constexpr int kOwnThirdSafeMargin = 2;     // cycles, for a pass or dribble there
    static constexpr double kOwnThirdSafeX = -25.0;   // ... behind this x
    static constexpr double kLookUnseenCycles = 6.0;  // mean over the lane's +-15 degrees
    static constexpr int kLookSpareCycles = 2;        // their fastest at least this far off
    static constexpr int kLookTurnSpareCycles = 4;    // to turn for a lane behind us
    std::optional<comm::PassItem> announced_pass_;    // told to the receiver next
    std::unique_ptr<KickTable> kick_table_;
};

}  // namespace ss2d
