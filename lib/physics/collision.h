// Collisions of rcssserver 19 (Stadium::collisions, MPObject::_inc).
//
// Between movable objects, after every object has moved (pos += u, vel = u * decay):
//   overlap   centre distance < size_a + size_b (strict)
//   play_on   both objects move away from their midpoint to (size_a + size_b)/2 + EPS
//             each; the ball is treated like a player (no masses)
//   otherwise a ball-player overlap keeps the ball and moves the player to
//             size sum + EPS from it
//   An object in several overlaps goes to the mean of its separated positions;
//   the pass repeats (at most 10 times) until nothing overlaps. Then every object
//   that collided at least once gets vel *= -0.1 (the already decayed velocity).
// Goal posts (circles of goal_post_radius at x = +-(52.5 - r), y = +-(goal_width/2 + r)):
//   an object overlapping a post is pushed out and its velocity mirrored; a path
//   that enters a post bounces elastically (the rest of the step is mirrored
//   at the contact, the speed keeps its length). This happens before the decay.
#pragma once

#include <array>
#include <cstddef>

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/server_param.h"
#include "physics/ball_model.h"
#include "physics/physics_types.h"

namespace ss2d {

inline bool overlaps(const Vector2D& a, double size_a, const Vector2D& b, double size_b) {
    const double r = size_a + size_b;
    return a.dist2(b) < r * r;
}

// Velocity after a collision this step (`vel` already decayed).
inline Vector2D collidedVelocity(const Vector2D& vel) {
    return vel * -0.1;
}

struct SeparatedPair {
    Vector2D a;
    Vector2D b;
};

// Where one play_on separation puts two overlapping objects. The server picks a
// random direction for (nearly) coincident objects; here `tie_dir` is used for a.
SeparatedPair separate(const Vector2D& a, double size_a, const Vector2D& b, double size_b,
                       AngleDeg tie_dir = AngleDeg(0.0));

// Outside play_on: the player is moved off the ball, the ball stays.
Vector2D pushPlayerOffBall(const Vector2D& ball, double ball_size, const Vector2D& player,
                           double player_size, AngleDeg tie_dir = AngleDeg(0.0));

struct CollisionObject {
    Vector2D pos;
    Vector2D vel;
    double size = 0.0;
    bool collided = false;  // set by resolveCollisions
};

inline constexpr std::size_t kMaxCollisionObjects = 64;

// The server's whole collision pass over objects that have already moved this
// step. If has_ball, objs[0] is the ball and the rest are players. Returns false
// (and changes nothing) for n > kMaxCollisionObjects or a null pointer with n > 0.
bool resolveCollisions(CollisionObject* objs, std::size_t n, bool has_ball, bool play_on);

// ---- Goal posts. ----
std::array<Vector2D, 4> goalPostCenters(const ServerParam& sp);

// Moves an object of radius `size` from pos by its moved velocity u (before the
// decay), bouncing off goal posts as the server does; pos and u are updated.
// Returns true if a post was touched.
bool moveWithPosts(Vector2D& pos, Vector2D& u, double size, const ServerParam& sp);

// BallModel::step with goal-post bounces: the moved velocity is bounced, then decayed.
BallState stepWithPosts(const BallModel& ball, const BallState& s, const Vector2D& accel,
                        const ServerParam& sp);

// The ball is still in play as far as position goes: the pitch grown by the
// ball's radius on every side (edges count as inside).
inline bool ballInPitch(const Vector2D& pos, const ServerParam& sp) {
    return pos.x >= -(ServerParam::PITCH_HALF_LENGTH + sp.ball_size) &&
           pos.x <= ServerParam::PITCH_HALF_LENGTH + sp.ball_size &&
           pos.y >= -(ServerParam::PITCH_HALF_WIDTH + sp.ball_size) &&
           pos.y <= ServerParam::PITCH_HALF_WIDTH + sp.ball_size;
}

}  // namespace ss2d
