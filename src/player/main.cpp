#include <iostream>

#include "agent/options.h"
#include "sample_player.h"

int main(int argc, char** argv) {
    auto parsed = ss2d::parsePlayerOptions(argc, argv, std::cout, std::cerr);
    if (!parsed.config) return parsed.exit_code;
    ss2d::SamplePlayer player(*parsed.config);
    return player.run();
}
