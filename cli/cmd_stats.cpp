// `discoverage stats RESULTS.jsonl [--json | --csv] [--svg-dir DIR] [--replicate R]`: the
// statistics of section 5.4 over a batch's results file (docs/stats.md): per group of runs
// with the same varied parameters the mean ± σ of the times to 90/95/98/100 % (Tables
// 5.1/5.2), the status counts, the per-time band of the explored fraction and the mean
// unemployment (Figures 5.3/5.5) with the time-optimal bound (5.4)/(5.5); with --svg-dir one
// plot per group and, from kept traces, the trajectories of one replicate under every
// strategy of a family side by side (Figures 5.4/5.6).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "svg_text.h"
#include "atomic_file.h"
#include "batch_results_json.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/analysis/batch_statistics.h"
#include "dcv/maps/input_error.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct StatsOptions {
  std::string results;
  bool json = false;
  bool csv = false;
  std::string svg_dir;
  std::string map_dir;                   ///< base of the traces' relative map paths
  std::optional<std::size_t> replicate;  ///< for the trajectory pictures
  std::size_t replicate_flag = 0;        ///< --replicate's value as parsed
};

// ---------------------------------------------------------------------------------------------
// Reading

struct ResultsFile {
  std::vector<BatchRunResult> runs;
  std::vector<std::size_t> lines;  ///< 1-based line of each run
};

ResultsFile read_results(const std::string& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file, "", "is a directory, not a results file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot be read (no such file or no permission)");
  ResultsFile out;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines
    out.runs.push_back(parse_result_line(line, file + ":" + std::to_string(n)));
    out.lines.push_back(n);
  }
  if (in.bad()) throw InputError(file, "", "read error");
  return out;
}

std::vector<GroupStatistics> compute(const std::string& file, const ResultsFile& results) {
  try {
    return batch_statistics(results.runs);
  } catch (const BatchStatisticsError& e) {
    std::string fault = e.what();
    if (e.related()) fault += " (line " + std::to_string(results.lines[*e.related()]) + ")";
    throw InputError(file + ":" + std::to_string(results.lines[e.run()]), e.key(), fault);
  }
}

// ---------------------------------------------------------------------------------------------
// Shared formatting

std::string percent_name(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", 100.0 * fraction);
  return buf;
}

/// A parameter value for people: a JSON string without its quotes, anything else as JSON.
std::string param_text(const std::string& json_value) {
  const Json v = Json::parse(json_value);
  return v.is_string() ? v.get<std::string>() : json_text(v);
}

std::optional<std::string> param_value(const GroupStatistics& g, const std::string& key) {
  for (const auto& [k, v] : g.params) {
    if (k == key) return param_text(v);
  }
  return std::nullopt;
}

/// The parameter keys over all groups, in order of first appearance.
std::vector<std::string> param_keys(const std::vector<GroupStatistics>& groups) {
  std::vector<std::string> keys;
  for (const GroupStatistics& g : groups) {
    for (const auto& [k, v] : g.params) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    }
  }
  return keys;
}

bool several_batches(const std::vector<GroupStatistics>& groups) {
  for (const GroupStatistics& g : groups) {
    if (g.batch != groups.front().batch) return true;
  }
  return false;
}

std::string fixed2(double v) { return fixed(v, 2); }

Json optional_number(const std::optional<double>& v) { return v ? Json(*v) : Json(); }

// ---------------------------------------------------------------------------------------------
// JSON (docs/stats.schema.json)

Json summary_json(const SampleSummary& s) {
  Json j;
  j["n"] = s.n;
  j["mean"] = optional_number(s.mean);
  j["std"] = optional_number(s.stddev);
  j["min"] = optional_number(s.min);
  j["median"] = optional_number(s.median);
  j["max"] = optional_number(s.max);
  return j;
}

struct GroupFiles {
  std::string svg;           ///< the group's plot, relative to --svg-dir
  std::string trajectories;  ///< its family's trajectory picture, if written
};

