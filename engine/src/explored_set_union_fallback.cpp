/// \file
/// Boost.Geometry union with its default robustness policy (integer rescaling), used only
/// when the unrescaled union fails its consistency check (see checked_union). This file
/// must not define BOOST_GEOMETRY_NO_ROBUSTNESS; it runs Boost's algorithms on its own
/// point type so no template instantiation is shared with the unrescaled files.

// Boost 1.74's rescale policy trips GCC's -Wmaybe-uninitialized inside its own headers.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "explored_set_boost_types.h"

#include "explored_set_boost.h"  // declarations only; the macro it sets comes too late here

namespace dcv::explored {
namespace {

struct RPoint {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace
}  // namespace dcv::explored

BOOST_GEOMETRY_REGISTER_POINT_2D(dcv::explored::RPoint, double, boost::geometry::cs::cartesian,
                                 x, y)

namespace dcv::explored {
namespace {

using RPolygon = bg::model::polygon<RPoint, false, true>;
using RMulti = bg::model::multi_polygon<RPolygon>;

template <typename To, typename From>
To convert_multi(const From& from) {
  To to;
  for (const auto& poly : from) {
    typename To::value_type out;
    for (const auto& p : poly.outer()) out.outer().push_back({p.x, p.y});
    for (const auto& inner : poly.inners()) {
      out.inners().emplace_back();
      for (const auto& p : inner) out.inners().back().push_back({p.x, p.y});
    }
    to.push_back(std::move(out));
  }
  return to;
}

}  // namespace

BMulti union_with_rescaling(const BMulti& a, const BMulti& b) {
  const RMulti ra = convert_multi<RMulti>(a), rb = convert_multi<RMulti>(b);
  RMulti out;
  bg::union_(ra, rb, out);
  return convert_multi<BMulti>(out);
}

}  // namespace dcv::explored
