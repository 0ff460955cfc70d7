#pragma once
/// \file
/// The picture of `discoverage field` (Figs. 4.6, 4.7, 4.9): the map, the explored set, the
/// frontier, the arrows of the field, the critical points by class, the separatrix, the
/// robots with their integration circles and, with the Assumption 4.2 measurement, the grid
/// cells coloured by the angle between the analytic and the difference gradient. Plain data
/// in, SVG text out; the map's style is svg_picture.h's.

#include <string>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv::cli {

enum class ArrowStyle {
  kNormalised,  ///< every arrow 0.8·H long, shaded by its magnitude (log scale)
  kLength,      ///< length ∝ magnitude, the largest 0.9·H
};

struct FieldArrow {
  Vec2 position;
  Vec2 field;              ///< −∂H_i/∂p_i (its length is the magnitude)
  std::size_t robot = 0;
  /// ∠(analytic, finite difference) of Assumption 4.2 in degrees; NaN if not measured or
  /// not counted.
  double angle_deg = 0.0;
};

struct FieldMarker {
  Vec2 position;
  std::string kind;  ///< "maximum", "saddle", "minimum", "degenerate"
};

struct FieldPicture {
  const PolygonMap* map = nullptr;
  /// Explored set S: each entry an outer ring followed by its holes.
  std::vector<std::vector<Ring>> explored;
  std::vector<std::vector<Vec2>> frontier;
  std::vector<Vec2> robots;
  double integration_range = 0.0;  ///< r̄ (solid circle about each robot; 0: none)
  double spacing = 0.25;           ///< H of the grid
  ArrowStyle arrows = ArrowStyle::kNormalised;
  std::vector<FieldArrow> field;
  std::vector<FieldMarker> critical_points;
  std::vector<std::vector<Vec2>> separatrix;
  bool assumption = false;         ///< colour the cells by angle_deg, with its legend
  std::string title;
};

/// SVG 1.1 text, 1 m = `pixels_per_metre` px, y up. Deterministic for the same input.
std::string render_field_svg(const FieldPicture& picture, double pixels_per_metre = 60.0);

}  // namespace dcv::cli
