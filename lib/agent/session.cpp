#include "agent/session.h"

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "protocol/parser.h"

namespace ss2d {

namespace {
volatile int g_stop_requested = 0;
void onSignal(int) {
    g_stop_requested = 1;
}
}  // namespace

const volatile int* installStopHandler() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    return &g_stop_requested;
}

bool Session::open(const AgentConfig& config, const std::string& replay_stem, std::string* error) {
    log_dir_ = config.log_dir;
    if (config.offline_client_mode) {
        const std::string path =
            config.offline_log.empty() ? log_dir_ + "/" + replay_stem + ".ocl" : config.offline_log;
        auto replay = ReplayTransport::open(path, error);
        if (!replay) return false;
        replay->setCycleSource(cycle_);
        replay_ = replay.get();
        transport_ = std::move(replay);
        return true;
    }

    auto client = UdpClient::open(config.host, static_cast<std::uint16_t>(config.port), error);
    if (!client) return false;
    transport_ = std::make_unique<UdpTransport>(std::move(*client));

    if (config.offline_logging) {
        pending_log_path_ = log_dir_ + "/" + config.team_name + "-connecting-" +
                            std::to_string(::getpid()) + ".ocl";
        auto writer = std::make_unique<OfflineLogWriter>();
        if (!writer->open(pending_log_path_,
                          program_ + " " + std::string(kOfflineLogTeamKey) + config.team_name)) {
            if (error) *error = "cannot write offline log '" + pending_log_path_ + "'";
            return false;
        }
        transport_ =
            std::make_unique<RecordingTransport>(std::move(transport_), std::move(writer), cycle_);
    }
    return true;
}

void Session::send(const std::string& datagram) {
    if (datagram.empty()) return;
    if (!transport_->send(datagram) && firstTime("send-failure")) {
        std::cerr << program_ << ": failed to send to the server\n";
    }
}

void Session::nameLog(const std::string& stem) {
    if (pending_log_path_.empty()) return;
    std::error_code ec;
    std::filesystem::rename(pending_log_path_, log_dir_ + "/" + stem + ".ocl", ec);
    if (ec) std::cerr << program_ << ": cannot rename offline log: " << ec.message() << '\n';
    pending_log_path_.clear();
}

bool Session::greet(const std::string& hello, double wait_seconds,
                    const std::function<bool(const std::string&)>& handle,
                    const volatile int* stop_flag) {
    double waited_ms = 0.0;
    double since_hello_ms = 1e9;
    while (waited_ms < wait_seconds * 1000.0 && !*stop_flag) {
        if (since_hello_ms >= 1000.0) {
            send(hello);
            since_hello_ms = 0.0;
        }
        Incoming in = transport_->receive(kMaxWaitMs);
        if (in.kind == Incoming::Kind::Closed) {
            std::cerr << program_ << ": connection closed before init: " << in.text << '\n';
            return false;
        }
        if (in.kind == Incoming::Kind::Timeout) {
            waited_ms += kMaxWaitMs;
            since_hello_ms += kMaxWaitMs;
            continue;
        }
        if (handle(in.text)) return true;
        if (messageKeyword(in.text) == "error") {
            std::cerr << program_ << ": the server refused " << hello << ": " << in.text << '\n';
            return false;
        }
    }
    std::cerr << program_ << ": no answer from the server within " << wait_seconds << " s\n";
    return false;
}

int Session::loop(double wait_seconds, const volatile int* stop_flag, const LoopHooks& hooks) {
    double silent_ms = 0.0;
    while (!*stop_flag && !hooks.finished()) {
        const int wait = hooks.wait_ms();
        Incoming in = transport_->receive(wait);
        if (in.kind == Incoming::Kind::Closed) {
            if (!replaying()) {
                std::cerr << program_ << ": connection lost: " << in.text << '\n';
                return 3;
            }
            return 0;
        }
        if (in.kind == Incoming::Kind::Timeout) {
            silent_ms += wait;
            hooks.on_timeout();
            if (silent_ms >= wait_seconds * 1000.0) {
                std::cerr << program_ << ": server silent for " << wait_seconds << " s, leaving\n";
                return 3;
            }
            continue;
        }
        silent_ms = 0.0;
        hooks.on_message(in.text);
    }
    return 0;
}

int Session::finish() {
    if (!replay_) return 0;
    replay_->finish();
    const auto& mm = replay_->mismatches();
    if (mm.empty()) return 0;
    std::cerr << program_ << ": replay diverged from the recording in " << mm.size() << " of "
              << replay_->sentCount() << " sends; first at cycle " << mm.front().cycle
              << ":\n  recorded: " << mm.front().expected << "\n  replayed: " << mm.front().actual
              << '\n';
    return 4;
}

}  // namespace ss2d
