#pragma once
/// \file
/// The accuracy asked of the cubatures of quadrature.h (A_φ, m_φ, J_φ over a star domain,
/// line integrals over frontier pieces); a light header, also used by the run config.

namespace dcv {

/// Requested accuracy. Integration stops when the estimated error is ≤
/// max(absolute, relative·|mass|) (for line integrals: ·|value|) or when max_evaluations calls
/// of the integrand would be exceeded (then converged = false).
struct QuadratureTolerance {
  double absolute = 1e-12;
  double relative = 1e-6;
  int max_evaluations = 200000;
};

}  // namespace dcv
