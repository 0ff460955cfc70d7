// The Hessian (4.12) of H_i by central differences of the analytic gradient, its closed-form
// eigenvalues and the class of a critical point (critical_point.h; docs/field.md).
#include "dcv/engine/strategies/critical_point.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dcv/engine/strategies/strategy_factory.h"

namespace dcv {
namespace {

/// The tolerance is at least this many times the noise bound of the entries.
constexpr double kNoiseSafety = 10.0;

double bounding_diagonal(const PolygonMap& map) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec2& v : map.boundary) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  return map.boundary.empty() ? 1.0 : std::hypot(x1 - x0, y1 - y0);
}

}  // namespace

const char* to_string(CriticalPointClass kind) {
  switch (kind) {
    case CriticalPointClass::kMaximum: return "maximum";
    case CriticalPointClass::kSaddle: return "saddle";
    case CriticalPointClass::kMinimum: return "minimum";
    case CriticalPointClass::kDegenerate: return "degenerate";
  }
  return "degenerate";
}

SymmetricEigen2 symmetric_eigen(const SymmetricMatrix2& m) {
  const double mean = 0.5 * (m.xx + m.yy);
  const double half_diff = 0.5 * (m.xx - m.yy);
  const double radius = std::hypot(half_diff, m.xy);
  // The root of larger magnitude without cancellation; the other from the determinant
  // λ₁λ₂ = xx·yy − xy², unless that root is zero (then both are ±radius about mean = 0).
  const double big = mean >= 0 ? mean + radius : mean - radius;
  const double det = m.xx * m.yy - m.xy * m.xy;
  const double small = big != 0.0 ? det / big : 0.0;
  SymmetricEigen2 e;
  e.values = {std::min(big, small), std::max(big, small)};
  const double angle = 0.5 * std::atan2(2.0 * m.xy, m.xx - m.yy);  // of the larger eigenvalue
  const Vec2 v_max{std::cos(angle), std::sin(angle)};
  e.vectors = {Vec2{-v_max.y, v_max.x}, v_max};
  return e;
}

CriticalPointClass classify(const std::array<double, 2>& eigenvalues, double tolerance) {
  const double lo = eigenvalues[0], hi = eigenvalues[1];
  if (hi < -tolerance) return CriticalPointClass::kMaximum;
  if (lo > tolerance) return CriticalPointClass::kMinimum;
  if (lo < -tolerance && hi > tolerance) return CriticalPointClass::kSaddle;
  return CriticalPointClass::kDegenerate;
}

bool in_q_epsilon_for_probe(const MapIndices& indices, Vec2 p, double epsilon) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  const ContractedVisibility& cv = indices.contracted();
  return cv.locate(p) == Side::kInside && cv.boundary_distance(p) >= epsilon;
}

double gradient_error_bound(const Command& c) {
  // |δ(first_moment − p·mass)| ≤ error_estimate·R per component and H_error =
  // error_estimate·R² (WeightedMoments), so error_estimate·R = √(H_error·mass_error).
  const double e = c.objective.H_error * c.objective.mass_error;
  return e > 0 ? 2.0 * std::sqrt(2.0) * std::sqrt(e) : 0.0;
}

HessianProbe::HessianProbe(StrategyType type, StrategyParameters parameters,
                           HessianOptions options)
    : type_(type), parameters_(std::move(parameters)), options_(options) {
  if (!std::isfinite(options_.step) || options_.step < 0) {
    throw std::invalid_argument("HessianOptions.step must be finite and >= 0 (0: default)");
  }
  if (!std::isfinite(options_.relative_tolerance) || !(options_.relative_tolerance > 0)) {
    throw std::invalid_argument("HessianOptions.relative_tolerance must be finite and > 0");
  }
  parameters_.quadrature = options_.quadrature;
  strategy_ = make_strategy(type_, parameters_);
}

HessianProbe::~HessianProbe() = default;
HessianProbe::HessianProbe(HessianProbe&&) noexcept = default;
HessianProbe& HessianProbe::operator=(HessianProbe&&) noexcept = default;

double HessianProbe::step(const MapIndices& indices) const {
  if (options_.step > 0) return options_.step;
  const double r = parameters_.integration_range;
  const double length = std::isfinite(r) ? r : bounding_diagonal(indices.map());
  return 1e-2 * length;
}

Command HessianProbe::command_at(const WorldView& view, std::size_t i, Vec2 p) const {
  std::vector<Vec2> positions = view.positions();
  positions.at(i) = p;
  const WorldView moved(view.snapshot(), std::move(positions), view.headings());
  return strategy_->command(moved, i);
}

HessianReport HessianProbe::hessian(const WorldView& view, std::size_t i, Vec2 p) const {
  const MapIndices& indices = view.indices();
  const double h = step(indices);
  const double eps = parameters_.epsilon;
  HessianReport r;
  r.position = p;
  r.step = h;
  r.command = command_at(view, i, p);
  double noise = gradient_error_bound(r.command);
  // Column k of the Jacobian: ∂G/∂p_k by the central difference (G(p + h e_k) − G(p − h e_k))/2h,
  // or one-sided where one neighbour is outside Q_ε.
  std::array<Vec2, 2> column{};
  for (int k = 0; k < 2; ++k) {
    const Vec2 e = k == 0 ? Vec2{h, 0.0} : Vec2{0.0, h};
    const bool plus = in_q_epsilon_for_probe(indices, p + e, eps);
    const bool minus = in_q_epsilon_for_probe(indices, p - e, eps);
    if (!plus && !minus) {
      r.undefined = true;
      continue;
    }
    const Command cp = plus ? command_at(view, i, p + e) : r.command;
    const Command cm = minus ? command_at(view, i, p - e) : r.command;
    const double width = (plus && minus) ? 2.0 * h : h;
    column[k] = (1.0 / width) * (cp.objective.gradient - cm.objective.gradient);
    const double eg = std::max(gradient_error_bound(cp), gradient_error_bound(cm));
    noise = std::max(noise, eg);
    if (!(plus && minus)) r.one_sided = true;
  }
  // J = [∂G/∂x ∂G/∂y]: J_xx = column[0].x, J_yx = column[0].y, J_xy = column[1].x.
  r.hessian.xx = column[0].x;
  r.hessian.yy = column[1].y;
  r.hessian.xy = 0.5 * (column[1].x + column[0].y);
  r.asymmetry = 0.5 * std::abs(column[1].x - column[0].y);
  r.eigen = symmetric_eigen(r.hessian);
  r.scale = r.command.objective.mass != 0.0 ? 2.0 * std::abs(r.command.objective.mass) : 1.0;
  r.error_bound = (r.one_sided ? 2.0 : 1.0) * noise / h;
  r.tolerance = std::max(options_.relative_tolerance * r.scale, kNoiseSafety * r.error_bound);
  r.kind = r.undefined ? CriticalPointClass::kDegenerate : classify(r.eigen.values, r.tolerance);
  return r;
}

}  // namespace dcv
