// One heterogeneous player type, "(player_type (id N)(name value)...)" in rcssserver 19,
// plus the movement/kick/catch quantities the agent derives from it.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "param/param_table.h"
#include "param/server_param.h"

namespace ss2d {

// Cumulative distance covered by full forward dashes from rest.
// distances()[n] is the distance after n cycles; distances()[0] == 0.
class DashDistanceTable {
  public:
    static constexpr int kNever = std::numeric_limits<int>::max();

    DashDistanceTable() = default;
    // `cumulative` must start with 0 and be non-decreasing; `cruise_speed` is the
    // per-cycle distance used past the last entry.
    DashDistanceTable(std::vector<double> cumulative, double cruise_speed);

    // Number of cycles the table covers explicitly.
    int size() const { return dist_.empty() ? 0 : static_cast<int>(dist_.size()) - 1; }
    const std::vector<double>& distances() const { return dist_; }
    double cruiseSpeed() const { return cruise_; }

    // Distance after `cycles` dashes; past the table it extrapolates at cruise speed.
    double distanceAfter(int cycles) const;
    // Fewest dashes that cover `dist`; 0 for dist <= 0; kNever if unreachable or NaN.
    int cyclesToCover(double dist) const;
    // cyclesToCover(dist) <= cycles, without the search: the reach tests of the planner ask
    // this thousands of times a cycle.
    bool covers(double dist, int cycles) const;

  private:
    std::vector<double> dist_;
    double cruise_ = 0.0;
};

struct PlayerType {
    static constexpr int kDashTableCycles = 50;
    // sqrt(105^2 + 68^2): the server's default observation range (whole pitch).
    static constexpr double kPitchDiagonal = 125.0959631642844;

    // ---- Fields sent by the server, in wire order; defaults are type 0 under a stock server. ----
    int id = 0;
    double player_speed_max = 1.05;
    double stamina_inc_max = 45.0;
    double player_decay = 0.4;
    double inertia_moment = 5.0;
    double dash_power_rate = 0.006;
    double player_size = 0.3;
    double kickable_margin = 0.7;
    double kick_rand = 0.1;
    double extra_stamina = 50.0;
    double effort_max = 1.0;
    double effort_min = 0.6;
    double kick_power_rate = 0.027;
    double foul_detect_probability = 0.5;
    double catchable_area_l_stretch = 1.0;
    double unum_far_length = 20.0;
    double unum_too_far_length = 40.0;
    double team_far_length = kPitchDiagonal;
    double team_too_far_length = kPitchDiagonal;
    double player_max_observation_length = kPitchDiagonal;
    double ball_vel_far_length = 20.0;
    double ball_vel_too_far_length = 40.0;
    double ball_max_observation_length = kPitchDiagonal;
    double flag_chg_far_length = 20.0;
    double flag_chg_too_far_length = 40.0;
    double flag_max_observation_length = kPitchDiagonal;
    double dist_noise_rate = 0.0125;
    double focus_dist_noise_rate = 0.0125;
    double land_dist_noise_rate = 0.00125;
    double land_focus_dist_noise_rate = 0.00125;

    // Type 0: every value taken from the server parameters (effort_max = effort_init).
    static PlayerType makeDefault(const ServerParam& sp);

    // ---- Access by name ("id" included). ----
    SetResult set(std::string_view name, std::string_view value);
    std::vector<std::string> apply(const ParamList& values);
    std::optional<std::string> get(std::string_view name) const;
    void forEach(const ParamVisitor& visit) const;
    static bool has(std::string_view name);
    static std::size_t paramCount();
    static std::vector<std::string_view> names();

    // ---- Kick. ----
    // Centre-to-centre distance at which the ball is kickable.
    double kickableArea(const ServerParam& sp) const {
        return player_size + kickable_margin + sp.ball_size;
    }
    // Fraction of kick power turned into ball acceleration (kick model):
    // kick_power_rate * (1 - 0.25*dir_diff/180 - 0.25*gap/kickable_margin), where gap is
    // `center_dist` minus player and ball radii. 0 when the ball is out of reach.
    double kickRate(double center_dist, double dir_diff_deg, const ServerParam& sp) const;

    // ---- Catch (goalie). The catch rectangle is `length` deep along the catch
    // direction and catchable_area_w wide, centred on that direction. ----
    // Length up to which the catch succeeds with catch_probability.
    double reliableCatchLength(const ServerParam& sp) const;
    // Length beyond which the catch always fails.
    double maxCatchLength(const ServerParam& sp) const;
    // Distances from the goalie to the far corners of those rectangles.
    double reliableCatchableArea(const ServerParam& sp) const;
    double maxCatchableArea(const ServerParam& sp) const;
    // Success probability for a ball at (x, y) in the catch frame (x along the catch direction).
    double catchProbability(double x, double y, const ServerParam& sp) const;

    // ---- Dash / movement. ----
    // Acceleration of one forward dash at max_dash_power with effort_max, after player_accel_max.
    double dashAccelMax(const ServerParam& sp) const;
    // Terminal per-cycle speed under repeated full dashes: accel / (1 - decay),
    // capped by player_speed_max.
    double realSpeedMax(const ServerParam& sp) const;
    // Full dashes from rest until speed is within `tolerance` of realSpeedMax;
    // DashDistanceTable::kNever if that does not happen within 1000 cycles.
    int cyclesToReachMaxSpeed(const ServerParam& sp, double tolerance = 0.01) const;
    DashDistanceTable dashDistanceTable(const ServerParam& sp, int cycles = kDashTableCycles) const;
    int cyclesToCover(double dist, const ServerParam& sp) const;
    // Dash power that exactly holds per-cycle speed `speed` with effort `effort`
    // (ignores the power clamp); +infinity if dash_power_rate * effort <= 0.
    double dashPowerToKeepSpeed(double speed, double effort) const;
    // Net stamina lost per cycle when dashing at max_dash_power with full recovery.
    double staminaPerCycleAtMaxDash(const ServerParam& sp) const {
        return sp.max_dash_power - stamina_inc_max;
    }

    // ---- Turn. ----
    // Actual body turn for a commanded moment at the given speed (moment not clamped).
    double effectiveTurn(double moment, double speed) const {
        return moment / (1.0 + inertia_moment * speed);
    }
};

}  // namespace ss2d