Json group_json(const GroupStatistics& g, const GroupFiles* files) {
  Json j;
  j["batch"] = g.batch;
  Json params = Json::object();
  for (const auto& [k, v] : g.params) params[k] = Json::parse(v);
  j["params"] = std::move(params);
  j["runs"] = g.runs;
  Json counts = Json::object();
  for (std::size_t s = 0; s < kBatchStatuses.size(); ++s) counts[kBatchStatuses[s]] = g.status_counts[s];
  j["status_counts"] = std::move(counts);
  Json milestones = Json::object();
  for (std::size_t m = 0; m < kMilestoneFractions.size(); ++m) {
    milestones[milestone_key(kMilestoneFractions[m])] = summary_json(g.milestones[m]);
  }
  j["milestones"] = std::move(milestones);
  j["final_time"] = summary_json(g.final_time);
  j["time_optimal"] = optional_number(g.time_optimal);
  j["sample_spacing"] = g.sample_spacing;
  Json wall;
  wall["total"] = g.wall_seconds_total;
  wall["mean"] = g.runs ? g.wall_seconds_total / static_cast<double>(g.runs) : 0.0;
  wall["max"] = g.wall_seconds_max;
  j["wall_seconds"] = std::move(wall);
  if (g.unemployment_peak) {
    j["unemployment_peak"] = {{"t", g.unemployment_peak->first}, {"value", g.unemployment_peak->second}};
  } else {
    j["unemployment_peak"] = nullptr;
  }
  Json band;
  band["runs"] = g.band.runs;
  band["t"] = g.band.t;
  band["median"] = g.band.median;
  band["q25"] = g.band.q25;
  band["q75"] = g.band.q75;
  band["best"] = g.band.best;
  band["worst"] = g.band.worst;
  band["mean"] = g.band.mean;
  band["unemployment"] = g.band.unemployment;
  band["running"] = g.band.running;
  j["band"] = std::move(band);
  if (files) {
    j["svg"] = files->svg;
    if (!files->trajectories.empty()) j["trajectories_svg"] = files->trajectories;
  }
  return j;
}

// ---------------------------------------------------------------------------------------------
// Markdown and CSV

std::string milestone_cell(const SampleSummary& s, std::size_t runs) {
  if (s.n == 0) return "–";
  std::string cell = fixed2(*s.mean);
  if (s.stddev) cell += " ± " + fixed2(*s.stddev);
  if (s.n != runs) cell += " (n=" + std::to_string(s.n) + ")";
  return cell;
}

std::string markdown_escape(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n') out += ' ';
    else out += ch;
  }
  return out;
}

