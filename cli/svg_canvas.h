#pragma once
/// \file
/// The map pictures' frame and colours, shared by `run`'s picture (svg_picture.cpp) and
/// `field`'s (field_svg.cpp): world metres to SVG pixels (y up → y down) and path data of
/// rings and polylines at 4 decimals.

#include <string>
#include <vector>

#include "dcv/maps/polygon_map.h"
#include "svg_text.h"

namespace dcv::cli {

// Colours after the thesis's figures: explored space light, unexplored grey, frontier red.
inline constexpr const char* kUnexplored = "#d9d9d9";
inline constexpr const char* kExplored = "#ffffff";
inline constexpr const char* kWall = "#000000";
inline constexpr const char* kFrontier = "#d62728";
inline constexpr const char* kRobotColours[] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                                                "#8c564b", "#e377c2", "#17becf", "#bcbd22"};

/// A picture coordinate at the pictures' precision.
inline std::string svg_number(double v) { return fixed_number(v, 4); }

/// World → SVG: x' = (x − x0)·scale, y' = (y1 − y)·scale.
class MapCanvas {
 public:
  MapCanvas(double x0, double y1, double scale) : x0_(x0), y1_(y1), s_(scale) {}
  double px(double v) const { return (v - x0_) * s_; }
  double py(double v) const { return (y1_ - v) * s_; }
  std::string x(double v) const { return svg_number(px(v)); }
  std::string y(double v) const { return svg_number(py(v)); }
  std::string len(double v) const { return svg_number(v * s_); }
  std::string point(Vec2 p) const { return x(p.x) + "," + y(p.y); }
  /// SVG path data of closed rings (evenodd fill makes holes).
  std::string rings(const std::vector<Ring>& rs) const {
    std::string d;
    for (const Ring& r : rs) {
      for (std::size_t i = 0; i < r.size(); ++i) d += (i == 0 ? "M" : "L") + point(r[i]) + " ";
      if (!r.empty()) d += "Z ";
    }
    return d;
  }
  std::string polyline(const std::vector<Vec2>& pts) const {
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i) d += (i == 0 ? "M" : "L") + point(pts[i]) + " ";
    return d;
  }

 private:
  double x0_, y1_, s_;
};

}  // namespace dcv::cli
