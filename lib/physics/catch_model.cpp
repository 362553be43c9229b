#include "physics/catch_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

CatchModel::CatchModel(const ServerParam& sp, const PlayerType& type)
    : l_min_(sp.catchable_area_l - sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0)),
      l_max_(sp.catchable_area_l + sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0)),
      width_(sp.catchable_area_w),
      prob_(sp.catch_probability),
      min_angle_(sp.min_catch_angle),
      max_angle_(sp.max_catch_angle),
      min_moment_(sp.minmoment),
      max_moment_(sp.maxmoment) {}

double CatchModel::normalizeDir(double dir) const {
    if (!std::isfinite(dir)) return 0.0;
    // Catch range first, then the generic moment range, as the server does.
    return std::clamp(std::clamp(dir, min_angle_, max_angle_), min_moment_, max_moment_);
}

double CatchModel::probability(const Vector2D& rel) const {
    if (!rel.isValid() || !inMaxArea(rel)) return 0.0;
    const double p = std::clamp(prob_, 0.0, 1.0);
    if (inReliableArea(rel) || !(l_max_ > l_min_)) return p;
    return std::clamp(prob_ - prob_ * (rel.x - l_min_) / (l_max_ - l_min_), 0.0, 1.0);
}

}  // namespace ss2d
