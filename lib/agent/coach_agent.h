#pragma once

#include "agent/options.h"
#include "agent/player_agent.h"
#include "agent/session.h"
#include "debug/debug_log.h"
#include "protocol/command_buffer.h"
#include "protocol/messages.h"
#include "world/coach_world.h"

namespace ss2d {

// The online coach's main loop: connects to the coach port, turns the eye on (see_global every
// cycle), keeps the GameState and calls decide() once per cycle: on (think) in synch mode, on
// see_global in real time. The coach's commands (change_player_type, freeform say, ...) are
// sent as separate datagrams, as the server reads one coach command per message.
class CoachAgent {
  public:
    explicit CoachAgent(CoachConfig config);
    virtual ~CoachAgent();
    CoachAgent(const CoachAgent&) = delete;
    CoachAgent& operator=(const CoachAgent&) = delete;

    // Same exit codes as PlayerAgent::run().
    int run();
    const AgentHealth& health() const { return health_; }

  protected:
    virtual void onMessage(const CoachMessage& message) { (void)message; }
    virtual void onInit() {}
    // Appends whole commands, each sent as its own datagram.
    virtual void decide(std::vector<std::string>& commands) = 0;

    const CoachConfig& config() const { return config_; }
    const GameState& game() const { return world_.game(); }
    const CoachWorld& world() const { return world_; }
    DebugLog& debugLog() { return debug_log_; }
    bool synchMode() const { return world_.game().server_param.synch_mode; }
    void send(const std::string& command) { session_.send(command); }

  private:
    bool handle(const std::string& text);
    void updateGameState(const CoachMessage& message);
    void act();

    CoachConfig config_;
    CoachWorld world_;
    GameState& game_;  // world_.game()
    AgentHealth health_;
    DebugLog debug_log_;
    Session session_;
    int decided_cycle_ = -1;
    bool accepted_ = false;
};

}  // namespace ss2d
