#pragma once
/// \file
/// Boost.Geometry model types of the explored set (private). Include explored_set_boost.h
/// instead, except in explored_set_union_fallback.cpp (see there).

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/register/point.hpp>

namespace dcv::explored {

struct BPoint {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace dcv::explored

BOOST_GEOMETRY_REGISTER_POINT_2D(dcv::explored::BPoint, double, boost::geometry::cs::cartesian,
                                 x, y)

namespace dcv::explored {

namespace bg = boost::geometry;
/// Counter-clockwise, closed (last point repeats the first).
using BPolygon = bg::model::polygon<BPoint, false, true>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BBox = bg::model::box<BPoint>;
using BRing = BPolygon::ring_type;

}  // namespace dcv::explored
