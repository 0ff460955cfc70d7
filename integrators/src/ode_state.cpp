// The layout of the closed loop's ODE state (ode_state.h).
#include "dcv/integrators/ode_state.h"

#include <stdexcept>

#include "dcv/maps/angles.h"

namespace dcv {

std::size_t state_stride(DynamicsKind dynamics) {
  switch (dynamics) {
    case DynamicsKind::kUnicycle: return 3;
    case DynamicsKind::kDoubleIntegrator: return 4;
    case DynamicsKind::kNormalised:
    case DynamicsKind::kSingleIntegrator: break;
  }
  return 2;
}

std::vector<double> initial_state(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                                  const std::vector<double>& headings) {
  const std::size_t stride = state_stride(dynamics);
  std::vector<double> x(stride * positions.size(), 0.0);
  set_state_positions(dynamics, positions, x);
  if (dynamics == DynamicsKind::kUnicycle) {
    if (headings.size() != positions.size()) {
      throw std::invalid_argument("initial_state: one heading per robot expected");
    }
    for (std::size_t i = 0; i < positions.size(); ++i) x[stride * i + 2] = headings[i];
  }
  return x;
}

std::vector<Vec2> state_positions(DynamicsKind dynamics, std::span<const double> x) {
  const std::size_t stride = state_stride(dynamics);
  std::vector<Vec2> p(x.size() / stride);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = Vec2{x[stride * i], x[stride * i + 1]};
  return p;
}

void set_state_positions(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                         std::vector<double>& x) {
  const std::size_t stride = state_stride(dynamics);
  if (x.size() != stride * positions.size()) {
    throw std::invalid_argument("set_state_positions: state size does not match");
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    x[stride * i] = positions[i].x;
    x[stride * i + 1] = positions[i].y;
  }
}

std::vector<double> state_headings(DynamicsKind dynamics, std::span<const double> x) {
  if (dynamics != DynamicsKind::kUnicycle) return {};
  std::vector<double> h(x.size() / 3);
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = wrap_angle(x[3 * i + 2]);
  return h;
}

std::vector<double> pack_positions(const std::vector<Vec2>& positions) {
  std::vector<double> x;
  x.reserve(2 * positions.size());
  for (const Vec2& p : positions) {
    x.push_back(p.x);
    x.push_back(p.y);
  }
  return x;
}

}  // namespace dcv
