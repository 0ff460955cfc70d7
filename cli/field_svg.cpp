// The picture of `discoverage field` (field_svg.h): the map in the colours of svg_picture.cpp,
// arrows, critical points by class with a legend, the separatrix, the robots.
#include "field_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "svg_canvas.h"

namespace dcv::cli {
namespace {

constexpr const char* kSeparatrix = "#000000";

struct ClassStyle {
  const char* kind;
  const char* colour;
  const char* label;
};
constexpr ClassStyle kClasses[] = {
    {"maximum", "#d62728", "maximum (unstable)"},
    {"saddle", "#ff7f0e", "saddle"},
    {"minimum", "#1f77b4", "minimum (stable)"},
    {"degenerate", "#9467bd", "degenerate"},
};

/// Assumption 4.2: the angle bins of the cells (degrees, colour, label).
struct AngleBin {
  double from;
  const char* colour;
  const char* label;
};
constexpr AngleBin kAngleBins[] = {
    {1.0, "#fee08b", "angle 1-10 deg"},
    {10.0, "#fc8d59", "angle 10-90 deg"},
    {90.0, "#d73027", "angle > 90 deg (ascends H*)"},
};

std::string num(double v) { return svg_number(v); }


/// Path data of one arrow centred at q along u (unit), `length` m long.
std::string arrow(const MapCanvas& c, Vec2 q, Vec2 u, double length) {
  const Vec2 tail = q - (0.5 * length) * u, head = q + (0.5 * length) * u;
  const double wing = 0.35 * length, ca = std::cos(0.45), sa = std::sin(0.45);
  const Vec2 back{-u.x, -u.y};
  const Vec2 w1{ca * back.x - sa * back.y, sa * back.x + ca * back.y};
  const Vec2 w2{ca * back.x + sa * back.y, -sa * back.x + ca * back.y};
  return "M" + c.point(tail) + " L" + c.point(head) + " M" + c.point(head + wing * w1) + " L" +
         c.point(head) + " L" + c.point(head + wing * w2) + " ";
}

std::string marker(const std::string& kind, double cx, double cy, double s, const char* colour,
                   const std::string& stroke) {
  std::ostringstream o;
  if (kind == "maximum") {
    o << "<path d=\"M" << num(cx) << "," << num(cy - s) << " L" << num(cx + s) << ","
      << num(cy + 0.8 * s) << " L" << num(cx - s) << "," << num(cy + 0.8 * s)
      << " Z\" fill=\"" << colour << "\" stroke=\"black\" stroke-width=\"" << stroke << "\"/>\n";
  } else if (kind == "saddle") {
    o << "<path d=\"M" << num(cx - s) << "," << num(cy - s) << " L" << num(cx + s) << ","
      << num(cy + s) << " M" << num(cx - s) << "," << num(cy + s) << " L" << num(cx + s) << ","
      << num(cy - s) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
      << num(0.5 * s) << "\"/>\n";
  } else if (kind == "minimum") {
    o << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"" << num(0.85 * s)
      << "\" fill=\"" << colour << "\" stroke=\"black\" stroke-width=\"" << stroke << "\"/>\n";
  } else {
    o << "<path d=\"M" << num(cx) << "," << num(cy - s) << " L" << num(cx + s) << "," << num(cy)
      << " L" << num(cx) << "," << num(cy + s) << " L" << num(cx - s) << "," << num(cy)
      << " Z\" fill=\"" << colour << "\" stroke=\"black\" stroke-width=\"" << stroke << "\"/>\n";
  }
  return o.str();
}

const char* class_colour(const std::string& kind) {
  for (const ClassStyle& s : kClasses) {
    if (kind == s.kind) return s.colour;
  }
  return kClasses[3].colour;
}

}  // namespace

std::string render_field_svg(const FieldPicture& pic, double ppm) {
  const PolygonMap& map = *pic.map;
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  for (const Vec2& v : map.boundary) {
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  }
  const double margin = 0.02 * std::max(xmax - xmin, ymax - ymin);
  xmin -= margin, ymin -= margin, xmax += margin, ymax += margin;
  const MapCanvas c(xmin, ymax, ppm);
  const double width = (xmax - xmin) * ppm, height = (ymax - ymin) * ppm;
  const double base = std::max(1.0, 0.02 * ppm);
  const std::string stroke = num(base);

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width)
    << "\" height=\"" << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\">\n";
  if (!pic.title.empty()) o << "<title>" << xml_escape(pic.title) << "</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  std::vector<Ring> q{map.boundary};
  q.insert(q.end(), map.obstacles.begin(), map.obstacles.end());
  o << "<path d=\"" << c.rings(q) << "\" fill=\"" << kUnexplored << "\" fill-rule=\"evenodd\"/>\n";
  for (const auto& poly : pic.explored) {
    o << "<path d=\"" << c.rings(poly) << "\" fill=\"" << kExplored << "\" fill-rule=\"evenodd\"/>\n";
  }

  // Assumption 4.2: cells coloured by the angle between the gradients.
  if (pic.assumption) {
    const double h = pic.spacing;
    for (std::size_t b = 0; b < std::size(kAngleBins); ++b) {
      std::string d;
      for (const FieldArrow& a : pic.field) {
        if (!std::isfinite(a.angle_deg) || a.angle_deg < kAngleBins[b].from) continue;
        if (b + 1 < std::size(kAngleBins) && a.angle_deg >= kAngleBins[b + 1].from) continue;
        d += "M" + c.point(a.position + Vec2{-0.5 * h, -0.5 * h}) + " L" +
             c.point(a.position + Vec2{0.5 * h, -0.5 * h}) + " L" +
             c.point(a.position + Vec2{0.5 * h, 0.5 * h}) + " L" +
             c.point(a.position + Vec2{-0.5 * h, 0.5 * h}) + " Z ";
      }
      if (!d.empty()) {
        o << "<path d=\"" << d << "\" fill=\"" << kAngleBins[b].colour
          << "\" opacity=\"0.7\" stroke=\"none\"/>\n";
      }
    }
  }

