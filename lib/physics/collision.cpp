#include "physics/collision.h"

#include <cmath>

namespace ss2d {
namespace {

// The server repeats the collision pass at most this many times per step.
constexpr int kMaxCollisionLoops = 10;
// ...and grows a separation by 0.01 % at most this many times.
constexpr int kMaxGrowSteps = 10;
// Bounce limit per step for goal posts (two posts cannot be hit more often).
constexpr int kMaxPostBounces = 4;

}  // namespace

SeparatedPair separate(const Vector2D& a, double size_a, const Vector2D& b, double size_b,
                       AngleDeg tie_dir) {
    const Vector2D mid = (a + b) / 2.0;
    Vector2D to_a = a - mid;
    Vector2D to_b = b - mid;
    const double half = (size_a + size_b) / 2.0 + kServerEps;
    if (a == b || (to_a.r() < kServerEps && to_b.r() < kServerEps)) {
        to_a = Vector2D::polar2vector(half, tie_dir);
        to_b = -to_a;
    } else {
        to_a.setLength(half);
        to_b.setLength(half);
    }
    SeparatedPair p{mid + to_a, mid + to_b};
    // Rounding can leave the pair a hair too close; grow like the server does.
    const double r = size_a + size_b;
    for (int i = 0; i < kMaxGrowSteps && p.a.dist2(p.b) < r * r; ++i) {
        to_a *= 1.0001;
        to_b *= 1.0001;
        p = {mid + to_a, mid + to_b};
    }
    return p;
}

Vector2D pushPlayerOffBall(const Vector2D& ball, double ball_size, const Vector2D& player,
                           double player_size, AngleDeg tie_dir) {
    const double r = ball_size + player_size + kServerEps;
    if (ball == player) return ball + Vector2D::polar2vector(r, tie_dir);
    return ball + (player - ball).setLength(r);
}

bool resolveCollisions(CollisionObject* objs, std::size_t n, bool has_ball, bool play_on) {
    if (n == 0) return true;
    if (objs == nullptr || n > kMaxCollisionObjects) return false;
    std::array<Vector2D, kMaxCollisionObjects> sum;
    std::array<int, kMaxCollisionObjects> count;
    const std::size_t first_player = has_ball ? 1 : 0;

    auto add = [&](std::size_t i, const Vector2D& p) {
        sum[i] += p;
        ++count[i];
        objs[i].collided = true;
    };

    bool any = true;
    for (int loop = 0; any && loop < kMaxCollisionLoops; ++loop) {
        any = false;
        for (std::size_t i = 0; i < n; ++i) {
            sum[i] = Vector2D();
            count[i] = 0;
        }
        if (has_ball) {
            const CollisionObject& ball = objs[0];
            for (std::size_t i = first_player; i < n; ++i) {
                if (!overlaps(ball.pos, ball.size, objs[i].pos, objs[i].size)) continue;
                any = true;
                if (play_on) {
                    const SeparatedPair s =
                        separate(ball.pos, ball.size, objs[i].pos, objs[i].size);
                    add(0, s.a);
                    add(i, s.b);
                } else {
                    add(0, ball.pos);
                    add(i, pushPlayerOffBall(ball.pos, ball.size, objs[i].pos, objs[i].size));
                }
            }
        }
        for (std::size_t i = first_player; i + 1 < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                if (!overlaps(objs[i].pos, objs[i].size, objs[j].pos, objs[j].size)) continue;
                any = true;
                const SeparatedPair s =
                    separate(objs[i].pos, objs[i].size, objs[j].pos, objs[j].size);
                add(i, s.a);
                add(j, s.b);
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (count[i] > 0) objs[i].pos = sum[i] / static_cast<double>(count[i]);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (objs[i].collided) objs[i].vel = collidedVelocity(objs[i].vel);
    }
    return true;
}

std::array<Vector2D, 4> goalPostCenters(const ServerParam& sp) {
    const double x = ServerParam::PITCH_HALF_LENGTH - ServerParam::GOAL_POST_RADIUS;
    const double y = sp.goal_width * 0.5 + ServerParam::GOAL_POST_RADIUS;
    return {Vector2D(-x, -y), Vector2D(-x, y), Vector2D(x, -y), Vector2D(x, y)};
}

bool moveWithPosts(Vector2D& pos, Vector2D& u, double size, const ServerParam& sp) {
    const auto posts = goalPostCenters(sp);
    const double radius = ServerParam::GOAL_POST_RADIUS + size;
    bool hit = false;

    // Already overlapping (placed or pushed there): out along the radius, and
    // the velocity mirrored as if it had bounced.
    for (const Vector2D& c : posts) {
        Vector2D diff = pos - c;
        if (diff.r() >= radius) continue;
        if (diff.r2() == 0.0) diff = Vector2D(radius, 0.0);
        diff.setLength(radius * (1.0 + 1e-9));
        pos = c + diff;
        const Vector2D n = diff.normalized();
        u -= n * (2.0 * u.innerProduct(n));
        hit = true;
    }

    Vector2D end = pos + u;
    for (int bounce = 0; bounce < kMaxPostBounces; ++bounce) {
        const Vector2D d = end - pos;
        const double dd = d.r2();
        if (dd == 0.0) break;
        double best_t = 2.0;
        const Vector2D* best_c = nullptr;
        for (const Vector2D& c : posts) {
            // |pos + t d - c| = radius, entering root only.
            const Vector2D f = pos - c;
            const double b = f.innerProduct(d);
            if (b >= 0.0) continue;  // moving away from this post
            const double disc = b * b - dd * (f.r2() - radius * radius);
            if (disc <= 0.0) continue;  // misses or only touches
            const double t = (-b - std::sqrt(disc)) / dd;
            if (t >= 0.0 && t <= 1.0 && t < best_t) {
                best_t = t;
                best_c = &c;
            }
        }
        if (best_c == nullptr) break;
        hit = true;
        const Vector2D contact = pos + d * best_t;
        const Vector2D n = (contact - *best_c).normalized();
        Vector2D rest = end - contact;
        rest -= n * (2.0 * rest.innerProduct(n));
        pos = contact + n * kServerEps;
        end = pos + rest;
        if (rest.r2() > 0.0) u = Vector2D::polar2vector(u.r(), rest.th());
    }
    pos = end;
    return hit;
}

BallState stepWithPosts(const BallModel& ball, const BallState& s, const Vector2D& accel,
                        const ServerParam& sp) {
    BallState r = s;
    Vector2D u = ball.movedVelocity(s.vel, accel);
    moveWithPosts(r.pos, u, ball.size(), sp);
    r.vel = u * ball.decay();
    return r;
}

}  // namespace ss2d
