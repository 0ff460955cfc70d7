/// \file
/// Line integrals over frontier segments (eq. 4.39), adaptive Gauss–Kronrod.

#include <algorithm>
#include <array>
#include <vector>

#include "dcv/engine/domains/quadrature.h"
#include "domains/quadrature_gauss_kronrod.h"

namespace dcv {

LineIntegralResult line_integral(const std::vector<LineSegment>& segments,
                                 const std::function<double(Vec2)>& f,
                                 const QuadratureTolerance& tolerance) {
  // Concatenated arclength: segment j covers [breaks[j], breaks[j+1]].
  std::vector<double> breaks(segments.size() + 1, 0.0);
  for (std::size_t j = 0; j < segments.size(); ++j) {
    breaks[j + 1] = breaks[j] + distance(segments[j].a, segments[j].b);
  }
  auto g = [&](double x) {
    auto it = std::upper_bound(breaks.begin(), breaks.end(), x);
    std::size_t j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - breaks.begin()) - 1));
    j = std::min(j, segments.size() - 1);
    // Skip zero-length segments sharing this breakpoint.
    while (j + 1 < segments.size() && breaks[j + 1] <= x && breaks[j + 1] == breaks[j]) ++j;
    const double len = breaks[j + 1] - breaks[j];
    const double t = len > 0.0 ? std::clamp((x - breaks[j]) / len, 0.0, 1.0) : 0.0;
    const Vec2 q = segments[j].a + t * (segments[j].b - segments[j].a);
    return std::array<double, 1>{f(q)};
  };
  LineIntegralResult out;
  if (segments.empty()) return out;
  const auto res = detail::gk15_adaptive<1>(g, breaks, {1.0}, tolerance.absolute,
                                            tolerance.relative, tolerance.max_evaluations);
  out.value = res.value[0];
  out.error_estimate = res.error;
  out.evaluations = res.evaluations;
  out.converged = res.converged;
  return out;
}

}  // namespace dcv
