#pragma once
/// \file
/// The one place that knows every strategy: a StrategyType to its Strategy object
/// (centroidal (4.7)/(4.23), orientation (4.40)–(4.49), MinDist (3.27), the fallback of
/// §4.2.5, coverage (3.14)/(3.18)/(3.21)).

#include <memory>

#include "dcv/engine/strategies/strategy.h"

namespace dcv {

/// The strategy of that type. Validates the parameters (validate(StrategyParameters)).
std::unique_ptr<Strategy> make_strategy(StrategyType type, const StrategyParameters& parameters);

}  // namespace dcv
