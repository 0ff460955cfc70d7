#include "svg_picture.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#include "svg_canvas.h"

namespace dcv::cli {
namespace {

constexpr const char* kCell = "#1f77b4";

std::string num(double v) { return svg_number(v); }


}  // namespace

std::string render_svg(const Picture& pic, double ppm) {
  const PolygonMap& map = *pic.map;
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  for (const Vec2& v : map.boundary) {
    xmin = std::min(xmin, v.x);
    xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y);
    ymax = std::max(ymax, v.y);
  }
  const double margin = 0.02 * std::max(xmax - xmin, ymax - ymin);
  xmin -= margin;
  ymin -= margin;
  xmax += margin;
  ymax += margin;
  const MapCanvas c(xmin, ymax, ppm);
  const double width = (xmax - xmin) * ppm, height = (ymax - ymin) * ppm;
  const std::string stroke = num(std::max(1.0, 0.02 * ppm));

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width)
    << "\" height=\"" << num(height) << "\" viewBox=\"0 0 " << num(width) << " "
    << num(height) << "\">\n";
  if (!pic.title.empty()) o << "<title>" << xml_escape(pic.title) << "</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  std::vector<Ring> q{map.boundary};
  q.insert(q.end(), map.obstacles.begin(), map.obstacles.end());
  o << "<path d=\"" << c.rings(q) << "\" fill=\"" << kUnexplored << "\" fill-rule=\"evenodd\"/>\n";
  for (const auto& poly : pic.explored) {
    o << "<path d=\"" << c.rings(poly) << "\" fill=\"" << kExplored
      << "\" fill-rule=\"evenodd\"/>\n";
  }
  for (const Ring& cell : pic.cells) {
    if (cell.empty()) continue;
    o << "<path d=\"" << c.rings({cell}) << "\" fill=\"none\" stroke=\"" << kCell
      << "\" stroke-width=\"" << stroke << "\" stroke-dasharray=\"4 3\" opacity=\"0.6\"/>\n";
  }
  for (const auto& f : pic.frontier) {
    o << "<path d=\"" << c.polyline(f) << "\" fill=\"none\" stroke=\"" << kFrontier
      << "\" stroke-width=\"" << num(2 * std::max(1.0, 0.02 * ppm)) << "\"/>\n";
  }
  o << "<path d=\"" << c.rings(q) << "\" fill=\"none\" stroke=\"" << kWall << "\" stroke-width=\""
    << num(2 * std::max(1.0, 0.02 * ppm)) << "\"/>\n";
  for (std::size_t i = 0; i < pic.robots.size(); ++i) {
    const PictureRobot& r = pic.robots[i];
    const char* colour = kRobotColours[i % std::size(kRobotColours)];
    if (r.trajectory.size() > 1) {
      o << "<path d=\"" << c.polyline(r.trajectory) << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"" << stroke << "\"/>\n";
    }
    if (r.failed) {  // a cross where it stopped; it senses and integrates nothing
      const double h = std::max(4.0 / ppm, 0.12);  // m
      const Vec2 p = r.position;
      o << "<path d=\"M" << c.x(p.x - h) << ' ' << c.y(p.y - h) << 'L' << c.x(p.x + h) << ' '
        << c.y(p.y + h) << 'M' << c.x(p.x - h) << ' ' << c.y(p.y + h) << 'L' << c.x(p.x + h)
        << ' ' << c.y(p.y - h) << "\" stroke=\"" << colour << "\" stroke-width=\""
        << num(2 * std::max(1.0, 0.02 * ppm)) << "\"/>\n";
      continue;
    }
    if (pic.sensing_range > 0) {
      o << "<circle cx=\"" << c.x(r.position.x) << "\" cy=\"" << c.y(r.position.y) << "\" r=\""
        << c.len(pic.sensing_range) << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"" << stroke << "\" stroke-dasharray=\"6 4\"/>\n";
    }
    if (pic.integration_range > 0) {
      o << "<circle cx=\"" << c.x(r.position.x) << "\" cy=\"" << c.y(r.position.y) << "\" r=\""
        << c.len(pic.integration_range) << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"" << stroke << "\"/>\n";
    }
    o << "<circle cx=\"" << c.x(r.position.x) << "\" cy=\"" << c.y(r.position.y) << "\" r=\""
      << num(std::max(3.0, 0.08 * ppm)) << "\" fill=\"" << (r.fallback ? "white" : colour)
      << "\" stroke=\"" << colour << "\" stroke-width=\"" << stroke << "\"/>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace dcv::cli