std::string markdown_table(const std::vector<GroupStatistics>& groups) {
  const std::vector<std::string> keys = param_keys(groups);
  const bool batch_column = !groups.empty() && several_batches(groups);
  std::vector<std::string> header;
  if (batch_column) header.push_back("batch");
  for (const std::string& k : keys) header.push_back(k);
  if (keys.empty()) header.push_back("params");
  header.push_back("runs");
  for (const char* s : kBatchStatuses) header.push_back(s);
  for (const double f : kMilestoneFractions) header.push_back(percent_name(f) + " %");
  header.push_back("optimum (5.5)");
  header.push_back("wall s");
  std::ostringstream o;
  o << "|";
  for (const std::string& h : header) o << " " << markdown_escape(h) << " |";
  o << "\n|";
  for (std::size_t c = 0; c < header.size(); ++c) {
    // Parameters left-aligned, numbers right-aligned.
    const bool text = c < (batch_column ? 1u : 0u) + std::max<std::size_t>(keys.size(), 1);
    o << (text ? " --- |" : " ---: |");
  }
  o << "\n";
  for (const GroupStatistics& g : groups) {
    o << "|";
    if (batch_column) o << " " << g.batch << " |";
    for (const std::string& k : keys) o << " " << markdown_escape(param_value(g, k).value_or("")) << " |";
    if (keys.empty()) o << " (none) |";
    o << " " << g.runs << " |";
    for (const std::size_t c : g.status_counts) o << " " << c << " |";
    for (const SampleSummary& s : g.milestones) o << " " << milestone_cell(s, g.runs) << " |";
    o << " " << (g.time_optimal ? fixed2(*g.time_optimal) : std::string("–")) << " |";
    o << " " << fixed(g.wall_seconds_total, 1) << " |\n";
  }
  o << "\nmean ± σ of the time to each explored fraction over the runs that reached it (σ: sample "
       "standard deviation, n − 1; (n=k): k runs reached it); time in the runs' unit "
       "(iterations in discrete time, s in continuous); optimum: the time-optimal bound (5.5).\n";
  return o.str();
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

/// Full precision (the shortest text that reads back to the same double); empty if absent.
std::string csv_number(const std::optional<double>& v) { return v ? Json(*v).dump() : ""; }

std::string csv_table(const std::vector<GroupStatistics>& groups) {
  const std::vector<std::string> keys = param_keys(groups);
  std::vector<std::string> header{"batch"};
  for (const std::string& k : keys) header.push_back(k);
  header.push_back("runs");
  for (const char* s : kBatchStatuses) header.push_back(s);
  for (const double f : kMilestoneFractions) {
    const std::string t = "t" + percent_name(f);
    for (const char* what : {"_n", "_mean", "_std", "_min", "_median", "_max"}) header.push_back(t + what);
  }
  for (const char* h : {"final_time_mean", "final_time_std", "time_optimal", "sample_spacing",
                        "wall_seconds_total", "wall_seconds_max", "unemployment_peak",
                        "unemployment_peak_t"}) {
    header.push_back(h);
  }
  std::ostringstream o;
  for (std::size_t c = 0; c < header.size(); ++c) o << (c ? "," : "") << csv_field(header[c]);
  o << "\n";
  for (const GroupStatistics& g : groups) {
    std::vector<std::string> row{g.batch};
    for (const std::string& k : keys) row.push_back(param_value(g, k).value_or(""));
    row.push_back(std::to_string(g.runs));
    for (const std::size_t c : g.status_counts) row.push_back(std::to_string(c));
    for (const SampleSummary& s : g.milestones) {
      row.push_back(std::to_string(s.n));
      for (const auto& v : {s.mean, s.stddev, s.min, s.median, s.max}) row.push_back(csv_number(v));
    }
    row.push_back(csv_number(g.final_time.mean));
    row.push_back(csv_number(g.final_time.stddev));
    row.push_back(csv_number(g.time_optimal));
    row.push_back(csv_number(g.sample_spacing));
    row.push_back(csv_number(g.wall_seconds_total));
    row.push_back(csv_number(g.wall_seconds_max));
    row.push_back(csv_number(g.unemployment_peak ? std::optional(g.unemployment_peak->second) : std::nullopt));
    row.push_back(csv_number(g.unemployment_peak ? std::optional(g.unemployment_peak->first) : std::nullopt));
    for (std::size_t c = 0; c < row.size(); ++c) o << (c ? "," : "") << csv_field(row[c]);
    o << "\n";
  }
  return o.str();
}

// ---------------------------------------------------------------------------------------------
// SVG helpers

std::string num(double v) { return fixed_number(std::abs(v) < 5e-3 ? 0.0 : v, 2); }

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// A "nice" step (1, 2, 5 × 10^k) giving about `count` ticks over [0, hi].
double nice_step(double hi, double count) {
  if (!(hi > 0.0)) return 1.0;
  const double raw = hi / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double f : {1.0, 2.0, 5.0}) {
    if (f * mag >= raw) return f * mag;
  }
  return 10.0 * mag;
}

std::string svg_header(double width, double height, const std::string& title) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width)
    << "\" height=\"" << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<title>" << xml_escape(title) << "</title>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return o.str();
}

/// The group's name for people: "strategy = mindist, robots = 3" ("all runs" if nothing varied).
std::string group_title(const GroupStatistics& g, bool with_batch) {
  std::string t;
  for (const auto& [k, v] : g.params) t += (t.empty() ? "" : ", ") + k + " = " + param_text(v);
  if (t.empty()) t = "all runs";
  if (with_batch) t = "batch " + g.batch + ": " + t;
  return t;
}

// ---------------------------------------------------------------------------------------------
// The group plot in the style of Figures 5.3/5.5

