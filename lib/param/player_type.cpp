#include "param/player_type.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ss2d {
namespace {

using Table = param_detail::BindingTable<PlayerType>;

const Table& table() {
    static const Table t{
        {"id", &PlayerType::id},
        {"player_speed_max", &PlayerType::player_speed_max},
        {"stamina_inc_max", &PlayerType::stamina_inc_max},
        {"player_decay", &PlayerType::player_decay},
        {"inertia_moment", &PlayerType::inertia_moment},
        {"dash_power_rate", &PlayerType::dash_power_rate},
        {"player_size", &PlayerType::player_size},
        {"kickable_margin", &PlayerType::kickable_margin},
        {"kick_rand", &PlayerType::kick_rand},
        {"extra_stamina", &PlayerType::extra_stamina},
        {"effort_max", &PlayerType::effort_max},
        {"effort_min", &PlayerType::effort_min},
        {"kick_power_rate", &PlayerType::kick_power_rate},
        {"foul_detect_probability", &PlayerType::foul_detect_probability},
        {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch},
        {"unum_far_length", &PlayerType::unum_far_length},
        {"unum_too_far_length", &PlayerType::unum_too_far_length},
        {"team_far_length", &PlayerType::team_far_length},
        {"team_too_far_length", &PlayerType::team_too_far_length},
        {"player_max_observation_length", &PlayerType::player_max_observation_length},
        {"ball_vel_far_length", &PlayerType::ball_vel_far_length},
        {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length},
        {"ball_max_observation_length", &PlayerType::ball_max_observation_length},
        {"flag_chg_far_length", &PlayerType::flag_chg_far_length},
        {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length},
        {"flag_max_observation_length", &PlayerType::flag_max_observation_length},
        {"dist_noise_rate", &PlayerType::dist_noise_rate},
        {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate},
        {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate},
        {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate},
    };
    return t;
}

// Upper bound for the "reach max speed" search; real types get there in < 20.
constexpr int kMaxSpeedSearchCycles = 1000;

// Slack for comparing accumulated floating-point distances with a target.
constexpr double kDistEps = 1e-9;

}  // namespace

// ---------------------------------------------------------------- DashDistanceTable

DashDistanceTable::DashDistanceTable(std::vector<double> cumulative, double cruise_speed)
    : dist_(std::move(cumulative)), cruise_(std::max(0.0, cruise_speed)) {
    if (dist_.empty()) dist_.push_back(0.0);
    // Distance covered *within* n cycles: odd parameters could make a table dip, and the
    // running maximum keeps the lookups below (binary search, covers()) exact.
    for (std::size_t i = 1; i < dist_.size(); ++i) dist_[i] = std::max(dist_[i], dist_[i - 1]);
}

double DashDistanceTable::distanceAfter(int cycles) const {
    if (cycles <= 0 || dist_.empty()) return 0.0;
    const int n = size();
    if (cycles <= n) return dist_[static_cast<std::size_t>(cycles)];
    return dist_.back() + cruise_ * (cycles - n);
}

bool DashDistanceTable::covers(double dist, int cycles) const {
    if (std::isnan(dist) || cycles < 0) return false;
    if (dist <= 0.0) return true;
    if (dist_.empty()) return false;
    return distanceAfter(cycles) >= dist - kDistEps;
}

int DashDistanceTable::cyclesToCover(double dist) const {
    if (std::isnan(dist)) return kNever;
    if (dist <= 0.0) return 0;
    if (dist_.empty()) return kNever;
    const double target = dist - kDistEps;
    const auto it = std::lower_bound(dist_.begin(), dist_.end(), target);
    if (it != dist_.end()) return static_cast<int>(it - dist_.begin());
    if (cruise_ <= 0.0) return kNever;
    const double extra = std::ceil((target - dist_.back()) / cruise_);
    const double total = size() + extra;
    if (!(total < static_cast<double>(kNever))) return kNever;
    return static_cast<int>(total);
}

// ---------------------------------------------------------------- PlayerType

PlayerType PlayerType::makeDefault(const ServerParam& sp) {
    PlayerType t;  // observation lengths keep their fixed defaults
    t.id = 0;
    t.player_speed_max = sp.player_speed_max;
    t.stamina_inc_max = sp.stamina_inc_max;
    t.player_decay = sp.player_decay;
    t.inertia_moment = sp.inertia_moment;
    t.dash_power_rate = sp.dash_power_rate;
    t.player_size = sp.player_size;
    t.kickable_margin = sp.kickable_margin;
    t.kick_rand = sp.kick_rand;
    t.extra_stamina = sp.extra_stamina;
    t.effort_max = sp.effort_init;
    t.effort_min = sp.effort_min;
    t.kick_power_rate = sp.kick_power_rate;
    t.foul_detect_probability = sp.foul_detect_probability;
    t.catchable_area_l_stretch = 1.0;
    t.dist_noise_rate = sp.dist_noise_rate;
    t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
    t.land_dist_noise_rate = sp.land_dist_noise_rate;
    t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
    return t;
}

SetResult PlayerType::set(std::string_view name, std::string_view value) {
    return table().set(*this, name, value);
}

