#include <iostream>

#include "agent/options.h"
#include "sample_coach.h"

int main(int argc, char** argv) {
    auto parsed = ss2d::parseCoachOptions(argc, argv, std::cout, std::cerr);
    if (!parsed.config) return parsed.exit_code;
    ss2d::SampleCoach coach(*parsed.config);
    return coach.run();
}
