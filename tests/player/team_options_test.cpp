#include "team_options.h"

#include <gtest/gtest.h>

#include <boost/program_options.hpp>

namespace ss2d {
namespace {

namespace po = boost::program_options;

// Parses `args` into a fresh TeamOptions; false if boost rejects them.
bool parse(TeamOptions& t, std::vector<const char*> args) {
    args.insert(args.begin(), "sample_player");
    const auto desc = t.describe();
    po::variables_map vm;
    try {
        po::store(po::parse_command_line(static_cast<int>(args.size()), args.data(), desc), vm);
        po::notify(vm);
    } catch (const po::error&) {
        return false;
    }
    return true;
}

TEST(TeamOptions, DefaultsAreValidAndBuildTheDefaultSearch) {
    TeamOptions t;
    ASSERT_TRUE(parse(t, {}));
    std::string error;
    EXPECT_TRUE(t.validate(&error)) << error;
    EXPECT_EQ(t.generators, chain::defaultGeneratorNames());
    EXPECT_EQ(t.chain.max_depth, 3);
    EXPECT_EQ(t.talk, "ball");
}

TEST(TeamOptions, ValuesReachTheSearchOptions) {
    TeamOptions t;
    ASSERT_TRUE(
        parse(t, {"--chain-depth", "2", "--chain-nodes", "50", "--chain-ms", "1.5", "--chain-work",
                  "5000", "--chain-generators", "pass,shoot", "--talk", "share"}));
    std::string error;
    ASSERT_TRUE(t.validate(&error)) << error;
    EXPECT_EQ(t.chain.max_depth, 2);
    EXPECT_EQ(t.chain.max_nodes, 50);
    EXPECT_DOUBLE_EQ(t.chain.max_ms, 1.5);
    EXPECT_EQ(t.chain.max_work, 5000);
    EXPECT_EQ(t.generators, (std::vector<std::string>{"pass", "shoot"}));
    EXPECT_EQ(t.talk, "share");
}

TEST(TeamOptions, OutOfRangeOrUnknownValuesAreRejectedWithAReason) {
    std::string error;
    {
        TeamOptions t;
        ASSERT_TRUE(parse(t, {"--chain-depth", "0"}));
        EXPECT_FALSE(t.validate(&error));
        EXPECT_NE(error.find("--chain-depth"), std::string::npos);
    }
    {
        TeamOptions t;
        ASSERT_TRUE(parse(t, {"--chain-ms", "500"}));
        EXPECT_FALSE(t.validate(&error));
        EXPECT_NE(error.find("--chain-ms"), std::string::npos);
    }
    {
        TeamOptions t;
        ASSERT_TRUE(parse(t, {"--chain-generators", "pass,volley"}));
        EXPECT_FALSE(t.validate(&error));
        EXPECT_NE(error.find("volley"), std::string::npos);
    }
    {
        TeamOptions t;
        ASSERT_TRUE(parse(t, {"--talk", "shout"}));
        EXPECT_FALSE(t.validate(&error));
        EXPECT_NE(error.find("--talk"), std::string::npos);
    }
    {
        TeamOptions t;
        EXPECT_FALSE(parse(t, {"--chain-nodes", "many"}));  // not a number: boost says so
    }
}

}  // namespace
}  // namespace ss2d