std::string group_svg(const GroupStatistics& g, const std::string& title) {
  const double width = 900, legend_h = 48, height = 500 + legend_h;
  const double left = 70, right = 75, top = 48, bottom = 58 + legend_h;
  const double pw = width - left - right, ph = height - top - bottom;
  // Horizontal range: the band, the bound (5.5) and every mean ± σ mark.
  double tmax = g.band.t.empty() ? 0.0 : g.band.t.back();
  if (g.time_optimal) tmax = std::max(tmax, *g.time_optimal);
  for (const SampleSummary& s : g.milestones) {
    if (s.mean) tmax = std::max(tmax, *s.mean + s.stddev.value_or(0.0));
  }
  if (!(tmax > 0.0)) tmax = 1.0;
  const double xstep = nice_step(tmax, 8.0);
  const double xmax = std::ceil(tmax / xstep - 1e-9) * xstep;
  const auto X = [&](double t) { return left + pw * t / xmax; };
  const auto Y = [&](double fraction) { return top + ph * (1.0 - fraction); };  // 0..1 → 0..100 %

  std::ostringstream o;
  o << svg_header(width, height, title);
  o << "<text x=\"" << num(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
    << xml_escape(title) << "</text>\n";
  // Grid and axes.
  for (int p = 0; p <= 100; p += 10) {
    const double y = Y(p / 100.0);
    o << "<line x1=\"" << num(left) << "\" y1=\"" << num(y) << "\" x2=\"" << num(left + pw)
      << "\" y2=\"" << num(y) << "\" stroke=\"#e5e5e5\"/>\n";
    o << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\">" << p
      << "</text>\n";
    o << "<text x=\"" << num(left + pw + 6) << "\" y=\"" << num(y + 4) << "\" fill=\"#d95f02\">" << p
      << "</text>\n";
  }
  for (int k = 0; k * xstep <= xmax + 1e-9 * xstep; ++k) {
    const double x = X(k * xstep);
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(top + ph) << "\" x2=\"" << num(x) << "\" y2=\""
      << num(top + ph + 5) << "\" stroke=\"black\"/>\n";
    o << "<text x=\"" << num(x) << "\" y=\"" << num(top + ph + 19) << "\" text-anchor=\"middle\">"
      << tick_label(k * xstep) << "</text>\n";
  }
  o << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw) << "\" height=\""
    << num(ph) << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(top + ph + 40)
    << "\" text-anchor=\"middle\">t (iterations in discrete time, s in continuous)</text>\n";
  o << "<text transform=\"translate(20," << num(top + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">explored (%)</text>\n";
  o << "<text transform=\"translate(" << num(width - 18) << "," << num(top + ph / 2)
    << ") rotate(90)\" text-anchor=\"middle\" fill=\"#d95f02\">mean unemployment (%)</text>\n";

  const BandSeries& b = g.band;
  const auto polyline = [&](const std::vector<double>& ys, const char* colour, const char* w,
                            const char* dash) {
    if (ys.empty()) return;
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << w << "\"";
    if (*dash) o << " stroke-dasharray=\"" << dash << "\"";
    o << " points=\"";
    for (std::size_t k = 0; k < ys.size(); ++k) o << (k ? " " : "") << num(X(b.t[k])) << "," << num(Y(ys[k]));
    o << "\"/>\n";
  };
  if (!b.t.empty()) {
    // The 25–75 % band: q75 forwards, q25 backwards.
    o << "<polygon fill=\"#9ecae1\" fill-opacity=\"0.7\" stroke=\"none\" points=\"";
    for (std::size_t k = 0; k < b.t.size(); ++k) o << (k ? " " : "") << num(X(b.t[k])) << "," << num(Y(b.q75[k]));
    for (std::size_t k = b.t.size(); k-- > 0;) o << " " << num(X(b.t[k])) << "," << num(Y(b.q25[k]));
    o << "\"/>\n";
    polyline(b.best, "#31a354", "1.2", "5 3");
    polyline(b.worst, "#de2d26", "1.2", "5 3");
    polyline(b.median, "#08519c", "2", "");
    polyline(b.unemployment, "#d95f02", "1.5", "");  // right axis: also 0..100 %
  }
  // The time-optimal bound (5.5) as a vertical line.
  if (g.time_optimal) {
    const double x = X(*g.time_optimal);
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(top) << "\" x2=\"" << num(x) << "\" y2=\""
      << num(top + ph) << "\" stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"8 3 2 3\"/>\n";
    o << "<text transform=\"translate(" << num(x + 14) << "," << num(top + ph - 8)
      << ") rotate(-90)\">optimum (5.5) " << fixed2(*g.time_optimal) << "</text>\n";
  }
  // Mean ± σ of each milestone, —○— at its height.
  for (std::size_t m = 0; m < kMilestoneFractions.size(); ++m) {
    const SampleSummary& s = g.milestones[m];
    if (!s.mean) continue;
    const double y = Y(kMilestoneFractions[m]), xm = X(*s.mean);
    if (s.stddev) {
      const double x0 = X(std::max(0.0, *s.mean - *s.stddev)), x1 = X(*s.mean + *s.stddev);
      o << "<line x1=\"" << num(x0) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x1) << "\" y2=\""
        << num(y) << "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
      for (const double x : {x0, x1}) {
        o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(x) << "\" y2=\""
          << num(y + 4) << "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
      }
    }
    o << "<circle cx=\"" << num(xm) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\"white\" "
      << "stroke=\"black\" stroke-width=\"1.5\"><title>" << percent_name(kMilestoneFractions[m])
      << " %: " << milestone_cell(s, g.runs) << "</title></circle>\n";
  }
  // Legend below the plot (inside, it would hide the band early or the unemployment late).
  struct Item {
    const char* label;
    const char* colour;
    const char* dash;
    bool box;
  };
  const Item items[] = {{"median", "#08519c", "", false},
                        {"25–75 % band", "#9ecae1", "", true},
                        {"best case", "#31a354", "5 3", false},
                        {"worst case", "#de2d26", "5 3", false},
                        {"mean ± σ, 90/95/98/100 %", "black", "", false},
                        {"optimum (5.5)", "black", "8 3 2 3", false},
                        {"mean unemployment (right axis)", "#d95f02", "", false}};
  for (std::size_t k = 0; k < std::size(items); ++k) {
    const Item& it = items[k];
    const double ix = left + (k < 4 ? k * (pw / 4) : (k - 4) * (pw / 3));
    const double iy = height - legend_h + 14 + (k < 4 ? 0 : 20);
    if (it.box) {
      o << "<rect x=\"" << num(ix) << "\" y=\"" << num(iy - 5) << "\" width=\"26\" height=\"10\" fill=\""
        << it.colour << "\"/>\n";
    } else {
      o << "<line x1=\"" << num(ix) << "\" y1=\"" << num(iy) << "\" x2=\"" << num(ix + 26) << "\" y2=\""
        << num(iy) << "\" stroke=\"" << it.colour << "\" stroke-width=\"2\"";
      if (*it.dash) o << " stroke-dasharray=\"" << it.dash << "\"";
      o << "/>\n";
    }
    o << "<text x=\"" << num(ix + 32) << "\" y=\"" << num(iy + 4) << "\">" << xml_escape(it.label)
      << "</text>\n";
  }
  o << "<text x=\"" << num(left + 8) << "\" y=\"" << num(top + 16) << "\">" << g.runs << " runs ("
    << g.band.runs << " in the band)</text>\n";
  o << "</svg>\n";
  return o.str();
}

