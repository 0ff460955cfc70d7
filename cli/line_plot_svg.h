#pragma once
/// \file
/// A small SVG line plot (time series of H, explored fraction, …) for the analysis
/// subcommands (`lyapunov --svg`, `compare --svg`): axes with ticks, one or two vertical
/// axes, a legend, and optional markers (e.g. the mapping jumps of H(t)).

#include <string>
#include <vector>

namespace dcv::cli {

struct PlotSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string color = "#1f77b4";
  bool right_axis = false;   ///< drawn against the second (right) vertical axis
  bool dashed = false;
  bool markers = false;      ///< a small circle at every point instead of a line
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string y2_label;       ///< empty: no right axis
  std::vector<PlotSeries> series;
  /// Vertical marks across the plot at these x (e.g. violations), drawn in `mark_color`.
  std::vector<double> x_marks;
  std::string mark_color = "#d62728";
  double width = 900.0;
  double height = 420.0;
};

/// The SVG document. Non-finite points are skipped (a gap in the line). Deterministic text.
std::string render_line_plot(const LinePlot& plot);

}  // namespace dcv::cli
