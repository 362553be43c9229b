// Server parameters as announced by rcssserver 19 in "(server_param ...)".
//
// One public field per parameter; the field name is the server's parameter
// name and the initialiser is the rcssserver 19 default, so a ServerParam that
// never saw a message behaves like a stock server. Fields are in the order the
// server sends them (alphabetical).
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "param/param_table.h"

namespace ss2d {

struct ServerParam {
    // ---- Field geometry: fixed in the server, never sent. ----
    static constexpr double PITCH_LENGTH = 105.0;
    static constexpr double PITCH_WIDTH = 68.0;
    static constexpr double PITCH_MARGIN = 5.0;
    static constexpr double CENTER_CIRCLE_R = 9.15;
    static constexpr double PENALTY_AREA_LENGTH = 16.5;
    static constexpr double PENALTY_AREA_WIDTH = 40.32;
    static constexpr double GOAL_AREA_LENGTH = 5.5;
    static constexpr double GOAL_AREA_WIDTH = 18.32;
    static constexpr double GOAL_DEPTH = 2.44;
    static constexpr double PENALTY_SPOT_DIST = 11.0;
    static constexpr double CORNER_ARC_R = 1.0;
    static constexpr double GOAL_POST_RADIUS = 0.06;
    static constexpr double KICK_OFF_CLEAR_DISTANCE = CENTER_CIRCLE_R;
    static constexpr double DEFAULT_GOAL_WIDTH = 14.02;  // goal_width is a parameter

    static constexpr double PITCH_HALF_LENGTH = PITCH_LENGTH * 0.5;
    static constexpr double PITCH_HALF_WIDTH = PITCH_WIDTH * 0.5;
    static constexpr double PENALTY_AREA_HALF_WIDTH = PENALTY_AREA_WIDTH * 0.5;
    static constexpr double GOAL_AREA_HALF_WIDTH = GOAL_AREA_WIDTH * 0.5;
    // x of the penalty-area line on the right (positive) side.
    static constexpr double PENALTY_AREA_X = PITCH_HALF_LENGTH - PENALTY_AREA_LENGTH;
    static constexpr double GOAL_AREA_X = PITCH_HALF_LENGTH - GOAL_AREA_LENGTH;
    // Inside the pitch's lines, at least `margin` metres in from them (a negative margin: up
    // to that far outside them).
    static bool inPitch(double x, double y, double margin = 0.0) {
        return std::fabs(x) < PITCH_HALF_LENGTH - margin &&
               std::fabs(y) < PITCH_HALF_WIDTH - margin;
    }
    // Inside our penalty area (team frame: our goal at x = -PITCH_HALF_LENGTH), the area
    // grown by `margin` on its open sides.
    static bool inOurPenaltyArea(double x, double y, double margin = 0.0) {
        return x < -PENALTY_AREA_X + margin && std::fabs(y) < PENALTY_AREA_HALF_WIDTH + margin;
    }

