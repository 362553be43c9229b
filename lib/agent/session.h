#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>

#include "agent/options.h"
#include "agent/transport.h"

namespace ss2d {

// The connection side of an agent, shared by player and coach: picks the transport (live UDP,
// live UDP with offline logging, or offline replay), names the offline log after the uniform
// number once it is known, and checks at the end that a replay reproduced every recorded send.
class Session {
  public:
    // program: "sample_player" or "sample_coach", used in messages.
    // log_stem: the replay log's name without extension when the unum is known (e.g. "team-3"
    // or "team-coach"); empty when it is not known yet.
    Session(std::string program, std::function<int()> cycle)
        : program_(std::move(program)), cycle_(std::move(cycle)) {}

    bool open(const AgentConfig& config, const std::string& replay_stem, std::string* error);

    void send(const std::string& datagram);
    Incoming receive(int timeout_ms) { return transport_->receive(timeout_ms); }
    bool replaying() const { return replay_ != nullptr; }

    // Live recording: moves the log to <log_dir>/<stem>.ocl once the stem is known.
    void nameLog(const std::string& stem);

    // Ends the session; returns 4 if a replay diverged from its recording (reported), else 0.
    int finish();

    // Says `hello` until the server answers (every second, for up to wait_seconds, since UDP
    // may lose it or the server may still be starting). Each message goes to handle(), which
    // returns true once the agent has been accepted; a reply starting "(error" ends the wait.
    bool greet(const std::string& hello, double wait_seconds,
               const std::function<bool(const std::string&)>& handle,
               const volatile int* stop_flag);

    // The receive loop of a connected agent, until `finished()` says so, a stop is requested,
    // the connection closes, or the server is silent for `wait_seconds`. Each message goes to
    // `on_message`; each time-out (after `wait_ms()` milliseconds) to `on_timeout`. Returns the
    // exit code: 0, or 3 when the server was lost.
    struct LoopHooks {
        std::function<int()> wait_ms;
        std::function<void(const std::string&)> on_message;
        std::function<void()> on_timeout;
        std::function<bool()> finished;
    };
    int loop(double wait_seconds, const volatile int* stop_flag, const LoopHooks& hooks);

    // True the first time `key` is seen: report a kind of problem once, not every cycle.
    bool firstTime(const std::string& key) { return reported_.insert(key).second; }

  private:
    std::string program_;
    std::function<int()> cycle_;
    std::unique_ptr<Transport> transport_;
    ReplayTransport* replay_ = nullptr;  // view of transport_ when replaying
    std::string log_dir_;
    std::string pending_log_path_;
    std::set<std::string> reported_;
};

// Longest single wait: short enough to notice a stop request and to count server silence.
inline constexpr int kMaxWaitMs = 100;

// SIGINT/SIGTERM set this flag; the loops check it and leave politely (bye).
const volatile int* installStopHandler();

}  // namespace ss2d
