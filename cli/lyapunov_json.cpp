#include "lyapunov_json.h"

#include <cmath>
#include <limits>

#include "line_plot_svg.h"

namespace dcv::cli {
namespace {

nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

nlohmann::ordered_json robot_or_null(const std::optional<std::size_t>& robot) {
  return robot ? nlohmann::ordered_json(*robot) : nlohmann::ordered_json();
}

}  // namespace

nlohmann::ordered_json lyapunov_json(const LyapunovReport& r) {
  nlohmann::ordered_json j;
  j["objective"] = r.objective;
  j["rate"] = r.rate;
  j["intervals"] = r.intervals;
  j["flow_violations"] = r.flow_violations;
  j["flow_violations_outer"] = r.flow_violations_outer;
  j["flow_violations_fallback"] = r.flow_violations_fallback;
  j["reduced_violations"] = r.reduced_violations;
  j["largest_flow_increase"] = r.largest_flow_increase;
  j["tolerance"] = r.tolerance;
  j["tolerance_median"] = r.tolerance_median;
  j["sign_disagreement_share"] = r.sign_disagreement_share;
  j["jumps"] = {{"count", r.jumps.count},
                {"positive", r.jumps.positive},
                {"negative", r.jumps.negative},
                {"largest", r.jumps.largest}};
  auto& violations = j["violations"] = nlohmann::ordered_json::array();
  for (const LyapunovViolation& v : r.violations) {
    violations.push_back({{"interval", v.interval},
                          {"t0", v.t0},
                          {"t1", v.t1},
                          {"robot_or_null", robot_or_null(v.robot)},
                          {"delta_H", v.delta_H},
                          {"tolerance", v.tolerance},
                          {"largest_robot", robot_or_null(v.largest_robot)},
                          {"largest_robot_in_fallback", v.largest_robot_in_fallback}});
  }
  // One column per quantity (compact for runs of thousands of intervals).
  nlohmann::ordered_json series;
  for (const char* key : {"t0", "t1", "H0", "H1", "H1_next", "flow_change", "flow_change_outer", "flow_change_reduced", "predicted_change",
                          "jump", "perturbation_change", "tolerance"}) {
    series[key] = nlohmann::ordered_json::array();
  }
  for (const LyapunovInterval& iv : r.series) {
    series["t0"].push_back(iv.t0);
    series["t1"].push_back(iv.t1);
    series["H0"].push_back(iv.H0);
    series["H1"].push_back(iv.H1);
    series["H1_next"].push_back(iv.H1_next);
    series["flow_change"].push_back(iv.flow_change);
    series["flow_change_outer"].push_back(iv.flow_change_outer);
    series["flow_change_reduced"].push_back(iv.flow_change_reduced);
    series["predicted_change"].push_back(finite_or_null(iv.predicted_change));
    series["jump"].push_back(iv.jump);
    series["perturbation_change"].push_back(iv.perturbation_change);
    series["tolerance"].push_back(iv.tolerance);
  }
  j["series"] = std::move(series);
  if (r.assumption.every > 0) {
    const AssumptionAlongRun& a = r.assumption;
    nlohmann::ordered_json ja;
    ja["every"] = a.every;
    ja["note"] = a.note;
    ja["counted"] = a.counted;
    ja["max_angle_deg"] = finite_or_null(a.max_angle_deg);
    ja["median_angle_deg"] = finite_or_null(a.median_angle_deg);
    ja["median_relative_error"] = finite_or_null(a.median_relative_error);
    ja["share_over_90_deg"] = finite_or_null(a.share_over_90_deg);
    auto& samples = ja["samples"] = nlohmann::ordered_json::array();
    for (const AssumptionAlongRun::Sample& s : a.samples) {
      samples.push_back({{"interval", s.interval}, {"t", s.t}, {"robot", s.robot},
                         {"angle_deg", finite_or_null(s.angle_deg)},
                         {"relative_error", finite_or_null(s.relative_error)}, {"counted", s.counted}});
    }
    j["assumption_4_2"] = std::move(ja);
  }
  return j;
}

std::string lyapunov_svg(const LyapunovReport& r, const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "t";
  plot.y_label = "H";
  PlotSeries flow{"H along the flow (S_j frozen)", {}, {}, "#1f77b4"};
  PlotSeries jumps{"mapping jumps", {}, {}, "#ff7f0e"};
  const double gap = std::numeric_limits<double>::quiet_NaN();
  for (const LyapunovInterval& iv : r.series) {
    flow.x.insert(flow.x.end(), {iv.t0, iv.t1, gap});
    flow.y.insert(flow.y.end(), {iv.H0, iv.H1, gap});
    jumps.x.insert(jumps.x.end(), {iv.t1, iv.t1, gap});
    jumps.y.insert(jumps.y.end(), {iv.H1, iv.H1_next, gap});
  }
  plot.series = {flow, jumps};
  for (const LyapunovViolation& v : r.violations) plot.x_marks.push_back(0.5 * (v.t0 + v.t1));
  if (!plot.x_marks.empty()) plot.series.push_back({"flow violations (vertical marks)", {}, {}, plot.mark_color});
  return render_line_plot(plot);
}

}  // namespace dcv::cli