    // ---- Parameters sent by the server (rcssserver 19 defaults). ----
    double audio_cut_dist = 50.0;
    bool auto_mode = false;
    double back_dash_rate = 0.7;
    bool back_passes = true;
    double ball_accel_max = 2.7;
    double ball_decay = 0.94;
    double ball_rand = 0.05;
    double ball_size = 0.085;
    double ball_speed_max = 3.0;
    double ball_stuck_area = 3.0;
    double ball_weight = 0.2;
    int catch_ban_cycle = 5;
    double catch_probability = 1.0;
    double catchable_area_l = 1.2;
    double catchable_area_w = 1.0;
    double ckick_margin = 1.0;
    int clang_advice_win = 1;
    int clang_define_win = 1;
    int clang_del_win = 1;
    int clang_info_win = 1;
    int clang_mess_delay = 50;
    int clang_mess_per_cycle = 1;
    int clang_meta_win = 1;
    int clang_rule_win = 1;
    int clang_win_size = 300;
    bool coach = false;
    int coach_port = 6001;
    bool coach_w_referee = false;
    int connect_wait = 300;
    double control_radius = 2.0;
    double dash_angle_step = 1.0;
    double dash_power_rate = 0.006;
    double dist_noise_rate = 0.0125;
    int drop_ball_time = 100;
    double effort_dec = 0.005;
    double effort_dec_thr = 0.3;
    double effort_inc = 0.01;
    double effort_inc_thr = 0.6;
    double effort_init = 1.0;
    double effort_min = 0.6;
    int extra_half_time = 100;
    double extra_stamina = 50.0;
    std::string fixed_teamname_l = "";
    std::string fixed_teamname_r = "";
    double focus_dist_noise_rate = 0.0125;
    bool forbid_kick_off_offside = true;
    int foul_cycles = 5;
    double foul_detect_probability = 0.5;
    double foul_exponent = 10.0;
    bool free_kick_faults = true;
    int freeform_send_period = 20;
    int freeform_wait_period = 600;
    bool fullstate_l = false;
    bool fullstate_r = false;
    int game_log_compression = 0;
    bool game_log_dated = true;
    std::string game_log_dir = "./";
    bool game_log_fixed = false;
    std::string game_log_fixed_name = "rcssserver";
    int game_log_version = 6;
    bool game_logging = true;
    int game_over_wait = 100;
    double goal_width = 14.02;
    int goalie_max_moves = 2;
    bool golden_goal = false;
    int half_time = 300;
    int hear_decay = 1;
    int hear_inc = 1;
    int hear_max = 1;
    double illegal_defense_dist_x = 16.5;
    int illegal_defense_duration = 20;
    int illegal_defense_number = 0;
    double illegal_defense_width = 40.32;
    double inertia_moment = 5.0;
    bool keepaway = false;
    double keepaway_length = 20.0;
    bool keepaway_log_dated = true;
    std::string keepaway_log_dir = "./";
    bool keepaway_log_fixed = false;
    std::string keepaway_log_fixed_name = "rcssserver";
    bool keepaway_logging = true;
    int keepaway_start = -1;
    double keepaway_width = 20.0;
    int kick_off_wait = 100;
    double kick_power_rate = 0.027;
    double kick_rand = 0.1;
    double kick_rand_factor_l = 1.0;
    double kick_rand_factor_r = 1.0;
    double kickable_margin = 0.7;
    double land_dist_noise_rate = 0.00125;
    double land_focus_dist_noise_rate = 0.00125;
    std::string landmark_file = "~/.rcssserver-landmark.xml";
    std::string log_date_format = "%Y%m%d%H%M%S-";
    bool log_times = false;
    double max_back_tackle_power = 0.0;
    double max_catch_angle = 90.0;
    double max_dash_angle = 180.0;
    double max_dash_power = 100.0;
    int max_goal_kicks = 3;
    double max_tackle_power = 100.0;
    double maxmoment = 180.0;
    double maxneckang = 90.0;
    double maxneckmoment = 180.0;
    double maxpower = 100.0;
    double min_catch_angle = -90.0;
    double min_dash_angle = -180.0;
    double min_dash_power = 0.0;
    double minmoment = -180.0;
    double minneckang = -90.0;
    double minneckmoment = -180.0;
    double minpower = -100.0;
    int nr_extra_halfs = 2;
    int nr_normal_halfs = 2;
    double offside_active_area_size = 2.5;
    double offside_kick_margin = 9.15;
    int olcoach_port = 6002;
    bool old_coach_hear = false;
    bool pen_allow_mult_kicks = true;
    int pen_before_setup_wait = 10;
    bool pen_coach_moves_players = true;
    double pen_dist_x = 42.5;
    int pen_max_extra_kicks = 5;
    double pen_max_goalie_dist_x = 14.0;
    int pen_nr_kicks = 5;
    bool pen_random_winner = false;
    int pen_ready_wait = 10;
    int pen_setup_wait = 70;
    int pen_taken_wait = 150;
    bool penalty_shoot_outs = true;
    double player_accel_max = 1.0;
    double player_decay = 0.4;
    double player_rand = 0.1;
    double player_size = 0.3;
    double player_speed_max = 1.05;
    double player_speed_max_min = 0.75;
    double player_weight = 60.0;
    int point_to_ban = 5;
    int point_to_duration = 20;
    int port = 6000;
    double prand_factor_l = 1.0;
    double prand_factor_r = 1.0;
    bool profile = false;
    bool proper_goal_kicks = false;
    double quantize_step = 0.1;
    double quantize_step_l = 0.01;
    bool record_messages = false;
    double recover_dec = 0.002;
    double recover_dec_thr = 0.3;
    double recover_init = 1.0;
    double recover_min = 0.5;
    int recv_step = 10;
    double red_card_probability = 0.0;
    int say_coach_cnt_max = 128;
    int say_coach_msg_size = 128;
    int say_msg_size = 10;
    bool send_comms = false;
    int send_step = 150;
    int send_vi_step = 100;
    int sense_body_step = 100;
    double side_dash_rate = 0.4;
    int simulator_step = 100;
    int slow_down_factor = 1;
    double slowness_on_top_for_left_team = 1.0;
    double slowness_on_top_for_right_team = 1.0;
    double stamina_capacity = 130600.0;
    double stamina_inc_max = 45.0;
    double stamina_max = 8000.0;
    int start_goal_l = 0;
    int start_goal_r = 0;
    double stopped_ball_vel = 0.01;
    int synch_micro_sleep = 1;
    bool synch_mode = false;
    int synch_offset = 60;
    int synch_see_offset = 0;
    double tackle_back_dist = 0.0;
    int tackle_cycles = 10;
    double tackle_dist = 2.0;
    double tackle_exponent = 6.0;
    double tackle_power_rate = 0.027;
    double tackle_rand_factor = 2.0;
    double tackle_width = 1.25;
    bool team_actuator_noise = false;
    std::string team_l_start = "";
    std::string team_r_start = "";
    int text_log_compression = 0;
    bool text_log_dated = true;
    std::string text_log_dir = "./";
    bool text_log_fixed = false;
    std::string text_log_fixed_name = "rcssserver";
    bool text_logging = true;
    bool use_offside = true;
    bool verbose = false;
    double visible_angle = 90.0;
    double visible_distance = 3.0;
    double wind_ang = 0.0;
    double wind_dir = 0.0;
    double wind_force = 0.0;
    bool wind_none = false;
    double wind_rand = 0.0;
    bool wind_random = false;

    // ---- Access by name. ----
    SetResult set(std::string_view name, std::string_view value);
    // Applies every pair; returns the names that were unknown or had a bad value.
    std::vector<std::string> apply(const ParamList& values);
    // Current value as text (strings quoted), or nullopt for an unknown name.
    std::optional<std::string> get(std::string_view name) const;
    void forEach(const ParamVisitor& visit) const;
    static bool has(std::string_view name);
    static std::size_t paramCount();
    static std::vector<std::string_view> names();

    // ---- Derived values. ----
    double goalHalfWidth() const { return goal_width * 0.5; }
    // Kickable distance (centre to centre) of the default player type.
    double kickableArea() const { return player_size + kickable_margin + ball_size; }
    double controlRadiusWidth() const { return control_radius - player_size; }
    // Reach of the default goalie's catch: far corner of the catch rectangle.
    double catchableArea() const;
    // half_time is sent in seconds; these are simulation cycles.
    int halfTimeCycles() const;
    int extraHalfTimeCycles() const;
};

}  // namespace ss2d
