#pragma once

#include <string>
#include <vector>

namespace ss2d {

// The team's logo for the monitor: a 128 x 32 picture drawn here (no image file), cut into
// the server's 8 x 8 XPM tiles, as (team_graphic ...) commands; the server takes them only
// before kick-off.
std::vector<std::string> teamGraphicCommands();

// The picture itself, one character per pixel ('.' background, 'w' white, 'k' black,
// 'o' orange), rows top to bottom: exposed for tests and for anyone who wants to redraw it.
std::vector<std::string> teamGraphicPixels();

}  // namespace ss2d
