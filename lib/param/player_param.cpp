#include "param/player_param.h"

namespace ss2d {
namespace {

using Table = param_detail::BindingTable<PlayerParam>;

const Table& table() {
    static const Table t{
        {"allow_mult_default_type", &PlayerParam::allow_mult_default_type},
        {"catchable_area_l_stretch_max", &PlayerParam::catchable_area_l_stretch_max},
        {"catchable_area_l_stretch_min", &PlayerParam::catchable_area_l_stretch_min},
        {"dash_power_rate_delta_max", &PlayerParam::dash_power_rate_delta_max},
        {"dash_power_rate_delta_min", &PlayerParam::dash_power_rate_delta_min},
        {"effort_max_delta_factor", &PlayerParam::effort_max_delta_factor},
        {"effort_min_delta_factor", &PlayerParam::effort_min_delta_factor},
        {"extra_stamina_delta_max", &PlayerParam::extra_stamina_delta_max},
        {"extra_stamina_delta_min", &PlayerParam::extra_stamina_delta_min},
        {"foul_detect_probability_delta_factor",
         &PlayerParam::foul_detect_probability_delta_factor},
        {"inertia_moment_delta_factor", &PlayerParam::inertia_moment_delta_factor},
        {"kick_power_rate_delta_max", &PlayerParam::kick_power_rate_delta_max},
        {"kick_power_rate_delta_min", &PlayerParam::kick_power_rate_delta_min},
        {"kick_rand_delta_factor", &PlayerParam::kick_rand_delta_factor},
        {"kickable_margin_delta_max", &PlayerParam::kickable_margin_delta_max},
        {"kickable_margin_delta_min", &PlayerParam::kickable_margin_delta_min},
        {"new_dash_power_rate_delta_max", &PlayerParam::new_dash_power_rate_delta_max},
        {"new_dash_power_rate_delta_min", &PlayerParam::new_dash_power_rate_delta_min},
        {"new_stamina_inc_max_delta_factor", &PlayerParam::new_stamina_inc_max_delta_factor},
        {"player_decay_delta_max", &PlayerParam::player_decay_delta_max},
        {"player_decay_delta_min", &PlayerParam::player_decay_delta_min},
        {"player_size_delta_factor", &PlayerParam::player_size_delta_factor},
        {"player_speed_max_delta_max", &PlayerParam::player_speed_max_delta_max},
        {"player_speed_max_delta_min", &PlayerParam::player_speed_max_delta_min},
        {"player_types", &PlayerParam::player_types},
        {"pt_max", &PlayerParam::pt_max},
        {"random_seed", &PlayerParam::random_seed},
        {"stamina_inc_max_delta_factor", &PlayerParam::stamina_inc_max_delta_factor},
        {"subs_max", &PlayerParam::subs_max},
    };
    return t;
}

}  // namespace

SetResult PlayerParam::set(std::string_view name, std::string_view value) {
    return table().set(*this, name, value);
}

std::vector<std::string> PlayerParam::apply(const ParamList& values) {
    return table().apply(*this, values);
}

std::optional<std::string> PlayerParam::get(std::string_view name) const {
    return table().get(*this, name);
}

void PlayerParam::forEach(const ParamVisitor& visit) const {
    table().forEach(*this, visit);
}

bool PlayerParam::has(std::string_view name) {
    return table().find(name) != nullptr;
}

std::size_t PlayerParam::paramCount() {
    return table().size();
}

std::vector<std::string_view> PlayerParam::names() {
    return table().names();
}

}  // namespace ss2d
