// A small deterministic SVG line plot (line_plot_svg.h).
#include "line_plot_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "svg_text.h"

namespace dcv::cli {
namespace {

std::string num(double v) { return fixed_number(v, 2); }

std::string label_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  /// A non-empty interval with a margin of 5 % (unit interval if nothing was added).
  void finish() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo <= 1e-300 + 1e-12 * std::abs(hi)) {
      const double pad = std::abs(hi) > 0 ? 0.05 * std::abs(hi) : 1.0;
      lo -= pad, hi += pad;
      return;
    }
    const double pad = 0.05 * (hi - lo);
    lo -= pad, hi += pad;
  }
};

/// About five "nice" tick values (1, 2, 5 × 10^k steps) in [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double f : {1.0, 2.0, 5.0, 10.0}) {
    step = f * mag;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push_back(v);
  return out;
}

}  // namespace

std::string render_line_plot(const LinePlot& plot) {
  const double left = 80, right = plot.y2_label.empty() ? 30 : 80, top = 40, bottom = 55;
  const double w = plot.width - left - right, h = plot.height - top - bottom;
  Range xr, yr, y2r;
  for (const PlotSeries& s : plot.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      xr.add(s.x[k]);
      (s.right_axis ? y2r : yr).add(s.y[k]);
    }
  }
  xr.finish(), yr.finish(), y2r.finish();
  const auto X = [&](double v) { return left + (v - xr.lo) / (xr.hi - xr.lo) * w; };
  const auto Y = [&](double v, bool second) {
    const Range& r = second ? y2r : yr;
    return top + (r.hi - v) / (r.hi - r.lo) * h;
  };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(plot.width) +
                    "\" height=\"" + num(plot.height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  svg += "<text x=\"" + num(plot.width / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" +
         xml_escape(plot.title) + "</text>\n";
  // Axes, ticks and grid.
  svg += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(w) + "\" height=\"" +
         num(h) + "\" fill=\"none\" stroke=\"#000000\"/>\n";
  for (const double v : ticks(xr.lo, xr.hi)) {
    svg += "<line x1=\"" + num(X(v)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(X(v)) + "\" y2=\"" +
           num(top + h) + "\" stroke=\"#e0e0e0\"/>\n";
    svg += "<text x=\"" + num(X(v)) + "\" y=\"" + num(top + h + 16) + "\" text-anchor=\"middle\">" +
           label_number(v) + "</text>\n";
  }
  for (const double v : ticks(yr.lo, yr.hi)) {
    svg += "<line x1=\"" + num(left) + "\" y1=\"" + num(Y(v, false)) + "\" x2=\"" + num(left + w) +
           "\" y2=\"" + num(Y(v, false)) + "\" stroke=\"#e0e0e0\"/>\n";
    svg += "<text x=\"" + num(left - 6) + "\" y=\"" + num(Y(v, false) + 4) + "\" text-anchor=\"end\">" +
           label_number(v) + "</text>\n";
  }
  if (!plot.y2_label.empty()) {
    for (const double v : ticks(y2r.lo, y2r.hi)) {
      svg += "<text x=\"" + num(left + w + 6) + "\" y=\"" + num(Y(v, true) + 4) + "\">" +
             label_number(v) + "</text>\n";
    }
    svg += "<text transform=\"translate(" + num(plot.width - 18) + "," + num(top + h / 2) +
           ") rotate(90)\" text-anchor=\"middle\">" + xml_escape(plot.y2_label) + "</text>\n";
  }
  svg += "<text x=\"" + num(left + w / 2) + "\" y=\"" + num(plot.height - 14) +
         "\" text-anchor=\"middle\">" + xml_escape(plot.x_label) + "</text>\n";
  svg += "<text transform=\"translate(18," + num(top + h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         xml_escape(plot.y_label) + "</text>\n";
  for (const double m : plot.x_marks) {
    if (!std::isfinite(m)) continue;
    svg += "<line x1=\"" + num(X(m)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(X(m)) + "\" y2=\"" +
           num(top + h) + "\" stroke=\"" + plot.mark_color + "\" stroke-opacity=\"0.5\"/>\n";
  }
  // Series: polylines broken at non-finite points, or markers.
  for (const PlotSeries& s : plot.series) {
    std::string d;
    bool pen_down = false;
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen_down = false;
        continue;
      }
      const std::string px = num(X(s.x[k])), py = num(Y(s.y[k], s.right_axis));
      if (s.markers) {
        svg += "<circle cx=\"" + px + "\" cy=\"" + py + "\" r=\"2.5\" fill=\"" + s.color + "\"/>\n";
        continue;
      }
      d += (pen_down ? "L" : "M") + px + "," + py + " ";
      pen_down = true;
    }
    if (!d.empty()) {
      svg += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"1.5\"" +
             (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
    }
  }
  // Legend, top left inside the frame.
  double ly = top + 16;
  for (const PlotSeries& s : plot.series) {
    if (s.label.empty()) continue;
    svg += "<line x1=\"" + num(left + 10) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(left + 34) +
           "\" y2=\"" + num(ly - 4) + "\" stroke=\"" + s.color + "\" stroke-width=\"2\"" +
           (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
    svg += "<text x=\"" + num(left + 40) + "\" y=\"" + num(ly) + "\">" + xml_escape(s.label) +
           (s.right_axis ? " (right axis)" : "") + "</text>\n";
    ly += 16;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace dcv::cli
