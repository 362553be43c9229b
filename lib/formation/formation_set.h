#pragma once

// The formations of every situation, loaded from one directory (formations-dt/): each
// NAME.conf holds the formation named NAME (its "name" line must say so).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formation/formation.h"

namespace ss2d {

// Situation names of the files in formations-dt/ (see its README.md).
namespace formation_situation {
inline constexpr const char* kBeforeKickOff = "before-kick-off";
inline constexpr const char* kNormalOffense = "normal-offense";
inline constexpr const char* kNormalDefense = "normal-defense";
inline constexpr const char* kKickInOur = "kickin-our";
inline constexpr const char* kKickInOpp = "kickin-opp";
inline constexpr const char* kCornerOur = "corner-our";
inline constexpr const char* kCornerOpp = "corner-opp";
inline constexpr const char* kFreeKickOur = "freekick-our";
inline constexpr const char* kFreeKickOpp = "freekick-opp";
inline constexpr const char* kIndirectFreeKickOur = "indirect-freekick-our";
inline constexpr const char* kIndirectFreeKickOpp = "indirect-freekick-opp";
inline constexpr const char* kGoalKickOur = "goalkick-our";
inline constexpr const char* kGoalKickOpp = "goalkick-opp";
inline constexpr const char* kGoalieCatchOur = "goalie-catch-our";
}  // namespace formation_situation

class FormationSet {
  public:
    FormationSet() = default;

    // Every *.conf in dir (other files are ignored). Fails on the first file that does not
    // read, whose name line differs from its file name, or if there is no *.conf at all;
    // *error then names the file and line.
    static std::optional<FormationSet> load(const std::string& dir, std::string* error);

    // nullptr if there is no formation of that name.
    const Formation* find(const std::string& situation) const;
    // Sorted.
    std::vector<std::string> names() const;
    std::size_t size() const { return formations_.size(); }

  private:
    std::map<std::string, Formation> formations_;
};

}  // namespace ss2d
