#include "simple_world.h"

#include <algorithm>
#include <vector>

#include "geom/angle_deg.h"
#include "protocol/markers.h"

namespace ss2d {

void SimpleWorld::onSenseBody(const SenseBodyMessage& body) {
    head_angle_ = body.head_angle;
    speed_ = body.speed_amount;
    stamina_ = body.stamina;
    // The reported velocity is after this cycle's decay (player_decay 0.4): undo it to get
    // the step the body just made.
    self_vel_ = Vector2D::polar2vector(body.speed_amount,
                                       AngleDeg(body_dir_ + head_angle_ + body.speed_dir));
}

void SimpleWorld::newCycle(int cycle, double turned) {
    if (cycle == cycle_) return;
    body_dir_ = AngleDeg(body_dir_ + turned).degree();
    self_pos_ += self_vel_ / 0.4;
    if (ball_seen_cycle_ >= 0) {
        // Dead reckoning of the ball through unseen cycles (ball_decay 0.94).
        ball_pos_ += ball_vel_;
        ball_vel_ *= 0.94;
    }
    cycle_ = cycle;
}

double SimpleWorld::ballDirFromBody() const {
    return ((ball_pos_ - self_pos_).th() - AngleDeg(body_dir_)).degree();
}

void SimpleWorld::onSee(const SeeMessage& see, const std::string& our_team) {
    cycle_ = see.time;
    // Self: each pair of seen flags fixes the head direction (the angle between the pair seen
    // from us against the angle between them on the field) and then our position.
    struct Seen {
        Vector2D global;
        Vector2D rel;  // in the head frame
        double dist;
    };
    std::vector<Seen> seen;
    for (const auto& f : see.flags) {
        if (f.id < 0 || !f.has_dist) continue;
        const Marker& m = markers()[static_cast<std::size_t>(f.id)];
        seen.push_back({{m.x, m.y}, Vector2D::polar2vector(f.dist, AngleDeg(f.dir)), f.dist});
    }
    std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) { return a.dist < b.dist; });
    if (seen.size() > 6) seen.resize(6);
    double sx = 0.0, sy = 0.0, cs = 0.0, sn = 0.0;
    int pairs = 0;
    for (std::size_t i = 0; i < seen.size(); ++i) {
        for (std::size_t j = i + 1; j < seen.size(); ++j) {
            const Vector2D dg = seen[i].global - seen[j].global;
            const Vector2D dr = seen[i].rel - seen[j].rel;
            if (dg.r() < 5.0 || dr.r() < 1.0) continue;  // too close together to fix an angle
            const AngleDeg head = dg.th() - dr.th();
            const Vector2D p = seen[i].global - seen[i].rel.rotatedVector(head);
            sx += p.x;
            sy += p.y;
            cs += head.cos();
            sn += head.sin();
            ++pairs;
        }
    }
    if (pairs > 0) {
        self_known_ = true;
        self_pos_ = {sx / pairs, sy / pairs};
        body_dir_ = AngleDeg(AngleDeg::atan2_deg(sn, cs) - head_angle_).degree();
    }
    const double head_dir = body_dir_ + head_angle_;

    teammates_closer_ = 0;
    opp_to_ball_ = 1000.0;
    if (see.ball && see.ball->has_dist) {
        const Vector2D rel = Vector2D::polar2vector(see.ball->dist, AngleDeg(head_dir + see.ball->dir));
        ball_pos_ = self_pos_ + rel;
        const int age = cycle_ - ball_seen_cycle_;
        if (ball_seen_cycle_ >= 0 && age >= 1 && age <= 3) {
            // Over k cycles the ball covers v0 * (1 + d + ... + d^(k-1)) and slows to v0 * d^k.
            double span = 0.0, decay_k = 1.0;
            for (int i = 0; i < age; ++i) {
                span += decay_k;
                decay_k *= 0.94;
            }
            ball_vel_ = (ball_pos_ - last_seen_ball_) / span * decay_k;
        } else {
            ball_vel_ = Vector2D(0.0, 0.0);
        }
        last_seen_ball_ = ball_pos_;
        ball_seen_cycle_ = cycle_;
        for (const auto& p : see.players) {
            if (!p.has_dist) continue;
            const Vector2D pos =
                self_pos_ + Vector2D::polar2vector(p.dist, AngleDeg(head_dir + p.dir));
            const double d = pos.dist(ball_pos_);
            if (p.team && *p.team == our_team) {
                if (d + 0.5 < see.ball->dist) ++teammates_closer_;
            } else if (p.team) {
                opp_to_ball_ = std::min(opp_to_ball_, d);
            }
        }
    }
}

}  // namespace ss2d
