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

/// Invariants of every trace: robots in Q_ε at every sample, the explored fraction never
/// decreases, the milestones are ordered.
inline void expect_invariants(const Trace& trace, const MapIndices& indices, double epsilon) {
  ASSERT_FALSE(trace.samples.empty());
  double previous = 0.0;
  for (const TraceSample& s : trace.samples) {
    EXPECT_GE(s.explored_fraction, previous) << "t = " << s.t;
    previous = s.explored_fraction;
    for (const RobotSample& r : s.robots) {
      EXPECT_EQ(indices.contracted().locate(r.position), Side::kInside) << "t = " << s.t;
      EXPECT_GE(indices.contracted().boundary_distance(r.position), epsilon) << "t = " << s.t;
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
