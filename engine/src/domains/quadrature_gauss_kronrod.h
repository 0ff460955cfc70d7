#pragma once
/// \file
/// Private: one-dimensional adaptive Gauss–Kronrod (G7/K15) quadrature of a vector-valued
/// integrand, used for θ-integrals of closed-form radial integrals and for line integrals.
/// The error estimate of an interval is |K15 − G7| (the error of the 7-point Gauss rule, a
/// pessimistic bound for the 15-point Kronrod result that is returned).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <queue>
#include <vector>

namespace dcv::detail {

inline constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
inline constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
/// Gauss weights for the Kronrod nodes with odd index (1, 3, 5, 7).
inline constexpr std::array<double, 4> kGaussWeights = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

template <std::size_t N>
struct GkResult {
  std::array<double, N> value{};
  double error = 0.0;  ///< Σ over intervals of max_k scale_k·|K15 − G7|_k
  int evaluations = 0;
  bool converged = true;
};

template <std::size_t N>
struct GkInterval {
  double a, b;
  std::array<double, N> value;
  double error;
  friend bool operator<(const GkInterval& l, const GkInterval& r) { return l.error < r.error; }
};

/// G7/K15 on one interval; f: double → std::array<double, N>.
template <std::size_t N, class F>
GkInterval<N> gk15_interval(const F& f, double a, double b, const std::array<double, N>& scale) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  std::array<double, N> k{}, g{};
  const auto fc = f(c);
  for (std::size_t i = 0; i < N; ++i) {
    k[i] = kKronrodWeights[7] * fc[i];
    g[i] = kGaussWeights[3] * fc[i];
  }
  for (int j = 0; j < 7; ++j) {
    const auto f1 = f(c - h * kKronrodNodes[j]);
    const auto f2 = f(c + h * kKronrodNodes[j]);
    for (std::size_t i = 0; i < N; ++i) {
      const double s = f1[i] + f2[i];
      k[i] += kKronrodWeights[j] * s;
      if (j % 2 == 1) g[i] += kGaussWeights[j / 2] * s;
    }
  }
  GkInterval<N> out{a, b, {}, 0.0};
  for (std::size_t i = 0; i < N; ++i) {
    out.value[i] = h * k[i];
    out.error = std::max(out.error, scale[i] * std::abs(h * (k[i] - g[i])));
  }
  return out;
}

/// Globally adaptive G7/K15 over the pieces [breaks[j], breaks[j+1]]: bisects the interval with
/// the largest error until Σ error ≤ max(abs_tol, rel_tol·|value[0]|·scale[0]) or
/// max_evaluations is reached (converged = false then).
template <std::size_t N, class F>
GkResult<N> gk15_adaptive(const F& f, const std::vector<double>& breaks,
                          const std::array<double, N>& scale, double abs_tol, double rel_tol,
                          int max_evaluations) {
  GkResult<N> result;
  std::priority_queue<GkInterval<N>> queue;
  double total_error = 0.0;
  std::array<double, N> total{};
  auto push = [&](const GkInterval<N>& iv) {
    queue.push(iv);
    total_error += iv.error;
    for (std::size_t i = 0; i < N; ++i) total[i] += iv.value[i];
    result.evaluations += 15;
  };
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    if (breaks[j + 1] > breaks[j]) push(gk15_interval<N>(f, breaks[j], breaks[j + 1], scale));
  }
  while (!queue.empty() &&
         total_error > std::max(abs_tol, rel_tol * std::abs(total[0]) * scale[0])) {
    if (result.evaluations + 30 > max_evaluations) {
      result.converged = false;
      break;
    }
    const GkInterval<N> worst = queue.top();
    const double mid = 0.5 * (worst.a + worst.b);
    if (!(mid > worst.a && mid < worst.b)) {  // interval at machine resolution
      result.converged = false;
      break;
    }
    queue.pop();
    total_error -= worst.error;
    for (std::size_t i = 0; i < N; ++i) total[i] -= worst.value[i];
    push(gk15_interval<N>(f, worst.a, mid, scale));
    push(gk15_interval<N>(f, mid, worst.b, scale));
  }
  // Re-sum from the intervals: the running sums accumulate cancellation error.
  result.value = {};
  result.error = 0.0;
  while (!queue.empty()) {
    const auto& iv = queue.top();
    for (std::size_t i = 0; i < N; ++i) result.value[i] += iv.value[i];
    result.error += iv.error;
    queue.pop();
  }
  return result;
}

}  // namespace dcv::detail
