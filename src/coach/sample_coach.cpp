#include "sample_coach.h"

namespace ss2d {

void SampleCoach::onMessage(const CoachMessage& message) {
    if (const auto* see = std::get_if<SeeGlobalMessage>(&message)) {
        last_seen_cycle_ = see->time;
    }
}

void SampleCoach::decide(std::vector<std::string>& commands) {
    (void)commands;
    debugLog().text(DebugLog::kTeam, "coach sees cycle " + std::to_string(last_seen_cycle_));
}

}  // namespace ss2d
