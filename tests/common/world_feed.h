// Test helpers that drive a WorldModel with server messages as text.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "protocol/parser.h"
#include "world/world_model.h"

namespace ss2d::test {

// A v19 sense_body of cycle t: standing still, full stamina, neck straight.
inline std::string senseBody(int t) {
    return "(sense_body " + std::to_string(t) +
           " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
           "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
           "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target "
           "none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul  (charged 0) "
           "(card none)) (focus_point 0 0))";
}

// Parses `text` as a player message (a test failure if it does not parse) and hands it on.
inline void feed(WorldModel& w, const std::string& text) {
    auto parsed = parsePlayerMessage(text);
    ASSERT_TRUE(parsed.ok()) << parsed.error.reason << ": " << text;
    w.handle(*parsed.value);
}

}  // namespace ss2d::test
