#include "team_graphic.h"

#include <cmath>

#include "protocol/command.h"

namespace ss2d {

namespace {
constexpr int kWidth = 128, kHeight = 32, kTile = 8;
}

std::vector<std::string> teamGraphicPixels() {
    std::vector<std::string> rows(kHeight, std::string(kWidth, '.'));
    // A ball on the left: a white disc with a black patch and a black rim.
    const double cx = 15.5, cy = 15.5, r = 13.0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < 32; ++x) {
            const double d = std::hypot(x - cx, y - cy);
            if (d > r) continue;
            rows[y][x] = d > r - 1.2 ? 'k' : 'w';
            if (std::hypot(x - cx, y - cy + 1.0) < 4.5) rows[y][x] = 'k';
        }
    }
    // Three speed lines behind it, in orange, longer toward the middle.
    for (int line = 0; line < 3; ++line) {
        const int y0 = 9 + line * 6;
        const int len = line == 1 ? 90 : 70;
        for (int y = y0; y < y0 + 3; ++y) {
            for (int x = 34; x < 34 + len && x < kWidth; ++x) rows[y][x] = 'o';
        }
    }
    return rows;
}

std::vector<std::string> teamGraphicCommands() {
    const auto pixels = teamGraphicPixels();
    std::vector<std::string> out;
    for (int ty = 0; ty < kHeight / kTile; ++ty) {
        for (int tx = 0; tx < kWidth / kTile; ++tx) {
            std::vector<std::string> xpm{"8 8 4 1", ". c #102040", "w c #ffffff", "k c #000000",
                                         "o c #ff8000"};
            for (int y = 0; y < kTile; ++y) {
                xpm.push_back(pixels[ty * kTile + y].substr(tx * kTile, kTile));
            }
            out.push_back(command::teamGraphic(tx, ty, xpm));
        }
    }
    return out;
}

}  // namespace ss2d
