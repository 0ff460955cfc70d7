// The strategy of a StrategyType (strategy_factory.h).
#include "dcv/engine/strategies/strategy_factory.h"

#include <stdexcept>

#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/coverage.h"
#include "dcv/engine/strategies/min_dist.h"
#include "dcv/engine/strategies/orientation.h"

namespace dcv {

std::unique_ptr<Strategy> make_strategy(StrategyType type, const StrategyParameters& parameters) {
  switch (type) {
    case StrategyType::kCentroidal: return std::make_unique<CentroidalDisCoverage>(parameters);
    case StrategyType::kOrientation: return std::make_unique<OrientationDisCoverage>(parameters);
    case StrategyType::kMinDist: return std::make_unique<MinDistStrategy>(parameters);
    case StrategyType::kFallback: return std::make_unique<FallbackStrategy>(parameters);
    case StrategyType::kCoverageCover:
      return std::make_unique<CoverageStrategy>(CoverageObjective::kCover, parameters);
    case StrategyType::kCoverageArea:
      return std::make_unique<CoverageStrategy>(CoverageObjective::kArea, parameters);
    case StrategyType::kCoverageLimited:
      return std::make_unique<CoverageStrategy>(CoverageObjective::kLimited, parameters);
  }
  throw std::invalid_argument("make_strategy: unknown strategy type");
}

}  // namespace dcv
