#pragma once
/// \file
/// Helpers shared by the whole-run tests: library maps (support/library_maps.h), the coarse test configuration and the
/// invariants every trace must satisfy.

#include <gtest/gtest.h>

#include <string>

#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/map_io.h"
#include "support/library_maps.h"

namespace dcv::test {

/// Coarse sensing arcs (chords of sagitta 5 cm instead of 1 mm) keep the frontier short in
/// segments: the frontier density's distance queries dominate the run time.
inline RunConfig base_config(const std::string& name) {
  RunConfig c;
  c.map = name;
  c.sagitta = 0.05;
  return c;
}

/// Invariants of every trace: robots strictly inside Q and at least ε from ∂Q at every
/// sample, sample times increasing, the explored fraction in [0, 1] and never decreasing, a
/// robot in fallback mode has no frontier share (and counts as unemployed), the milestones
/// are ordered.
inline void expect_invariants(const Trace& trace, const MapIndices& indices, double epsilon) {
  ASSERT_FALSE(trace.samples.empty());
  double previous = 0.0;
  double previous_t = -1.0;
  for (const TraceSample& s : trace.samples) {
    EXPECT_GT(s.t, previous_t);
    previous_t = s.t;
    EXPECT_GE(s.explored_fraction, previous) << "t = " << s.t;
    EXPECT_LE(s.explored_fraction, 1.0 + 1e-12) << "t = " << s.t;
    previous = s.explored_fraction;
    std::size_t fallback = 0;
    for (const RobotSample& r : s.robots) {
      EXPECT_EQ(indices.contracted().locate(r.position), Side::kInside) << "t = " << s.t;
      // With ε = 0 the locate above is the whole condition (inside Q means distance > 0).
      if (epsilon > 0.0) {
        EXPECT_GE(indices.contracted().boundary_distance(r.position), epsilon) << "t = " << s.t;
      }
      if (r.mode == RobotMode::kFallback) {
        ++fallback;
        EXPECT_EQ(r.frontier_length, 0.0) << "t = " << s.t;
      }
    }
    const bool explored = trace.milestones[3] && s.t >= *trace.milestones[3];
    if (!explored) {  // unemployment counts 0 once explored (section 5.4)
      EXPECT_LE(static_cast<double>(fallback), s.unemployment * s.robots.size() + 1e-9)
          << "t = " << s.t;
    }
  }
  for (std::size_t k = 1; k < trace.milestones.size(); ++k) {
    if (trace.milestones[k]) {
      ASSERT_TRUE(trace.milestones[k - 1]);
      EXPECT_LE(*trace.milestones[k - 1], *trace.milestones[k]);
    }
  }
}

}  // namespace dcv::test