// ---------------------------------------------------------------------------------------------
// File names

/// A file-name piece: [A-Za-z0-9._-] kept, runs of anything else one '-'.
std::string sanitise(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                      ch == '.' || ch == '_' || ch == '-';
    if (keep) out += ch;
    else if (out.empty() || out.back() != '-') out += '-';
  }
  while (!out.empty() && (out.front() == '-' || out.front() == '.')) out.erase(out.begin());
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string fnv_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string(buf).substr(0, 8);
}

/// "strategy-mindist_robots-3" from the params (a path value by its file stem), "all" if none.
std::string params_stem(const std::vector<std::pair<std::string, std::string>>& params) {
  std::string name;
  for (const auto& [k, v] : params) {
    std::string value = param_text(v);
    if (value.find('/') != std::string::npos || value.ends_with(".json")) value = fs::path(value).stem().string();
    name += (name.empty() ? "" : "_") + sanitise(k) + "-" + sanitise(value);
  }
  if (name.empty()) name = "all";
  if (name.size() > 120) name = name.substr(0, 111) + "-" + fnv_hex(name);
  return name;
}

/// Unique names in the groups' order (a second group of the same stem gets "-2", ...).
class NameBook {
 public:
  std::string take(const std::string& stem) {
    std::string name = stem;
    for (int k = 2; used_.count(name); ++k) name = stem + "-" + std::to_string(k);
    used_[name] = true;
    return name;
  }

 private:
  std::map<std::string, bool> used_;
};

// ---------------------------------------------------------------------------------------------
// Trajectories of one replicate under every strategy of a family (Figures 5.4/5.6)

/// The thesis's column order (Fig. 5.4: MinDist, centroidal, orientation), then the rest.
int strategy_rank(const std::string& strategy) {
  if (strategy == "mindist") return 0;
  if (strategy == "centroidal") return 1;
  if (strategy == "orientation") return 2;
  return 3;
}

struct Column {
  std::string strategy;
  std::size_t group = 0;
  TraceFile trace;
  PolygonMap map;
};

