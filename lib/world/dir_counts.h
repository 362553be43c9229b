// Cycles since each direction around self was last inside the view cone of a see, by sector
// of kSectorDeg (index 0 from -180 degrees, global team frame): where a player never seen may
// stand. The world model keeps one; the skills and the planner read copies of it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "geom/angle_deg.h"

namespace ss2d {

class DirCounts {
  public:
    static constexpr int kSectors = 72;
    static constexpr double kSectorDeg = 360.0 / kSectors;
    // A direction's count as it enters meanAround: older than this is as unknown as never.
    static constexpr int kMeanCap = 10;

    static int sector(double deg) {
        const double d = AngleDeg::normalize(deg) + 180.0;
        return std::clamp(static_cast<int>(d / kSectorDeg), 0, kSectors - 1);
    }
    static double sectorCentre(int i) { return -180.0 + kSectorDeg * (i + 0.5); }

    int at(double deg) const { return c_[static_cast<std::size_t>(sector(deg))]; }
    int& operator[](int i) { return c_[static_cast<std::size_t>(i)]; }
    int operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }
    void fill(int v) { c_.fill(v); }
    // One more cycle without a look, for every direction (at most `limit`).
    void age(int limit) {
        for (int& c : c_) c = std::min(c + 1, limit);
    }
    // The mean count (each capped at kMeanCap) over deg - half .. deg + half, a sample every
    // kSectorDeg: how long a lane of that width has gone unseen.
    double meanAround(double deg, double half) const {
        double sum = 0.0;
        int n = 0;
        for (double a = -half; a <= half + 1e-9; a += kSectorDeg, ++n) {
            sum += std::min(at(deg + a), kMeanCap);
        }
        return n ? sum / n : 0.0;
    }

  private:
    std::array<int, kSectors> c_{};
};

}  // namespace ss2d
