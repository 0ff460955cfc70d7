#pragma once
/// \file
/// Exact point classification result (STYLE.md §3: the boundary case is a value, never
/// a bool decided with an epsilon).

namespace dcv {

/// Where a point lies relative to a closed set (Q, a visibility polygon, ...).
enum class Side { kInside, kOnBoundary, kOutside };

}  // namespace dcv