std::string trajectory_svg(const std::vector<Column>& columns, std::size_t replicate,
                           const std::string& title) {
  // Rows at a quarter, half, three quarters of the longest run and its end.
  double tend = 0.0;
  for (const Column& c : columns) tend = std::max(tend, c.trace.trace.final_time);
  const int rows = 4;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Column& c : columns) {
    for (const Vec2& v : c.map.boundary) {
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
      ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    }
  }
  const double panel_w = 300.0;
  const double scale = panel_w / std::max(xmax - xmin, 1e-9);
  const double panel_h = (ymax - ymin) * scale;
  const double gap = 14.0, label_h = 20.0, head = 44.0;
  const double width = columns.size() * (panel_w + gap) + gap;
  const double height = head + rows * (panel_h + label_h + gap);
  static const char* colours[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd",
                                  "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::ostringstream o;
  o << svg_header(width, height, title);
  o << "<text x=\"" << num(width / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">"
    << xml_escape(title) << "</text>\n";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    o << "<text x=\"" << num(gap + c * (panel_w + gap) + panel_w / 2) << "\" y=\"38\" "
      << "text-anchor=\"middle\" font-weight=\"bold\">" << xml_escape(columns[c].strategy) << "</text>\n";
  }
  char letter = 'a';
  for (int row = 0; row < rows; ++row) {
    const double t_row = tend * (row + 1) / rows;
    for (std::size_t c = 0; c < columns.size(); ++c, ++letter) {
      const Column& col = columns[c];
      const double ox = gap + c * (panel_w + gap), oy = head + row * (panel_h + label_h + gap);
      const auto px = [&](double x) { return num(ox + (x - xmin) * scale); };
      const auto py = [&](double y) { return num(oy + (ymax - y) * scale); };
      const auto ring_path = [&](const Ring& r) {
        std::string d;
        for (std::size_t i = 0; i < r.size(); ++i) d += (i ? "L" : "M") + px(r[i].x) + "," + py(r[i].y) + " ";
        return d + "Z ";
      };
      std::string q = ring_path(col.map.boundary);
      for (const Ring& h : col.map.obstacles) q += ring_path(h);
      o << "<path d=\"" << q << "\" fill=\"#f7f7f7\" fill-rule=\"evenodd\" stroke=\"black\" "
        << "stroke-width=\"1.5\"/>\n";
      const std::vector<TraceSample>& samples = col.trace.trace.samples;
      std::size_t last = 0;
      while (last + 1 < samples.size() && samples[last + 1].t <= t_row + 1e-9) ++last;
      const std::size_t robots = samples.empty() ? 0 : samples.front().robots.size();
      for (std::size_t i = 0; i < robots; ++i) {
        const char* colour = colours[i % std::size(colours)];
        std::string points;
        for (std::size_t k = 0; k <= last && k < samples.size(); ++k) {
          if (i >= samples[k].robots.size()) break;
          const Vec2& p = samples[k].robots[i].position;
          points += (k ? " " : "") + px(p.x) + "," + py(p.y);
        }
        o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"" << points
          << "\"/>\n";
        const Vec2& s = samples.front().robots[i].position;
        o << "<rect x=\"" << num(ox + (s.x - xmin) * scale - 3) << "\" y=\"" << num(oy + (ymax - s.y) * scale - 3)
          << "\" width=\"6\" height=\"6\" fill=\"" << colour << "\"/>\n";
        if (i < samples[last].robots.size()) {
          const RobotSample& r = samples[last].robots[i];
          o << "<circle cx=\"" << px(r.position.x) << "\" cy=\"" << py(r.position.y) << "\" r=\""
            << num(col.trace.config.sensing_range * scale) << "\" fill=\"none\" stroke=\"" << colour
            << "\" stroke-dasharray=\"4 3\"/>\n";
          o << "<circle cx=\"" << px(r.position.x) << "\" cy=\"" << py(r.position.y) << "\" r=\"4\" fill=\""
            << (r.mode == RobotMode::kFallback ? "white" : colour) << "\" stroke=\"" << colour
            << "\" stroke-width=\"1.5\"/>\n";
        }
      }
      const double t_shown = samples.empty() ? 0.0 : samples[last].t;
      const bool ended = t_row >= col.trace.trace.final_time - 1e-9;
      o << "<text x=\"" << num(ox + panel_w / 2) << "\" y=\"" << num(oy + panel_h + 15)
        << "\" text-anchor=\"middle\">(" << letter << ") t = " << fixed(t_shown, 1)
        << (ended ? std::string(", ") + to_string(col.trace.trace.status) : std::string())
        << "</text>\n";
    }
  }
  o << "<text x=\"" << num(gap) << "\" y=\"" << num(height - 4) << "\" font-size=\"10\">replicate "
    << replicate << ": the same starts under every strategy; squares: starts, dashed: sensing range r, "
    << "hollow: fallback</text>\n";
  o << "</svg>\n";
  return o.str();
}

