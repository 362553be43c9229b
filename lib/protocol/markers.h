// The 55 fixed landmarks a player can see (53 flags + 2 goals), with their
// positions in the server's global frame (left goal at x = -52.5; "t" = top =
// negative y), for the default field of rcssserver 19.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace ss2d {

struct Marker {
    std::string_view name;  // short see name without parentheses, e.g. "f p l t", "g r"
    double x;
    double y;
};

inline constexpr std::size_t kMarkerCount = 55;

const std::array<Marker, kMarkerCount>& markers();

// Index into markers() for a short name ("f c", "g l"); -1 if unknown.
int markerIndex(std::string_view name);

}  // namespace ss2d
