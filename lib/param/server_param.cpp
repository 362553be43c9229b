#include "param/server_param.h"

#include <cmath>

namespace ss2d {
namespace {

using Table = param_detail::BindingTable<ServerParam>;

const Table& table() {
    static const Table t{
        {"audio_cut_dist", &ServerParam::audio_cut_dist},
        {"auto_mode", &ServerParam::auto_mode},
        {"back_dash_rate", &ServerParam::back_dash_rate},
        {"back_passes", &ServerParam::back_passes},
        {"ball_accel_max", &ServerParam::ball_accel_max},
        {"ball_decay", &ServerParam::ball_decay},
        {"ball_rand", &ServerParam::ball_rand},
        {"ball_size", &ServerParam::ball_size},
        {"ball_speed_max", &ServerParam::ball_speed_max},
        {"ball_stuck_area", &ServerParam::ball_stuck_area},
        {"ball_weight", &ServerParam::ball_weight},
        {"catch_ban_cycle", &ServerParam::catch_ban_cycle},
        {"catch_probability", &ServerParam::catch_probability},
        {"catchable_area_l", &ServerParam::catchable_area_l},
        {"catchable_area_w", &ServerParam::catchable_area_w},
        {"ckick_margin", &ServerParam::ckick_margin},
        {"clang_advice_win", &ServerParam::clang_advice_win},
        {"clang_define_win", &ServerParam::clang_define_win},
        {"clang_del_win", &ServerParam::clang_del_win},
        {"clang_info_win", &ServerParam::clang_info_win},
        {"clang_mess_delay", &ServerParam::clang_mess_delay},
        {"clang_mess_per_cycle", &ServerParam::clang_mess_per_cycle},
        {"clang_meta_win", &ServerParam::clang_meta_win},
        {"clang_rule_win", &ServerParam::clang_rule_win},
        {"clang_win_size", &ServerParam::clang_win_size},
        {"coach", &ServerParam::coach},
        {"coach_port", &ServerParam::coach_port},
        {"coach_w_referee", &ServerParam::coach_w_referee},
        {"connect_wait", &ServerParam::connect_wait},
        {"control_radius", &ServerParam::control_radius},
        {"dash_angle_step", &ServerParam::dash_angle_step},
        {"dash_power_rate", &ServerParam::dash_power_rate},
        {"dist_noise_rate", &ServerParam::dist_noise_rate},
        {"drop_ball_time", &ServerParam::drop_ball_time},
        {"effort_dec", &ServerParam::effort_dec},
        {"effort_dec_thr", &ServerParam::effort_dec_thr},
        {"effort_inc", &ServerParam::effort_inc},
        {"effort_inc_thr", &ServerParam::effort_inc_thr},
        {"effort_init", &ServerParam::effort_init},
        {"effort_min", &ServerParam::effort_min},
        {"extra_half_time", &ServerParam::extra_half_time},
        {"extra_stamina", &ServerParam::extra_stamina},
        {"fixed_teamname_l", &ServerParam::fixed_teamname_l},
        {"fixed_teamname_r", &ServerParam::fixed_teamname_r},
        {"focus_dist_noise_rate", &ServerParam::focus_dist_noise_rate},
        {"forbid_kick_off_offside", &ServerParam::forbid_kick_off_offside},
        {"foul_cycles", &ServerParam::foul_cycles},
        {"foul_detect_probability", &ServerParam::foul_detect_probability},
        {"foul_exponent", &ServerParam::foul_exponent},
        {"free_kick_faults", &ServerParam::free_kick_faults},
        {"freeform_send_period", &ServerParam::freeform_send_period},
        {"freeform_wait_period", &ServerParam::freeform_wait_period},
        {"fullstate_l", &ServerParam::fullstate_l},
        {"fullstate_r", &ServerParam::fullstate_r},
        {"game_log_compression", &ServerParam::game_log_compression},
        {"game_log_dated", &ServerParam::game_log_dated},
        {"game_log_dir", &ServerParam::game_log_dir},
        {"game_log_fixed", &ServerParam::game_log_fixed},
        {"game_log_fixed_name", &ServerParam::game_log_fixed_name},
        {"game_log_version", &ServerParam::game_log_version},
        {"game_logging", &ServerParam::game_logging},
        {"game_over_wait", &ServerParam::game_over_wait},
        {"goal_width", &ServerParam::goal_width},
        {"goalie_max_moves", &ServerParam::goalie_max_moves},
        {"golden_goal", &ServerParam::golden_goal},
        {"half_time", &ServerParam::half_time},
        {"hear_decay", &ServerParam::hear_decay},
        {"hear_inc", &ServerParam::hear_inc},
        {"hear_max", &ServerParam::hear_max},
        {"illegal_defense_dist_x", &ServerParam::illegal_defense_dist_x},
        {"illegal_defense_duration", &ServerParam::illegal_defense_duration},
        {"illegal_defense_number", &ServerParam::illegal_defense_number},
        {"illegal_defense_width", &ServerParam::illegal_defense_width},
        {"inertia_moment", &ServerParam::inertia_moment},
        {"keepaway", &ServerParam::keepaway},
        {"keepaway_length", &ServerParam::keepaway_length},
        {"keepaway_log_dated", &ServerParam::keepaway_log_dated},
        {"keepaway_log_dir", &ServerParam::keepaway_log_dir},
        {"keepaway_log_fixed", &ServerParam::keepaway_log_fixed},
        {"keepaway_log_fixed_name", &ServerParam::keepaway_log_fixed_name},
        {"keepaway_logging", &ServerParam::keepaway_logging},
        {"keepaway_start", &ServerParam::keepaway_start},
        {"keepaway_width", &ServerParam::keepaway_width},
        {"kick_off_wait", &ServerParam::kick_off_wait},
        {"kick_power_rate", &ServerParam::kick_power_rate},
        {"kick_rand", &ServerParam::kick_rand},
        {"kick_rand_factor_l", &ServerParam::kick_rand_factor_l},
        {"kick_rand_factor_r", &ServerParam::kick_rand_factor_r},
        {"kickable_margin", &ServerParam::kickable_margin},
        {"land_dist_noise_rate", &ServerParam::land_dist_noise_rate},
        {"land_focus_dist_noise_rate", &ServerParam::land_focus_dist_noise_rate},
        {"landmark_file", &ServerParam::landmark_file},
        {"log_date_format", &ServerParam::log_date_format},
        {"log_times", &ServerParam::log_times},
        {"max_back_tackle_power", &ServerParam::max_back_tackle_power},
        {"max_catch_angle", &ServerParam::max_catch_angle},
        {"max_dash_angle", &ServerParam::max_dash_angle},
        {"max_dash_power", &ServerParam::max_dash_power},
        {"max_goal_kicks", &ServerParam::max_goal_kicks},
        {"max_tackle_power", &ServerParam::max_tackle_power},
        {"maxmoment", &ServerParam::maxmoment},
        {"maxneckang", &ServerParam::maxneckang},
        {"maxneckmoment", &ServerParam::maxneckmoment},
        {"maxpower", &ServerParam::maxpower},
        {"min_catch_angle", &ServerParam::min_catch_angle},
        {"min_dash_angle", &ServerParam::min_dash_angle},
        {"min_dash_power", &ServerParam::min_dash_power},
        {"minmoment", &ServerParam::minmoment},
        {"minneckang", &ServerParam::minneckang},
        {"minneckmoment", &ServerParam::minneckmoment},
        {"minpower", &ServerParam::minpower},
        {"nr_extra_halfs", &ServerParam::nr_extra_halfs},
        {"nr_normal_halfs", &ServerParam::nr_normal_halfs},
        {"offside_active_area_size", &ServerParam::offside_active_area_size},
        {"offside_kick_margin", &ServerParam::offside_kick_margin},
        {"olcoach_port", &ServerParam::olcoach_port},
        {"old_coach_hear", &ServerParam::old_coach_hear},
        {"pen_allow_mult_kicks", &ServerParam::pen_allow_mult_kicks},
        {"pen_before_setup_wait", &ServerParam::pen_before_setup_wait},
        {"pen_coach_moves_players", &ServerParam::pen_coach_moves_players},
        {"pen_dist_x", &ServerParam::pen_dist_x},
        {"pen_max_extra_kicks", &ServerParam::pen_max_extra_kicks},
        {"pen_max_goalie_dist_x", &ServerParam::pen_max_goalie_dist_x},
        {"pen_nr_kicks", &ServerParam::pen_nr_kicks},
        {"pen_random_winner", &ServerParam::pen_random_winner},
        {"pen_ready_wait", &ServerParam::pen_ready_wait},
        {"pen_setup_wait", &ServerParam::pen_setup_wait},
        {"pen_taken_wait", &ServerParam::pen_taken_wait},
        {"penalty_shoot_outs", &ServerParam::penalty_shoot_outs},
        {"player_accel_max", &ServerParam::player_accel_max},
        {"player_decay", &ServerParam::player_decay},
        {"player_rand", &ServerParam::player_rand},
        {"player_size", &ServerParam::player_size},
        {"player_speed_max", &ServerParam::player_speed_max},
        {"player_speed_max_min", &ServerParam::player_speed_max_min},
        {"player_weight", &ServerParam::player_weight},
        {"point_to_ban", &ServerParam::point_to_ban},
        {"point_to_duration", &ServerParam::point_to_duration},
        {"port", &ServerParam::port},
        {"prand_factor_l", &ServerParam::prand_factor_l},
        {"prand_factor_r", &ServerParam::prand_factor_r},
        {"profile", &ServerParam::profile},
        {"proper_goal_kicks", &ServerParam::proper_goal_kicks},
        {"quantize_step", &ServerParam::quantize_step},
        {"quantize_step_l", &ServerParam::quantize_step_l},
        {"record_messages", &ServerParam::record_messages},
        {"recover_dec", &ServerParam::recover_dec},
        {"recover_dec_thr", &ServerParam::recover_dec_thr},
        {"recover_init", &ServerParam::recover_init},
        {"recover_min", &ServerParam::recover_min},
        {"recv_step", &ServerParam::recv_step},
        {"red_card_probability", &ServerParam::red_card_probability},
        {"say_coach_cnt_max", &ServerParam::say_coach_cnt_max},
        {"say_coach_msg_size", &ServerParam::say_coach_msg_size},
        {"say_msg_size", &ServerParam::say_msg_size},
        {"send_comms", &ServerParam::send_comms},
        {"send_step", &ServerParam::send_step},
        {"send_vi_step", &ServerParam::send_vi_step},
        {"sense_body_step", &ServerParam::sense_body_step},
        {"side_dash_rate", &ServerParam::side_dash_rate},
        {"simulator_step", &ServerParam::simulator_step},
        {"slow_down_factor", &ServerParam::slow_down_factor},
        {"slowness_on_top_for_left_team", &ServerParam::slowness_on_top_for_left_team},
        {"slowness_on_top_for_right_team", &ServerParam::slowness_on_top_for_right_team},
        {"stamina_capacity", &ServerParam::stamina_capacity},
        {"stamina_inc_max", &ServerParam::stamina_inc_max},
        {"stamina_max", &ServerParam::stamina_max},
        {"start_goal_l", &ServerParam::start_goal_l},
        {"start_goal_r", &ServerParam::start_goal_r},
        {"stopped_ball_vel", &ServerParam::stopped_ball_vel},
        {"synch_micro_sleep", &ServerParam::synch_micro_sleep},
        {"synch_mode", &ServerParam::synch_mode},
        {"synch_offset", &ServerParam::synch_offset},
        {"synch_see_offset", &ServerParam::synch_see_offset},
        {"tackle_back_dist", &ServerParam::tackle_back_dist},
        {"tackle_cycles", &ServerParam::tackle_cycles},
        {"tackle_dist", &ServerParam::tackle_dist},
        {"tackle_exponent", &ServerParam::tackle_exponent},
        {"tackle_power_rate", &ServerParam::tackle_power_rate},
        {"tackle_rand_factor", &ServerParam::tackle_rand_factor},
        {"tackle_width", &ServerParam::tackle_width},
        {"team_actuator_noise", &ServerParam::team_actuator_noise},
        {"team_l_start", &ServerParam::team_l_start},
        {"team_r_start", &ServerParam::team_r_start},
        {"text_log_compression", &ServerParam::text_log_compression},
        {"text_log_dated", &ServerParam::text_log_dated},
        {"text_log_dir", &ServerParam::text_log_dir},
        {"text_log_fixed", &ServerParam::text_log_fixed},
        {"text_log_fixed_name", &ServerParam::text_log_fixed_name},
        {"text_logging", &ServerParam::text_logging},
        {"use_offside", &ServerParam::use_offside},
        {"verbose", &ServerParam::verbose},
        {"visible_angle", &ServerParam::visible_angle},
        {"visible_distance", &ServerParam::visible_distance},
        {"wind_ang", &ServerParam::wind_ang},
        {"wind_dir", &ServerParam::wind_dir},
        {"wind_force", &ServerParam::wind_force},
        {"wind_none", &ServerParam::wind_none},
        {"wind_rand", &ServerParam::wind_rand},
        {"wind_random", &ServerParam::wind_random},
    };
    return t;
}

// The server rounds seconds * (1000 / simulator_step) to the nearest cycle.
int secondsToCycles(int seconds, int simulator_step) {
    if (simulator_step <= 0) return seconds;  // nonsense step: treat as 1 s per cycle
    return static_cast<int>(std::floor(seconds * (1000.0 / simulator_step) + 0.5));
}

}  // namespace

SetResult ServerParam::set(std::string_view name, std::string_view value) {
    return table().set(*this, name, value);
}

std::vector<std::string> ServerParam::apply(const ParamList& values) {
    return table().apply(*this, values);
}

std::optional<std::string> ServerParam::get(std::string_view name) const {
    return table().get(*this, name);
}

void ServerParam::forEach(const ParamVisitor& visit) const {
    table().forEach(*this, visit);
}

bool ServerParam::has(std::string_view name) {
    return table().find(name) != nullptr;
}

std::size_t ServerParam::paramCount() {
    return table().size();
}

std::vector<std::string_view> ServerParam::names() {
    return table().names();
}

double ServerParam::catchableArea() const {
    return std::hypot(catchable_area_l, catchable_area_w * 0.5);
}

int ServerParam::halfTimeCycles() const {
    return secondsToCycles(half_time, simulator_step);
}

int ServerParam::extraHalfTimeCycles() const {
    return secondsToCycles(extra_half_time, simulator_step);
}

}  // namespace ss2d
