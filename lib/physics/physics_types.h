// Small shared vocabulary of the physics layer.
//
// lib/physics is the one place that models rcssserver 19's physics: movement,
// dash/turn/neck, stamina, kick, tackle, catch and collisions. Every model is a
// small value class built from ServerParam (and PlayerType where it matters);
// it copies the numbers it needs, so it is cheap to query from hot loops and
// never dangles. Rebuild a model when the parameters change (server_param or
// player_type messages).
//
// Conventions: field coordinates as the server has them (y points down,
// angles atan2(y, x) in degrees, see geom/angle_deg.h). "Velocity" of a state
// is what the server reports: the velocity after the last decay. The velocity
// an object MOVES with during the next step (before decay) is called the
// "moved velocity" (u): pos' = pos + u, vel' = u * decay.
//
// Predictions are noise-free. Each model also offers the server's noise bound
// so callers can reason about the worst case.
#pragma once

namespace ss2d {

// The server's EPS (utility.h): used in collision separation distances.
inline constexpr double kServerEps = 1.0e-10;

// Which team a player belongs to. Only matters for the per-team factors
// (slowness_on_top_for_*_team, prand_factor_*, kick_rand_factor_*), which
// are 1.0 on a stock server.
enum class TeamSide { Left, Right };

}  // namespace ss2d
