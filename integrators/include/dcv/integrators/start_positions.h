#pragma once
/// \file
/// Where a run starts: the state space Q_ε of the loop, seeded random starts uniform in it,
/// and the choice between random, configured and the map's start points.
#include <cstdint>
#include <string>
#include <vector>
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/integrators/run_config.h"
#include "dcv/maps/vec2.h"

namespace dcv {

/// Is p in Q_ε: strictly inside Q (exact locate) and dist(p, ∂Q) ≥ ε?
bool in_q_epsilon(const MapIndices& indices, Vec2 p, double epsilon);

/// N positions uniform in Q_ε: rejection sampling in the bounding box of Q with a
/// std::mt19937_64 seeded by `seed` and a portable uniform mapping ((bits >> 11)·2⁻⁵³),
/// so the same seed gives the same starts on every platform.
/// \throws std::runtime_error if 10⁶ draws per robot find no point (Q_ε nearly empty).
std::vector<Vec2> random_starts(const MapIndices& indices, int robots, double epsilon,
                                std::uint64_t seed);

/// Every config.failures[k].robot names one of `robots` robots, and at least one survives.
/// \throws InputError(where, "failures[k].robot" or "failures", …) otherwise (validate()
/// checks what needs no N: t ≥ 0, no robot twice).
void check_failures(const RunConfig& config, std::size_t robots, const std::string& where);

/// The starts of a run: random (config.robots set, no config.start), else config.start,
/// else the map's start points; check_failures() for their number. \throws InputError(where, "start[i]", …) for a start
/// outside Q_ε, or "start" when the map has none and no robots/start are configured.
std::vector<Vec2> start_positions(const RunConfig& config, const MapIndices& indices,
                                  const std::string& where);

}  // namespace dcv