void warn(const std::string& what) { std::cerr << "discoverage: warning: " << what << "\n"; }

/// Loads the trace of `run` (path relative to the results file) and its map: config.map under
/// --map-dir if given and there, else as written (relative to the working directory, as for
/// `run`), else relative to the results file's folder. Empty, with a warning, if anything is missing.
std::optional<Column> load_column(const BatchRunResult& run, const fs::path& results_dir,
                                  const StatsOptions& opt, const std::string& strategy) {
  const fs::path trace_path = results_dir / run.trace;
  try {
    Column c;
    c.strategy = strategy;
    c.trace = read_trace_file(trace_path.string());
    const fs::path written = c.trace.config.map;
    std::vector<fs::path> candidates;
    if (!written.is_absolute() && !opt.map_dir.empty()) candidates.push_back(fs::path(opt.map_dir) / written);
    candidates.push_back(written);
    if (!written.is_absolute()) candidates.push_back(results_dir / written);
    std::error_code ec;
    const auto found = std::find_if(candidates.begin(), candidates.end(),
                                    [&](const fs::path& p) { return fs::is_regular_file(p, ec); });
    if (found == candidates.end()) {
      warn(trace_path.string() + ": config.map: " + written.string() +
           " not found (a relative path is looked up under --map-dir, the working directory and "
           "the results file's folder; give --map-dir); trajectory picture skipped");
      return std::nullopt;
    }
    c.map = load_trace_map(c.trace, trace_path.string(), found->string());
    if (c.trace.trace.samples.empty() || c.trace.trace.samples.front().robots.empty()) {
      warn(trace_path.string() + ": no samples with robots; trajectory picture skipped");
      return std::nullopt;
    }
    return c;
  } catch (const InputError& e) {
    warn(std::string(e.what()) + "; trajectory picture skipped");
    return std::nullopt;
  }
}

/// Families: the groups of one batch whose params differ only in `strategy`. For each with
/// traces of one replicate under all its strategies, writes the side-by-side picture and
/// records its name in `files`.
void write_trajectories(const std::vector<GroupStatistics>& groups, const std::vector<BatchRunResult>& runs,
                        const fs::path& results_dir, const fs::path& dir, const StatsOptions& opt,
                        bool with_batch, NameBook& names, std::vector<GroupFiles>& files) {
  std::vector<std::vector<std::size_t>> families;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> keys;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    if (!param_value(groups[gi], "strategy")) continue;
    std::vector<std::pair<std::string, std::string>> rest;
    for (const auto& kv : groups[gi].params) {
      if (kv.first != "strategy") rest.push_back(kv);
    }
    const auto key = std::make_pair(groups[gi].batch, rest);
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      families.push_back({gi});
    } else {
      families[static_cast<std::size_t>(it - keys.begin())].push_back(gi);
    }
  }
  for (std::size_t f = 0; f < families.size(); ++f) {
    std::vector<std::size_t> members = families[f];
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return strategy_rank(*param_value(groups[a], "strategy")) < strategy_rank(*param_value(groups[b], "strategy"));
    });
    // The replicates traced (file present) in every group of the family.
    bool any_trace = false;
    std::optional<std::size_t> chosen;
    std::map<std::size_t, std::size_t> traced;  // replicate → groups with its trace
    for (const std::size_t gi : members) {
      std::map<std::size_t, bool> here;
      for (const std::size_t i : groups[gi].members) {
        if (runs[i].trace.empty()) continue;
        any_trace = true;
        std::error_code ec;
        if (fs::exists(results_dir / runs[i].trace, ec)) here[runs[i].replicate] = true;
      }
      for (const auto& [r, yes] : here) ++traced[r];
    }
    for (const auto& [r, count] : traced) {
      if (count != members.size()) continue;
      if (opt.replicate && r != *opt.replicate) continue;
      chosen = r;
      break;
    }
    const std::string family_name = params_stem(keys[f].second);
    if (!chosen) {
      if (any_trace) {
        warn("no replicate" + (opt.replicate ? " " + std::to_string(*opt.replicate) : std::string()) +
             " has a trace file under every strategy of " + family_name + "; trajectory picture skipped");
      }
      continue;
    }
    std::vector<Column> columns;
    for (const std::size_t gi : members) {
      const auto run = std::find_if(groups[gi].members.begin(), groups[gi].members.end(), [&](std::size_t i) {
        return runs[i].replicate == *chosen && !runs[i].trace.empty();
      });
      if (run == groups[gi].members.end()) break;
      std::optional<Column> c = load_column(runs[*run], results_dir, opt, *param_value(groups[gi], "strategy"));
      if (!c) break;  // warned: no picture for this family
      c->group = gi;
      columns.push_back(std::move(*c));
    }
    if (columns.size() != members.size()) continue;
    std::string title = "Trajectories, replicate " + std::to_string(*chosen);
    if (!keys[f].second.empty()) {
      std::string rest;
      for (const auto& [k, v] : keys[f].second) rest += (rest.empty() ? "" : ", ") + k + " = " + param_text(v);
      title += ": " + rest;
    }
    if (with_batch) title = "batch " + keys[f].first + ": " + title;
    const std::string stem = (with_batch ? keys[f].first + "_" : std::string()) + "trajectories_" +
                             family_name + "_replicate-" + std::to_string(*chosen);
    const std::string name = names.take(stem) + ".svg";
    write_file_atomically(dir / name, trajectory_svg(columns, *chosen, title));
    for (const std::size_t gi : members) files[gi].trajectories = name;
  }
}

