#include "agent/coach_agent.h"

#include <iostream>

#include "protocol/command.h"
#include "protocol/overloaded.h"
#include "protocol/parser.h"

namespace ss2d {

CoachAgent::CoachAgent(CoachConfig config)
    : config_(std::move(config)),
      game_(world_.game()),
      session_("sample_coach", [this] { return game_.time.cycle; }) {
    game_.team_name = config_.team_name;
}

CoachAgent::~CoachAgent() = default;

int CoachAgent::run() {
    std::string error;
    const std::string stem = config_.team_name + "-coach";
    if (!session_.open(config_, stem, &error)) {
        std::cerr << "sample_coach: " << error << '\n';
        return 1;
    }
    const volatile int* stop = installStopHandler();
    if (!session_.greet(
            command::coachInit(config_.team_name, config_.client_version),
            config_.server_wait_seconds,
            [this](const std::string& text) { return handle(text) && accepted_; }, stop)) {
        return 1;
    }
    session_.nameLog(stem);
    if (config_.debug &&
        !debug_log_.open(config_.log_dir, config_.team_name, 12, config_.debug_levels, &error)) {
        std::cerr << "sample_coach: " << error << '\n';
    }
    session_.send(command::eye(true));
    onInit();

    int exit_code =
        session_.loop(config_.server_wait_seconds, stop,
                      {[] { return kMaxWaitMs; }, [this](const std::string& text) { handle(text); },
                       [] {}, [this] { return game_.game_over; }});
    session_.send(command::coachBye());
    debug_log_.flush();
    if (const int replay_code = session_.finish(); replay_code != 0) exit_code = replay_code;
    if (health_.parse_failures > 0 || health_.server_errors > 0) {
        std::cerr << "sample_coach: " << health_.parse_failures << " unparsable messages, "
                  << health_.server_errors << " server errors\n";
    }
    return exit_code;
}

bool CoachAgent::handle(const std::string& text) {
    auto parsed = parseCoachMessage(text);
    if (!parsed.ok()) {
        ++health_.parse_failures;
        if (session_.firstTime(std::string(messageKeyword(text)) + ": " + parsed.error.reason)) {
            std::cerr << "sample_coach: skipped a message the parser rejects ("
                      << parsed.error.reason << "): " << text.substr(0, 120) << '\n';
        }
        return false;
    }
    updateGameState(*parsed.value);
    onMessage(*parsed.value);
    if (!accepted_) return true;
    if (synchMode() ? std::holds_alternative<ThinkMessage>(*parsed.value)
                    : std::holds_alternative<SeeGlobalMessage>(*parsed.value)) {
        act();
    }
    return true;
}

void CoachAgent::updateGameState(const CoachMessage& message) {
    world_.handle(message);
    std::visit(Overloaded{
                   [&](const CoachInitMessage&) { accepted_ = true; },
                   [&](const SeeGlobalMessage&) { debug_log_.setTime(game_.time); },
                   [&](const ErrorMessage& m) {
                       ++health_.server_errors;
                       if (session_.firstTime("error " + m.text)) {
                           std::cerr << "sample_coach: server error: " << m.text << '\n';
                       }
                   },
                   [&](const WarningMessage& m) {
                       ++health_.server_warnings;
                       debug_log_.text(DebugLog::kSystem, "server warning: " + m.text);
                   },
                   [&](const auto&) {},
               },
               message);
}

void CoachAgent::act() {
    if (!synchMode() && decided_cycle_ == game_.time.cycle && game_.time.stopped == 0) return;
    decided_cycle_ = game_.time.cycle;
    ++health_.decisions;
    std::vector<std::string> commands;
    decide(commands);
    for (const auto& c : commands) session_.send(c);
    if (synchMode()) session_.send(command::coachDone());
}

}  // namespace ss2d
