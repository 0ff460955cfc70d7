#pragma once
/// \file
/// Exact point classification result (STYLE.md §3: the boundary case is a value, never
/// a bool decided with an epsilon).

namespace dcv {

/// Where a point lies relative to a closed set (a ring, Q, a visibility polygon, S, ...).
/// The one classification type of every module.
enum class Side { kInside, kOnBoundary, kOutside };

}  // namespace dcv
