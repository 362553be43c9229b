#include "protocol/markers.h"

namespace ss2d {
namespace {

// Field geometry of rcssserver (serverparam.cpp constants).
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;
constexpr double kPenaltyX = 52.5 - 16.5;
constexpr double kPenaltyHalfWidth = 40.32 / 2.0;
constexpr double kGoalHalfWidth = 14.02 / 2.0;
constexpr double kMargin = 5.0;
constexpr double kOutX = kHalfLength + kMargin;
constexpr double kOutY = kHalfWidth + kMargin;

constexpr std::array<Marker, kMarkerCount> kMarkers{{
    {"g l", -kHalfLength, 0.0},
    {"g r", kHalfLength, 0.0},
    {"f c", 0.0, 0.0},
    {"f c t", 0.0, -kHalfWidth},
    {"f c b", 0.0, kHalfWidth},
    {"f l t", -kHalfLength, -kHalfWidth},
    {"f l b", -kHalfLength, kHalfWidth},
    {"f r t", kHalfLength, -kHalfWidth},
    {"f r b", kHalfLength, kHalfWidth},
    {"f p l t", -kPenaltyX, -kPenaltyHalfWidth},
    {"f p l c", -kPenaltyX, 0.0},
    {"f p l b", -kPenaltyX, kPenaltyHalfWidth},
    {"f p r t", kPenaltyX, -kPenaltyHalfWidth},
    {"f p r c", kPenaltyX, 0.0},
    {"f p r b", kPenaltyX, kPenaltyHalfWidth},
    {"f g l t", -kHalfLength, -kGoalHalfWidth},
    {"f g l b", -kHalfLength, kGoalHalfWidth},
    {"f g r t", kHalfLength, -kGoalHalfWidth},
    {"f g r b", kHalfLength, kGoalHalfWidth},
    {"f t l 50", -50.0, -kOutY},
    {"f t l 40", -40.0, -kOutY},
    {"f t l 30", -30.0, -kOutY},
    {"f t l 20", -20.0, -kOutY},
    {"f t l 10", -10.0, -kOutY},
    {"f t 0", 0.0, -kOutY},
    {"f t r 10", 10.0, -kOutY},
    {"f t r 20", 20.0, -kOutY},
    {"f t r 30", 30.0, -kOutY},
    {"f t r 40", 40.0, -kOutY},
    {"f t r 50", 50.0, -kOutY},
    {"f b l 50", -50.0, kOutY},
    {"f b l 40", -40.0, kOutY},
    {"f b l 30", -30.0, kOutY},
    {"f b l 20", -20.0, kOutY},
    {"f b l 10", -10.0, kOutY},
    {"f b 0", 0.0, kOutY},
    {"f b r 10", 10.0, kOutY},
    {"f b r 20", 20.0, kOutY},
    {"f b r 30", 30.0, kOutY},
    {"f b r 40", 40.0, kOutY},
    {"f b r 50", 50.0, kOutY},
    {"f l t 30", -kOutX, -30.0},
    {"f l t 20", -kOutX, -20.0},
    {"f l t 10", -kOutX, -10.0},
    {"f l 0", -kOutX, 0.0},
    {"f l b 10", -kOutX, 10.0},
    {"f l b 20", -kOutX, 20.0},
    {"f l b 30", -kOutX, 30.0},
    {"f r t 30", kOutX, -30.0},
    {"f r t 20", kOutX, -20.0},
    {"f r t 10", kOutX, -10.0},
    {"f r 0", kOutX, 0.0},
    {"f r b 10", kOutX, 10.0},
    {"f r b 20", kOutX, 20.0},
    {"f r b 30", kOutX, 30.0},
}};

}  // namespace

const std::array<Marker, kMarkerCount>& markers() {
    return kMarkers;
}

int markerIndex(std::string_view name) {
    // Linear scan over 55 short strings: cheap next to parsing the see message.
    for (std::size_t i = 0; i < kMarkers.size(); ++i) {
        if (kMarkers[i].name == name) return static_cast<int>(i);
    }
    return -1;
}

}  // namespace ss2d
