#include "dcv/engine/domains/density.h"

#include <cmath>
#include <string>
#include <utility>

#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

void require_positive_sigma(double sigma, const std::string& field) {
  if (!(std::isfinite(sigma) && sigma > 0.0)) {
    throw InputError("", field,
                     "standard deviation sigma must be a finite number > 0, got " +
                         std::to_string(sigma));
  }
}

}  // namespace

ConstantDensity::ConstantDensity(double c) : c_(c) {
  if (!std::isfinite(c)) throw InputError("", "density", "constant density must be finite");
}

FrontierDensity::FrontierDensity(DistanceFunction distance, ExploredPredicate is_explored,
                                 double sigma)
    : distance_(std::move(distance)), is_explored_(std::move(is_explored)), sigma_(sigma) {
  require_positive_sigma(sigma, "sigma");
  if (!distance_ || !is_explored_) {
    throw InputError("", "density", "frontier density needs a distance and an explored-set test");
  }
  inv_two_sigma_sq_ = 1.0 / (2.0 * sigma * sigma);
}

// Eq. 4.5.
double FrontierDensity::do_value(Vec2 q) const {
  if (!is_explored_(q)) return 1.0;
  const double d = distance_(q);
  return std::exp(-d * d * inv_two_sigma_sq_);
}

// Eq. 4.6.
NegativeDistanceDensity::NegativeDistanceDensity(DistanceFunction distance)
    : distance_(std::move(distance)) {
  if (!distance_) throw InputError("", "density", "negative-distance density needs a distance");
}

GaussianMixtureDensity::GaussianMixtureDensity(std::vector<GaussianComponent> components)
    : components_(std::move(components)) {
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const auto& c = components_[k];
    const std::string path = "components[" + std::to_string(k) + "]";
    require_positive_sigma(c.sigma, path + ".sigma");
    if (!std::isfinite(c.weight)) throw InputError("", path + ".weight", "must be finite");
    if (!std::isfinite(c.mean.x) || !std::isfinite(c.mean.y)) {
      throw InputError("", path + ".mean", "must be finite");
    }
  }
}

// §3.1.3: Σ_k w_k exp(−|q − μ_k|² / (2σ_k²)).
double GaussianMixtureDensity::do_value(Vec2 q) const {
  double sum = 0.0;
  for (const auto& c : components_) {
    const Vec2 d = q - c.mean;
    sum += c.weight * std::exp(-dot(d, d) / (2.0 * c.sigma * c.sigma));
  }
  return sum;
}

FunctionDensity::FunctionDensity(std::function<double(Vec2)> f) : f_(std::move(f)) {
  if (!f_) throw InputError("", "density", "empty density function");
}

}  // namespace dcv
