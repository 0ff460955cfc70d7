#pragma once
/// \file
/// The layout of the closed loop's ODE state: per robot 2, 3 or 4 numbers by the dynamics
/// (positions; the unicycle's heading δ_i; the double integrator's velocity), and the
/// conversions between it and positions and headings.
#include <cstddef>
#include <span>
#include <vector>
#include "dcv/integrators/run_config.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// Numbers of ODE state per robot: 2 (p_x, p_y) for normalised and single integrator,
/// 3 (p_x, p_y, δ) for the unicycle, 4 (p_x, p_y, ṗ_x, ṗ_y) for the double integrator.
/// Robot i's block starts at stride·i.
std::size_t state_stride(DynamicsKind dynamics);
/// The state at rest: positions, δ_i = headings[i] (unicycle), ṗ_i = 0 (double integrator).
std::vector<double> initial_state(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                                  const std::vector<double>& headings);
std::vector<Vec2> state_positions(DynamicsKind dynamics, std::span<const double> x);
/// Overwrites the positions of x (the other components are kept).
void set_state_positions(DynamicsKind dynamics, const std::vector<Vec2>& positions,
                         std::vector<double>& x);
/// The unicycle's δ_i wrapped into (−π, π]; empty for the other dynamics.
std::vector<double> state_headings(DynamicsKind dynamics, std::span<const double> x);

/// Packs the positions into the ODE state (x, y per robot).
std::vector<double> pack_positions(const std::vector<Vec2>& positions);

}  // namespace dcv
