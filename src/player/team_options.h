#pragma once

#include <boost/program_options/options_description.hpp>
#include <string>
#include <vector>

#include "chain_action/chain_search.h"

namespace ss2d {

// The team's own command-line options (added to the library's by main.cpp): the chain-action
// search's depth, budget and generators, and the team talk.
struct TeamOptions {
    chain::ChainSearch::Options chain;
    std::vector<std::string> generators = chain::defaultGeneratorNames();
    // Team talk (SamplePlayer::say): "ball", only the player at the ball speaks (the ball, his
    // passes); "share", also everyone's sight of the players, time-shared with the ball.
    std::string talk = "ball";

    // Descriptions bound to this object's fields (it must outlive the parse).
    boost::program_options::options_description describe();
    // After the parse: false with a message for a value out of range or an unknown generator.
    bool validate(std::string* error) const;
    chain::ChainSearch makeSearch() const;
};

}  // namespace ss2d
