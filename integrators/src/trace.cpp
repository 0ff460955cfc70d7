#include "dcv/integrators/trace.h"

namespace dcv {

const char* to_string(RobotMode m) {
  return m == RobotMode::kExplore ? "explore" : "fallback";
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kExplored: return "explored";
    case RunStatus::kTMax: return "t_max";
    case RunStatus::kStalled: return "stalled";
    case RunStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

}  // namespace dcv