  for (const auto& f : pic.frontier) {
    o << "<path d=\"" << c.polyline(f) << "\" fill=\"none\" stroke=\"" << kFrontier
      << "\" stroke-width=\"" << num(2 * base) << "\"/>\n";
  }
  o << "<path d=\"" << c.rings(q) << "\" fill=\"none\" stroke=\"" << kWall << "\" stroke-width=\""
    << num(2 * base) << "\"/>\n";

  // Arrows: one path per robot and shade (five steps of log10 of the magnitude, down to 1e-4
  // of the largest), so that the file stays small for fine grids.
  double largest = 0.0;
  for (const FieldArrow& a : pic.field) largest = std::max(largest, norm(a.field));
  std::map<std::pair<std::size_t, int>, std::string> paths;
  for (const FieldArrow& a : pic.field) {
    const double m = norm(a.field);
    if (!(m > 0) || !(largest > 0)) continue;
    const Vec2 u = (1.0 / m) * a.field;
    const double ratio = m / largest;
    const int shade = std::clamp(static_cast<int>(std::floor(-std::log10(ratio))), 0, 4);
    const double length = pic.arrows == ArrowStyle::kNormalised ? 0.8 * pic.spacing
                                                                : 0.9 * pic.spacing * ratio;
    if (!(length * ppm > 0.5)) continue;  // below half a pixel
    paths[{a.robot, pic.arrows == ArrowStyle::kNormalised ? shade : 0}] +=
        arrow(c, a.position, u, length);
  }
  for (const auto& [key, d] : paths) {
    const double opacity = 1.0 - 0.18 * key.second;
    o << "<path d=\"" << d << "\" fill=\"none\" stroke=\""
      << kRobotColours[key.first % std::size(kRobotColours)] << "\" stroke-width=\""
      << num(0.75 * base) << "\" opacity=\"" << num(opacity) << "\"/>\n";
  }

  for (const auto& line : pic.separatrix) {
    o << "<path d=\"" << c.polyline(line) << "\" fill=\"none\" stroke=\"" << kSeparatrix
      << "\" stroke-width=\"" << num(2.5 * base) << "\" stroke-linejoin=\"round\"/>\n";
  }

  for (std::size_t i = 0; i < pic.robots.size(); ++i) {
    const Vec2 r = pic.robots[i];
    const char* colour = kRobotColours[i % std::size(kRobotColours)];
    if (pic.integration_range > 0 && std::isfinite(pic.integration_range)) {
      o << "<circle cx=\"" << c.x(r.x) << "\" cy=\"" << c.y(r.y) << "\" r=\""
        << c.len(pic.integration_range) << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"" << stroke << "\"/>\n";
    }
    o << "<circle cx=\"" << c.x(r.x) << "\" cy=\"" << c.y(r.y) << "\" r=\""
      << num(std::max(3.0, 0.08 * ppm)) << "\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-width=\"" << num(1.5 * base) << "\"/>\n";
  }

  const double s = std::max(4.0, 0.1 * ppm);
  for (const FieldMarker& m : pic.critical_points) {
    o << marker(m.kind, c.px(m.position.x), c.py(m.position.y), s, class_colour(m.kind), stroke);
  }

  // Legend: the classes, the separatrix, the frontier and, if measured, the angle bins.
  const double line = 18.0, x0 = 8.0, y0 = 8.0;
  const std::size_t rows = std::size(kClasses) + 2 + (pic.assumption ? std::size(kAngleBins) : 0);
  o << "<g font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"190\" height=\""
    << num(line * static_cast<double>(rows) + 8.0)
    << "\" fill=\"white\" opacity=\"0.85\" stroke=\"#888888\"/>\n";
  double yy = y0 + 4.0 + 0.5 * line;
  const auto label = [&](const std::string& text) {
    o << "<text x=\"" << num(x0 + 30.0) << "\" y=\"" << num(yy + 4.0) << "\">" << xml_escape(text)
      << "</text>\n";
    yy += line;
  };
  for (const ClassStyle& k : kClasses) {
    o << marker(k.kind, x0 + 15.0, yy, 5.0, k.colour, "1");
    label(k.label);
  }
  o << "<path d=\"M" << num(x0 + 6.0) << "," << num(yy) << " L" << num(x0 + 24.0) << ","
    << num(yy) << "\" stroke=\"" << kSeparatrix << "\" stroke-width=\"3\"/>\n";
  label("separatrix");
  o << "<path d=\"M" << num(x0 + 6.0) << "," << num(yy) << " L" << num(x0 + 24.0) << ","
    << num(yy) << "\" stroke=\"" << kFrontier << "\" stroke-width=\"3\"/>\n";
  label("frontier");
  if (pic.assumption) {
    for (const AngleBin& b : kAngleBins) {
      o << "<rect x=\"" << num(x0 + 9.0) << "\" y=\"" << num(yy - 6.0)
        << "\" width=\"12\" height=\"12\" fill=\"" << b.colour << "\"/>\n";
      label(b.label);
    }
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace dcv::cli
