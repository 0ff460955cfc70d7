#pragma once
/// \file
/// Density functions φ(q) for the weighted integrals of the coverage and DisCoverage
/// objectives (H of eq. 3.14, H_discover of eq. 4.1, H_orient of eq. 4.39).
///
/// A density is a small immutable object: `value(q)` (non-virtual, public) calls the private
/// `do_value`. The quadrature minimises calls: the frontier density costs ~1–2 µs per call.
/// A density that is constant reports it through `constant_value()`, which lets the
/// quadrature use closed forms.

#include <functional>
#include <optional>
#include <vector>

#include "dcv/maps/vec2.h"

namespace dcv {

class Density {
 public:
  virtual ~Density() = default;
  /// φ(q).
  double value(Vec2 q) const { return do_value(q); }
  double operator()(Vec2 q) const { return do_value(q); }
  /// The value if φ is the same everywhere, else nullopt.
  std::optional<double> constant_value() const { return do_constant_value(); }

 private:
  virtual double do_value(Vec2 q) const = 0;
  virtual std::optional<double> do_constant_value() const { return std::nullopt; }
};

/// φ(q) = c everywhere (the uniform density of coverage, and the fallback of §4.2.5).
/// Throws InputError unless c is finite.
class ConstantDensity final : public Density {
 public:
  explicit ConstantDensity(double c);
  double level() const { return c_; }

 private:
  double do_value(Vec2) const override { return c_; }
  std::optional<double> do_constant_value() const override { return c_; }
  double c_;
};

/// Distance from q to the robot's frontier share s̃_i (Euclidean in a convex map, geodesic
/// d_g otherwise; e.g. SegmentDistanceField::distance, geodesic.h).
using DistanceFunction = std::function<double(Vec2)>;
/// Whether q lies in the explored set S (e.g. ExploredSet::locate(q) != Side::kOutside).
using ExploredPredicate = std::function<bool(Vec2)>;

/// The frontier density of eq. 4.5:
///   φ(q, s̃_i) = exp(−d(q, s̃_i)² / (2σ²))   if q ∈ S,
///               1                          if q ∉ S.
/// `is_explored` is called first; `distance` only for explored q (it is the expensive part).
/// φ is continuous across the frontier (d = 0 there) and C¹ in d.
/// Throws InputError unless σ is finite and > 0, or if a callable is empty.
class FrontierDensity final : public Density {
 public:
  FrontierDensity(DistanceFunction distance, ExploredPredicate is_explored, double sigma);
  double sigma() const { return sigma_; }

 private:
  double do_value(Vec2 q) const override;
  DistanceFunction distance_;
  ExploredPredicate is_explored_;
  double sigma_;
  double inv_two_sigma_sq_;
};

/// The alternative density of eq. 4.6, implemented as stated there:
///   φ(q, s̃_i) = −d(q, s̃_i)
/// (monotonically decreasing with the distance, negative, so neither a physical nor a
/// probabilistic density; the mass of a domain is ≤ 0). The thesis states it for explored
/// space and gives no separate value outside S: `distance` is applied to every q.
/// Throws InputError if `distance` is empty.
class NegativeDistanceDensity final : public Density {
 public:
  explicit NegativeDistanceDensity(DistanceFunction distance);

 private:
  double do_value(Vec2 q) const override { return -distance_(q); }
  DistanceFunction distance_;
};

/// One component of a Gaussian mixture: w · exp(−|q − μ|² / (2σ²)).
struct GaussianComponent {
  Vec2 mean{};
  double sigma = 1.0;
  double weight = 1.0;
};

/// Mixture of Gaussians, §3.1.3 (Bullo et al.; coverage problems) and the a-priori density
/// of §4.3.3 (two Gaussians with means (1, 3) and (3, 1)):
///   φ(q) = Σ_k w_k exp(−|q − μ_k|² / (2σ_k²))   (unnormalised, as in the thesis).
/// Throws InputError unless every σ_k is finite and > 0 and every w_k and μ_k is finite.
class GaussianMixtureDensity final : public Density {
 public:
  explicit GaussianMixtureDensity(std::vector<GaussianComponent> components);
  const std::vector<GaussianComponent>& components() const { return components_; }

 private:
  double do_value(Vec2 q) const override;
  std::vector<GaussianComponent> components_;
};

/// Adapter for any callable double(Vec2) (tests, benchmarks, a-priori maps).
class FunctionDensity final : public Density {
 public:
  explicit FunctionDensity(std::function<double(Vec2)> f);

 private:
  double do_value(Vec2 q) const override { return f_(q); }
  std::function<double(Vec2)> f_;
};

}  // namespace dcv