// ---------------------------------------------------------------------------------------------

void run_stats(const StatsOptions& opt) {
  const ResultsFile results = read_results(opt.results);
  const std::vector<GroupStatistics> groups = compute(opt.results, results);
  const bool with_batch = !groups.empty() && several_batches(groups);

  std::vector<GroupFiles> files(groups.size());
  if (!opt.svg_dir.empty()) {
    const fs::path dir = opt.svg_dir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir, ec)) throw InputError(opt.svg_dir, "--svg-dir", "cannot create the directory");
    NameBook names;
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      const std::string stem = (with_batch ? groups[gi].batch + "_" : std::string()) + params_stem(groups[gi].params);
      files[gi].svg = names.take(stem) + ".svg";
      write_file_atomically(dir / files[gi].svg, group_svg(groups[gi], group_title(groups[gi], with_batch)));
    }
    const fs::path results_dir = fs::path(opt.results).has_parent_path() ? fs::path(opt.results).parent_path()
                                                                          : fs::path(".");
    write_trajectories(groups, results.runs, results_dir, dir, opt, with_batch, names, files);
  }

  if (opt.json) {
    Json j = Json::array();
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      j.push_back(group_json(groups[gi], opt.svg_dir.empty() ? nullptr : &files[gi]));
    }
    std::cout << json_text(j, 1) << "\n";
  } else if (opt.csv) {
    std::cout << csv_table(groups);
  } else {
    std::cout << markdown_table(groups);
  }
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto opt = std::make_shared<StatsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stats", "Statistics of a batch's results (section 5.4): milestones, band, unemployment");
  cmd->add_option("results", opt->results, "Results file of `discoverage batch` (JSON lines)")->required();
  CLI::Option* json = cmd->add_flag("--json", opt->json, "JSON on stdout: one entry per group (docs/stats.schema.json)");
  CLI::Option* csv = cmd->add_flag("--csv", opt->csv, "CSV on stdout instead of the markdown table");
  json->excludes(csv);
  cmd->add_option("--svg-dir", opt->svg_dir,
                  "Write one plot per group (Fig. 5.3/5.5) and the trajectory pictures (Fig. 5.4/5.6) here");
  cmd->add_option("--map-dir", opt->map_dir,
                  "Folder to look up the traces' relative map paths in first (then the working "
                  "directory, then the results file's folder)");
  CLI::Option* replicate = cmd->add_option(
      "--replicate", opt->replicate_flag,
      "Replicate for the trajectory pictures (default: the first traced under every strategy)");
  cmd->callback([opt, replicate] {
    if (replicate->count() > 0) opt->replicate = opt->replicate_flag;
    run_stats(*opt);
  });
}

}  // namespace dcv::cli
