#include "world/self_localizer.h"

#include <algorithm>
#include <cmath>

#include "geom/angle_deg.h"

namespace ss2d {

namespace {

// Floating point in the server's rounding and in ours: tolerate a hair more than the bounds.
constexpr double kDistSlack = 0.01;
constexpr double kDirSlack = 0.05;
// Landmarks beyond the nearest few add little and cost time.
constexpr std::size_t kMaxLandmarks = 10;
constexpr int kMaxDraws = 1200;

double angleDiff(double a, double b) {
    return AngleDeg::normalize(a - b);
}

}  // namespace

Interval headFromLine(const LineSighting& line, bool outside) {
    // The server sends the angle s between the line of sight and the line's outward normal as
    // s - 90 (s > 0) or s + 90 (s <= 0), rounded; so a negative report means s = dir + 90.
    double normal = 0.0;
    switch (line.which) {
        case 'l':
            normal = 180.0;
            break;
        case 'r':
            normal = 0.0;
            break;
        case 't':
            normal = -90.0;
            break;
        case 'b':
            normal = 90.0;
            break;
        default:
            return {-180.0, 180.0};
    }
    if (outside) normal += 180.0;
    const double s = line.dir < 0.0 ? line.dir + 90.0 : line.dir - 90.0;
    const double head = AngleDeg::normalize(normal - s);
    return {head - 0.5, head + 0.5};
}

void SelfLocalizer::predict(const Vector2D& move, double move_error, double turn,
                            double turn_error) {
    for (Particle& p : particles_) {
        p.x += move.x + uniform(-move_error, move_error);
        p.y += move.y + uniform(-move_error, move_error);
        p.body = AngleDeg::normalize(p.body + turn + uniform(-turn_error, turn_error));
    }
    pos_ += move;
    body_ = AngleDeg::normalize(body_ + turn);
    pos_spread_ += move_error;
    body_spread_ += turn_error;
}

void SelfLocalizer::setPose(const Vector2D& pos, double body, double spread) {
    particles_.clear();
    for (int i = 0; i < kParticles; ++i) {
        particles_.push_back({pos.x + uniform(-spread, spread), pos.y + uniform(-spread, spread),
                              AngleDeg::normalize(body + uniform(-1.0, 1.0))});
    }
    summarise();
}

bool SelfLocalizer::consistent(const Particle& p, const std::vector<LandmarkSighting>& landmarks,
                               double neck) const {
    const double head = AngleDeg::normalize(p.body + neck);
    if (std::fabs(angleDiff(head, 0.5 * (head_lo_ + head_hi_))) >
        0.5 * (head_hi_ - head_lo_) + kDirSlack) {
        return false;
    }
    for (const LandmarkSighting& s : landmarks) {
        const double dx = s.global.x - p.x;
        const double dy = s.global.y - p.y;
        const double d = std::sqrt(dx * dx + dy * dy);
        if (d < s.dist.lo - kDistSlack || d > s.dist.hi + kDistSlack) return false;
        const double bearing = AngleDeg::atan2_deg(dy, dx) - head;
        if (std::fabs(angleDiff(bearing, s.dir)) > 0.5 + kDirSlack) return false;
    }
    return true;
}

bool SelfLocalizer::update(const std::vector<LandmarkSighting>& all_landmarks,
                           const std::optional<LineSighting>& line, double neck) {
    if (all_landmarks.empty()) return false;
    // Which side of the seen line we stand on comes from our own estimate; when that is wrong
    // (or we are lost) nothing fits, so try the other side, then no line at all.
    const bool outside = valid() && (std::fabs(pos_.x) > 52.5 || std::fabs(pos_.y) > 34.0);
    if (updateWith(all_landmarks, line, outside, neck)) return true;
    if (!line) return false;
    if (updateWith(all_landmarks, line, !outside, neck)) return true;
    return updateWith(all_landmarks, std::nullopt, false, neck);
}

bool SelfLocalizer::updateWith(const std::vector<LandmarkSighting>& all_landmarks,
                               const std::optional<LineSighting>& line, bool outside, double neck) {
    std::vector<LandmarkSighting> landmarks = all_landmarks;
    std::sort(
        landmarks.begin(), landmarks.end(),
        [](const LandmarkSighting& a, const LandmarkSighting& b) { return a.dist.lo < b.dist.lo; });
    if (landmarks.size() > kMaxLandmarks) landmarks.resize(kMaxLandmarks);

    // The head direction window: from the line when one is seen (a degree wide), else open.
    head_lo_ = -180.0;
    head_hi_ = 180.0;
    if (line) {
        const Interval h = headFromLine(*line, outside);
        head_lo_ = h.lo;
        head_hi_ = h.hi;
    }

    // Keep the survivors.
    std::vector<Particle> kept;
    kept.reserve(kParticles);
    for (const Particle& p : particles_) {
        if (consistent(p, landmarks, neck)) kept.push_back(p);
    }

    // Refill: jittered copies of survivors first (they carry history), then fresh draws from
    // the nearest landmark's region.
    const LandmarkSighting& near = landmarks.front();
    const std::size_t survivors = kept.size();
    int draws = 0;
    while (kept.size() < static_cast<std::size_t>(kParticles) && draws < kMaxDraws) {
        ++draws;
        Particle p{};
        // Few survivors: mix in fresh poses, in case the survivors are a wrong mode.
        const bool fresh = survivors == 0 ||
                           (survivors < static_cast<std::size_t>(kParticles / 8) && draws % 4 == 0);
        if (!fresh) {
            const Particle& base = kept[static_cast<std::size_t>(draws) % survivors];
            p = {base.x + uniform(-0.02, 0.02), base.y + uniform(-0.02, 0.02),
                 AngleDeg::normalize(base.body + uniform(-0.05, 0.05))};
        } else {
            double head = 0.0;
            if (line) {
                head = uniform(head_lo_, head_hi_);
            } else if (valid() && body_spread_ < 20.0) {
                head = AngleDeg::normalize(body_ + neck + uniform(-body_spread_, body_spread_));
            } else {
                head = uniform(-180.0, 180.0);
            }
            const double d = uniform(near.dist.lo, near.dist.hi);
            const double dir = head + near.dir + uniform(-0.5, 0.5);
            const Vector2D pos = near.global - Vector2D::polar2vector(d, AngleDeg(dir));
            p = {pos.x, pos.y, AngleDeg::normalize(head - neck)};
        }
        if (consistent(p, landmarks, neck)) kept.push_back(p);
    }
    if (kept.empty()) return false;
    particles_ = std::move(kept);
    summarise();
    return true;
}

void SelfLocalizer::summarise() {
    double sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
    for (const Particle& p : particles_) {
        sx += p.x;
        sy += p.y;
        sc += std::cos(AngleDeg::deg2rad(p.body));
        ss += std::sin(AngleDeg::deg2rad(p.body));
    }
    const double n = static_cast<double>(particles_.size());
    pos_ = {sx / n, sy / n};
    body_ = AngleDeg::atan2_deg(ss, sc);
    pos_spread_ = 0.0;
    body_spread_ = 0.0;
    for (const Particle& p : particles_) {
        pos_spread_ = std::max(pos_spread_, std::hypot(p.x - pos_.x, p.y - pos_.y));
        body_spread_ = std::max(body_spread_, std::fabs(angleDiff(p.body, body_)));
    }
}

}  // namespace ss2d
