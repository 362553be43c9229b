#pragma once

#include <array>
#include <vector>

#include "chain_action/generators.h"

namespace ss2d::chain {

// Scores a predicted state. The agent2d-style base: the ball's x plus a bonus for being near the
// opponent goal, scaled down where the goal mouth is seen at under full_bonus_angle (wide, by
// their byline). Cyrus2D's Offensive Risk Evaluation (ORE) subtracts a penalty indexed by the
// cycles the fastest opponent needs to reach the ball holder: the nearer, the riskier (seven
// descending values; beyond them no penalty). A shot is worth its chance (Action::success),
// and so is any other action that may fail: a failed one is their ball where it went. Every
// action's own cost (Action::cost) comes off the chain.
class FieldEvaluator {
  public:
    struct Weights {
        double goal_bonus_radius = 40.0;  // metres from the goal where the bonus starts
        // The goal mouth's opening (degrees) from which the whole bonus counts. Unscaled, their
        // corner by the byline (50, -22) scored 68 against 70 at the penalty spot, and our
        // winger held the ball there for 90 cycles with three of us in the area.
        double full_bonus_angle = 30.0;
        std::array<double, 7> ore = {30.0, 22.0, 15.0, 10.0, 6.0, 3.0, 1.0};
        // A shot is worth its chance of a goal and, missed, about a ball lost far from our
        // goal (their goal kick or the goalie's): a clear chance beats any state without a
        // shot, a long one only a poor position.
        double goal_value = 200.0;
        double missed_shot_value = 20.0;
        double lost_ball_penalty = 30.0;  // a clear or a loose ball
        double per_action = 0.5;          // prefer shorter plans
    };

    FieldEvaluator() = default;
    explicit FieldEvaluator(Weights w) : w_(w) {}

    double evaluate(const State& s, const std::vector<Action>& path, const Context& ctx) const;
    // The state's value as if every action of the path came off.
    double evaluateSure(const State& s, const std::vector<Action>& path, const Context& ctx) const;
    // The near-goal part of a state's value: max(0, radius - distance) scaled by the opening.
    double goalBonus(const Vector2D& ball) const;
    // The ORE term alone (how many cycles the nearest opponent needs, mapped to a penalty).
    double offensiveRisk(const State& s, const Context& ctx) const;
    const Weights& weights() const { return w_; }

  private:
    Weights w_;
};

}  // namespace ss2d::chain
