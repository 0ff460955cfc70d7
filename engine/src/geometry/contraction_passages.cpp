/// δ_split and δ_max (Cor. 2.2, Thm 4.6, eq. 4.9) from the component profile of Q_δ.

#include <algorithm>

#include "dcv/engine/geometry/contraction.h"
#include "geometry/medial_axis.h"

namespace dcv {

PassageAnalysis analyse_passages(const PolygonMap& map) {
  const detail::ComponentProfile profile = detail::component_profile(map);
  PassageAnalysis result;
  if (!profile.level.empty()) result.delta_max = profile.level.front();
  // δ_split = inf{δ > 0 : count(δ) ≥ 2}: the lower end of the lowest interval with ≥ 2
  // components (0 if that interval reaches down to δ → 0).
  for (std::size_t j = 0; j < profile.level.size(); ++j) {
    if (profile.count[j] < 2) continue;
    result.delta_split = j + 1 < profile.level.size() ? profile.level[j + 1] : 0.0;
  }
  return result;
}

int count_contraction_components(const PolygonMap& map, double delta) {
  return detail::components_at(detail::component_profile(map), delta);
}

}  // namespace dcv
