// Heterogeneous-player generation parameters, "(player_param ...)" in rcssserver 19.
//
// Same scheme as ServerParam: one field per parameter, named as the server
// names it, initialised with the rcssserver 19 default, in wire order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "param/param_table.h"

namespace ss2d {

struct PlayerParam {
    bool allow_mult_default_type = false;
    double catchable_area_l_stretch_max = 1.3;
    double catchable_area_l_stretch_min = 1.0;
    double dash_power_rate_delta_max = 0.0;
    double dash_power_rate_delta_min = 0.0;
    double effort_max_delta_factor = -0.004;
    double effort_min_delta_factor = -0.004;
    double extra_stamina_delta_max = 50.0;
    double extra_stamina_delta_min = 0.0;
    double foul_detect_probability_delta_factor = 0.0;
    double inertia_moment_delta_factor = 25.0;
    double kick_power_rate_delta_max = 0.0;
    double kick_power_rate_delta_min = 0.0;
    double kick_rand_delta_factor = 1.0;
    double kickable_margin_delta_max = 0.1;
    double kickable_margin_delta_min = -0.1;
    double new_dash_power_rate_delta_max = 0.0008;
    double new_dash_power_rate_delta_min = -0.0012;
    double new_stamina_inc_max_delta_factor = -6000.0;
    double player_decay_delta_max = 0.1;
    double player_decay_delta_min = -0.1;
    double player_size_delta_factor = -100.0;
    double player_speed_max_delta_max = 0.0;
    double player_speed_max_delta_min = 0.0;
    int player_types = 18;
    int pt_max = 1;
    int random_seed = -1;
    double stamina_inc_max_delta_factor = 0.0;
    int subs_max = 3;

    SetResult set(std::string_view name, std::string_view value);
    // Applies every pair; returns the names that were unknown or had a bad value.
    std::vector<std::string> apply(const ParamList& values);
    std::optional<std::string> get(std::string_view name) const;
    void forEach(const ParamVisitor& visit) const;
    static bool has(std::string_view name);
    static std::size_t paramCount();
    static std::vector<std::string_view> names();
};

}  // namespace ss2d
