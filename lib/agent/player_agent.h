#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/options.h"
#include "agent/session.h"
#include "debug/debug_log.h"
#include "protocol/command_buffer.h"
#include "protocol/messages.h"
#include "world/game_state.h"
#include "world/world_model.h"

namespace ss2d {

// Counts of what went wrong, for the log and the exit report.
struct AgentHealth {
    int parse_failures = 0;
    int server_errors = 0;
    int server_warnings = 0;
    int decisions = 0;
};

// Per-cycle think time: thread CPU time spent on a cycle's messages (parsing, world update)
// and its decision, up to the commands leaving.
class ThinkClock {
  public:
    static double threadMs();
    void add(double ms) { pending_ += ms; }
    // The part of it spent deciding (already counted by add()): a slow cycle then tells
    // whether the world update or the decision took the time.
    void addDecision(double ms) { pending_decide_ += ms; }
    // The cycle is decided: close its account.
    void closeCycle(int cycle) {
        cycles_.push_back(cycle);
        ms_.push_back(pending_);
        decide_ms_.push_back(pending_decide_);
        pending_ = 0.0;
        pending_decide_ = 0.0;
    }
    const std::vector<double>& perCycle() const { return ms_; }
    // mean, p99 and max in milliseconds.
    struct Summary {
        double mean = 0.0, p99 = 0.0, max = 0.0;
        std::size_t cycles = 0;
    };
    Summary summary() const;
    bool writeCsv(const std::string& path) const;

  private:
    double pending_ = 0.0;
    double pending_decide_ = 0.0;
    std::vector<int> cycles_;
    std::vector<double> ms_;
    std::vector<double> decide_ms_;
};

// The player's main loop. It owns the transport (live UDP, recording, or offline replay),
// parses every message, keeps the GameState, and calls decide() once per cycle:
//  - synch mode: on (think), then sends the commands and (done);
//  - real-time mode: on sense_body, or when the cycle's see arrives if one is due (synch_see
//    timing, v18+), or after --see-wait-ms at most, so the commands leave early in the cycle.
// Subclasses (the team, in src/) see every parsed message through onMessage() and decide.
class PlayerAgent {
  public:
    explicit PlayerAgent(PlayerConfig config);
    virtual ~PlayerAgent();
    PlayerAgent(const PlayerAgent&) = delete;
    PlayerAgent& operator=(const PlayerAgent&) = delete;

    // Connects (or opens the replay), plays until the game ends or the server goes silent.
    // Returns the process exit code: 0 normal end, 1 setup error, 3 server lost,
    // 4 replay diverged from the recording.
    int run();

    const AgentHealth& health() const { return health_; }
    const ThinkClock& thinkClock() const { return think_; }

  protected:
    // Called for every parsed message after the agent's own bookkeeping.
    virtual void onMessage(const PlayerMessage& message) { (void)message; }
    // Called once the server has accepted us (side and unum known).
    virtual void onInit() {}
    // One decision per cycle.
    virtual void decide(CommandBuffer& commands) = 0;

    const PlayerConfig& config() const { return config_; }
    const GameState& game() const { return world_.game(); }
    const WorldModel& world() const { return world_; }
    DebugLog& debugLog() { return debug_log_; }
    bool synchMode() const { return world_.game().server_param.synch_mode; }

  private:
    bool handle(const std::string& text);
    bool handleTimed(const std::string& text);
    void updateGameState(const PlayerMessage& message);
    void act();
    bool seeDueThisCycle() const;
    void reportParseFailure(const std::string& text, const std::string& reason);

    PlayerConfig config_;
    WorldModel world_;
    GameState& game_;  // world_.game()
    AgentHealth health_;
    ThinkClock think_;
    bool in_handle_ = false;
    bool decided_in_handle_ = false;
    DebugLog debug_log_;
    Session session_;

    // Real-time decision timing.
    int last_sense_cycle_ = -1;
    int last_see_cycle_ = -1;
    int decided_cycle_ = -1;
    bool waiting_for_see_ = false;
    ViewWidth view_width_ = ViewWidth::Normal;
};

}  // namespace ss2d
