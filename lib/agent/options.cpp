#include "agent/options.h"

#include <boost/program_options.hpp>
#include <fstream>
#include <ostream>

#include "world/world_model.h"

namespace po = boost::program_options;

namespace ss2d {

namespace {

void addCommon(po::options_description& desc, AgentConfig& c) {
    // clang-format off
    desc.add_options()
        ("help", "print this help and exit")
        ("config", po::value<std::string>(), "read options from this file (name = value lines)")
        ("host", po::value(&c.host)->default_value(c.host), "server host")
        ("port", po::value(&c.port)->default_value(c.port), "server port")
        ("team", po::value(&c.team_name)->default_value(c.team_name), "team name")
        ("client-version", po::value(&c.client_version)->default_value(c.client_version),
         "protocol version sent in init (18 or 19)")
        ("log-dir", po::value(&c.log_dir)->default_value(c.log_dir),
         "directory for debug and offline logs")
        ("debug", po::bool_switch(&c.debug), "write a soccerwindow2 debug log <team>-<unum>.log")
        ("debug-levels", po::value(&c.debug_levels)->default_value(c.debug_levels),
         "bit mask of debug log levels")
        ("offline-logging", po::bool_switch(&c.offline_logging),
         "record every message and command to <log-dir>/<team>-<unum>.ocl")
        ("offline-client-mode", po::bool_switch(&c.offline_client_mode),
         "replay a recorded session instead of connecting")
        ("offline-log", po::value(&c.offline_log), "the recorded session to replay")
        ("server-wait", po::value(&c.server_wait_seconds)->default_value(c.server_wait_seconds),
         "seconds of server silence before giving up");
    // clang-format on
}

template <class Config>
ParsedOptions<Config> parseWith(int argc, const char* const* argv, po::options_description& desc,
                                Config& c, std::ostream& out, std::ostream& err,
                                const char* program) {
    ParsedOptions<Config> result;
    try {
        po::variables_map vm;
        po::store(po::command_line_parser(argc, argv).options(desc).run(), vm);
        if (vm.count("help")) {
            out << "Usage: " << program << " [options]\n" << desc << '\n';
            return result;
        }
        if (vm.count("config")) {
            const std::string path = vm["config"].as<std::string>();
            std::ifstream in(path);
            if (!in) {
                err << program << ": cannot open config file '" << path << "'\n";
                result.exit_code = 2;
                return result;
            }
            // Command-line values stored first win over the file's.
            po::store(po::parse_config_file(in, desc), vm);
        }
        po::notify(vm);
    } catch (const po::error& e) {
        err << program << ": " << e.what() << "\nTry '" << program << " --help'.\n";
        result.exit_code = 2;
        return result;
    }
    if (c.port <= 0 || c.port > 65535) {
        err << program << ": --port must be in 1..65535, got " << c.port << '\n';
        result.exit_code = 2;
        return result;
    }
    if (c.client_version < 18 || c.client_version > 19) {
        err << program << ": --client-version must be 18 or 19, got " << c.client_version << '\n';
        result.exit_code = 2;
        return result;
    }
    if (c.team_name.empty() || c.team_name.size() > 15 ||
        c.team_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                      "0123456789_-") != std::string::npos) {
        err << program << ": --team must be 1-15 characters of [-_a-zA-Z0-9], got '" << c.team_name
            << "'\n";
        result.exit_code = 2;
        return result;
    }
    if (c.server_wait_seconds <= 0.0) {
        err << program << ": --server-wait must be positive\n";
        result.exit_code = 2;
        return result;
    }
    result.config = c;
    return result;
}

}  // namespace

ParsedOptions<PlayerConfig> parsePlayerOptions(int argc, const char* const* argv, std::ostream& out,
                                               std::ostream& err,
                                               const po::options_description* team) {
    PlayerConfig c;
    po::options_description desc("sample_player options");
    addCommon(desc, c);
    // clang-format off
    desc.add_options()
        ("goalie", po::bool_switch(&c.goalie), "connect as the goalie")
        ("unum", po::value(&c.unum)->default_value(c.unum),
         "uniform number (for --reconnect and to find the replay log)")
        ("reconnect", po::bool_switch(&c.reconnect), "reconnect as --unum")
        ("see-wait-ms", po::value(&c.see_wait_ms)->default_value(c.see_wait_ms),
         "real-time mode: wait this long after sense_body for the cycle's see")
        ("use-fullstate", po::bool_switch(&c.use_fullstate),
         "use fullstate messages when the server sends them")
        ("fullstate-use", po::value(&c.fullstate_use)->default_value(c.fullstate_use),
         "with --use-fullstate, take: all (ball, self, players), players (only them), seen "
         "(players as of when last in our view), shared (in any teammate's view), shared-ball "
         "(shared while within 3 m of the ball, else seen), ball (only the ball), opponents, "
         "teammates (only that side's players)")
        ("formation-dir", po::value(&c.formation_dir)->default_value(c.formation_dir),
         "directory of formation files")
        ("think-log", po::bool_switch(&c.think_log),
         "write per-cycle think time (thread CPU ms) to <log-dir>/<team>-<unum>-think.csv");
    // clang-format on
    if (team) desc.add(*team);
    auto parsed = parseWith(argc, argv, desc, c, out, err, "sample_player");
    if (parsed.config) {
        const PlayerConfig& p = *parsed.config;
        if (p.unum < 0 || p.unum > 11) {
            err << "sample_player: --unum must be in 0..11, got " << p.unum << '\n';
            return {std::nullopt, 2};
        }
        if (p.reconnect && p.unum == 0) {
            err << "sample_player: --reconnect needs --unum\n";
            return {std::nullopt, 2};
        }
        if (p.offline_client_mode && p.offline_log.empty() && p.unum == 0) {
            err << "sample_player: --offline-client-mode needs --offline-log FILE or --unum\n";
            return {std::nullopt, 2};
        }
        const auto fullstate_use = parseFullstateUse(p.fullstate_use);
        if (!fullstate_use || *fullstate_use == FullstateUse::None) {
            err << "sample_player: --fullstate-use must be all, players, seen, shared, "
                   "shared-ball, ball, opponents or teammates, got '"
                << p.fullstate_use << "'\n";
            return {std::nullopt, 2};
        }
        if (p.see_wait_ms < 0 || p.see_wait_ms > 90) {
            err << "sample_player: --see-wait-ms must be in 0..90\n";
            return {std::nullopt, 2};
        }
    }
    return parsed;
}

ParsedOptions<CoachConfig> parseCoachOptions(int argc, const char* const* argv, std::ostream& out,
                                             std::ostream& err) {
    CoachConfig c;
    po::options_description desc("sample_coach options");
    addCommon(desc, c);
    // clang-format off
    desc.add_options()
        ("no-team-graphic", po::bool_switch()->notifier([&c](bool v) { c.use_team_graphic = !v; }),
         "do not send the team graphic");
    // clang-format on
    return parseWith(argc, argv, desc, c, out, err, "sample_coach");
}

}  // namespace ss2d