std::vector<std::string> PlayerType::apply(const ParamList& values) {
    return table().apply(*this, values);
}

std::optional<std::string> PlayerType::get(std::string_view name) const {
    return table().get(*this, name);
}

void PlayerType::forEach(const ParamVisitor& visit) const {
    table().forEach(*this, visit);
}

bool PlayerType::has(std::string_view name) {
    return table().find(name) != nullptr;
}

std::size_t PlayerType::paramCount() {
    return table().size();
}

std::vector<std::string_view> PlayerType::names() {
    return table().names();
}

double PlayerType::kickRate(double center_dist, double dir_diff_deg, const ServerParam& sp) const {
    if (!std::isfinite(center_dist) || !std::isfinite(dir_diff_deg)) return 0.0;
    double gap = center_dist - player_size - sp.ball_size;
    if (gap > kickable_margin) return 0.0;
    gap = std::max(0.0, gap);
    // Fold any angle into the absolute difference [0, 180].
    double dir = std::fmod(std::fabs(dir_diff_deg), 360.0);
    if (dir > 180.0) dir = 360.0 - dir;
    const double dist_term = kickable_margin > 0.0 ? 0.25 * gap / kickable_margin : 0.0;
    return kick_power_rate * (1.0 - 0.25 * dir / 180.0 - dist_term);
}

double PlayerType::reliableCatchLength(const ServerParam& sp) const {
    const double delta = sp.catchable_area_l * (catchable_area_l_stretch - 1.0);
    return std::max(0.0, sp.catchable_area_l - delta);
}

double PlayerType::maxCatchLength(const ServerParam& sp) const {
    const double delta = sp.catchable_area_l * (catchable_area_l_stretch - 1.0);
    return std::max(0.0, sp.catchable_area_l + delta);
}

double PlayerType::reliableCatchableArea(const ServerParam& sp) const {
    return std::hypot(reliableCatchLength(sp), sp.catchable_area_w * 0.5);
}

double PlayerType::maxCatchableArea(const ServerParam& sp) const {
    return std::hypot(maxCatchLength(sp), sp.catchable_area_w * 0.5);
}

double PlayerType::catchProbability(double x, double y, const ServerParam& sp) const {
    if (!std::isfinite(x) || !std::isfinite(y)) return 0.0;
    const double l_min = reliableCatchLength(sp);
    const double l_max = maxCatchLength(sp);
    if (x < 0.0 || x > l_max || std::fabs(y) > sp.catchable_area_w * 0.5) return 0.0;
    const double p = std::clamp(sp.catch_probability, 0.0, 1.0);
    if (x <= l_min || l_max <= l_min) return p;
    // Linear fall-off across the stretched band, as the server does it.
    return std::clamp(p - p * (x - l_min) / (l_max - l_min), 0.0, 1.0);
}

double PlayerType::dashAccelMax(const ServerParam& sp) const {
    const double edp = effort_max * sp.max_dash_power * dash_power_rate;
    return std::clamp(edp, 0.0, std::max(0.0, sp.player_accel_max));
}

double PlayerType::realSpeedMax(const ServerParam& sp) const {
    const double accel = dashAccelMax(sp);
    const double cap = std::max(0.0, player_speed_max);
    if (accel <= 0.0) return 0.0;
    // Steady state of v = v*decay + accel; without decay only the cap limits it.
    if (player_decay >= 1.0) return cap;
    return std::min(accel / (1.0 - player_decay), cap);
}

int PlayerType::cyclesToReachMaxSpeed(const ServerParam& sp, double tolerance) const {
    const double target = realSpeedMax(sp);
    if (target <= 0.0) return 0;
    const double accel = dashAccelMax(sp);
    const double cap = std::max(0.0, player_speed_max);
    double v = 0.0;
    for (int n = 1; n <= kMaxSpeedSearchCycles; ++n) {
        v = std::min(v + accel, cap);  // speed this cycle moves the player by
        if (v >= target - tolerance) return n;
        v *= player_decay;
    }
    return DashDistanceTable::kNever;
}

DashDistanceTable PlayerType::dashDistanceTable(const ServerParam& sp, int cycles) const {
    cycles = std::max(0, cycles);
    const double accel = dashAccelMax(sp);
    const double cap = std::max(0.0, player_speed_max);
    std::vector<double> dist;
    dist.reserve(static_cast<std::size_t>(cycles) + 1);
    dist.push_back(0.0);
    double v = 0.0;
    double d = 0.0;
    for (int n = 1; n <= cycles; ++n) {
        v = std::min(v + accel, cap);
        d += v;
        dist.push_back(d);
        v *= player_decay;
    }
    return DashDistanceTable(std::move(dist), realSpeedMax(sp));
}

int PlayerType::cyclesToCover(double dist, const ServerParam& sp) const {
    return dashDistanceTable(sp).cyclesToCover(dist);
}

double PlayerType::dashPowerToKeepSpeed(double speed, double effort) const {
    const double rate = dash_power_rate * effort;
    if (!(rate > 0.0)) return std::numeric_limits<double>::infinity();
    return speed * (1.0 - player_decay) / rate;
}

}  // namespace ss2d
