// Readers for occupancy grids: ROS map_server YAML + PGM, plain ASCII grids.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "grid_checks.h"

namespace dcv {
namespace {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string line_at(int line) { return "line " + std::to_string(line); }

bool parse_double(const std::string& text, double* out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* b = t.data();
  if (*b == '+') ++b;
  const auto res = std::from_chars(b, t.data() + t.size(), *out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size() && std::isfinite(*out);
}

std::string detail_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void check_resolution(double resolution, const std::string& label, const std::string& where) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError(label, where, "resolution must be a positive number of metres per cell");
  }
}

/// One `key: value` line of the YAML subset (comments after '#', optional quotes).
struct YamlEntry {
  std::string value;
  int line = 0;
};

std::map<std::string, YamlEntry> parse_yaml_subset(const std::string& text, const std::string& label) {
  std::map<std::string, YamlEntry> entries;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    std::string s;
    char quote = 0;
    for (char c : raw) {  // strip a comment that is not inside quotes
      if (quote == 0 && c == '#') break;
      if (c == '"' || c == '\'') quote = (quote == 0) ? c : (quote == c ? 0 : quote);
      s += c;
    }
    s = trim(s);
    if (s.empty() || s == "---") continue;
    const auto colon = s.find(':');
    if (colon == std::string::npos) {
      throw InputError(label, line_at(line), "expected `key: value`, got \"" + s + "\"");
    }
    const std::string key = trim(s.substr(0, colon));
    std::string value = trim(s.substr(colon + 1));
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front()) {
      value = value.substr(1, value.size() - 2);
    }
    if (entries.count(key)) throw InputError(label, line_at(line), key + ": key given twice");
    entries[key] = {value, line};
  }
  return entries;
}

}  // namespace

void check_grid_size(long width, long height, double resolution, Vec2 origin,
                     const std::string& label, const std::string& where) {
  if (width <= 0 || height <= 0 || width > kMaxGridSide || height > kMaxGridSide ||
      static_cast<std::int64_t>(width) * height > kMaxGridCells) {
    throw InputError(label, where,
                     "grid of " + std::to_string(width) + " x " + std::to_string(height) +
                         " cells: a grid must have 1 to " + std::to_string(kMaxGridSide) +
                         " cells per side and at most " + std::to_string(kMaxGridCells) +
                         " cells");
  }
  check_resolution(resolution, label, where);
  const double x1 = origin.x + static_cast<double>(width) * resolution;
  const double y1 = origin.y + static_cast<double>(height) * resolution;
  for (const double c : {origin.x, origin.y, x1, y1}) {
    if (!(std::abs(c) <= kMaxCoordinate)) {
      throw InputError(label, where,
                       std::to_string(width) + " x " + std::to_string(height) + " cells of " +
                           detail_number(resolution) + " m from (" + detail_number(origin.x) +
                           ", " + detail_number(origin.y) +
                           ") reach beyond the supported coordinate range |x|, |y| <= 1e6 m");
    }
  }
}

OccupancyGrid parse_pgm(const std::string& bytes, const std::string& label, double resolution,
                        Vec2 origin, double occupied_thresh, double free_thresh, bool negate) {
  check_resolution(resolution, label, "resolution");
  std::size_t pos = 0;
  auto skip_space_and_comments = [&] {
    while (pos < bytes.size()) {
      if (bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(bytes[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
  };
  auto read_int = [&](const char* what) {
    skip_space_and_comments();
    long value = 0;
    const auto res = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), value);
    if (res.ec != std::errc() || value < 0) {
      throw InputError(label, "PGM header", std::string("expected ") + what + " (a non-negative integer)");
    }
    pos = static_cast<std::size_t>(res.ptr - bytes.data());
    return value;
  };
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(label, "PGM header", "not a PGM image (expected magic P5 or P2)");
  }
  const bool binary = bytes[1] == '5';
  pos = 2;
  const long width = read_int("width"), height = read_int("height"), maxval = read_int("maxval");
  check_grid_size(width, height, resolution, origin, label, "PGM header");
  if (maxval <= 0 || maxval > 65535) throw InputError(label, "PGM header", "maxval must be in 1..65535");
  // Refuse an image whose data cannot hold width × height pixels before allocating them.
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t sample_size = maxval < 256 ? 1 : 2;
  const std::size_t data_start = binary ? pos + 1 : pos;
  const std::size_t available = bytes.size() > data_start ? bytes.size() - data_start : 0;
  if (binary && available < pixels * sample_size) {
    const std::size_t n = available / sample_size;  // the first missing pixel
    throw InputError(label,
                     "pixel (row " + std::to_string(n / static_cast<std::size_t>(width)) +
                         ", column " + std::to_string(n % static_cast<std::size_t>(width)) + ")",
                     "image data ends early (expected " + std::to_string(pixels) + " pixels)");
  }
  if (!binary && available + 1 < 2 * pixels) {  // a digit per pixel, a separator between
    throw InputError(label, "PGM header",
                     "image data ends early (" + std::to_string(available) +
                         " bytes cannot hold " + std::to_string(pixels) + " pixels)");
  }
  OccupancyGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.resolution = resolution;
  grid.origin = origin;
  grid.label = label;
  grid.cells.resize(static_cast<std::size_t>(width * height));
  if (binary) ++pos;  // exactly one whitespace byte after maxval
  for (long row = 0; row < height; ++row) {
    for (long col = 0; col < width; ++col) {
      const auto where = [&] {
        return "pixel (row " + std::to_string(row) + ", column " + std::to_string(col) + ")";
      };
      long v = 0;
      if (binary) {
        if (pos + sample_size > bytes.size()) {
          throw InputError(label, where(), "image data ends early (expected " +
                                             std::to_string(width * height) + " pixels)");
        }
        v = static_cast<unsigned char>(bytes[pos]);
        if (sample_size == 2) v = v * 256 + static_cast<unsigned char>(bytes[pos + 1]);
        pos += sample_size;
      } else {
        skip_space_and_comments();
        if (pos >= bytes.size()) {
          throw InputError(label, where(), "image data ends early (expected " +
                                             std::to_string(width * height) + " pixels)");
        }
        const auto res = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), v);
        if (res.ec != std::errc() || v < 0) {
          throw InputError(label, where(), "expected a pixel value (a non-negative integer)");
        }
        pos = static_cast<std::size_t>(res.ptr - bytes.data());
      }
      if (v > maxval) throw InputError(label, where(), "pixel value exceeds maxval");
      // map_server: p = (255 − v)/255 (occupancy probability), or v/255 when negated.
      const double p = negate ? static_cast<double>(v) / static_cast<double>(maxval)
                              : static_cast<double>(maxval - v) / static_cast<double>(maxval);
      const GridCell cell = p > occupied_thresh ? GridCell::kOccupied
                            : p < free_thresh   ? GridCell::kFree
                                                : GridCell::kUnknown;
      const long j = height - 1 - row;  // first image row = top of the map
      grid.cells[static_cast<std::size_t>(j * width + col)] = cell;
    }
  }
  return grid;
}

RosMapYaml parse_ros_yaml(const std::string& text, const std::string& label,
                          std::vector<std::string>* notes) {
  const auto entries = parse_yaml_subset(text, label);
  auto get = [&](const std::string& key) -> const YamlEntry* {
    const auto it = entries.find(key);
    return it == entries.end() ? nullptr : &it->second;
  };
  auto number = [&](const std::string& key, double fallback) {
    const YamlEntry* e = get(key);
    if (!e) return fallback;
    double v = 0;
    if (!parse_double(e->value, &v)) {
      throw InputError(label, line_at(e->line), key + ": expected a number, got \"" + e->value + "\"");
    }
    return v;
  };
  if (notes) {
    // Sorted by line, as they appear in the file.
    std::vector<std::pair<int, std::string>> unknown;
    for (const auto& entry : entries) {
      static const char* known[] = {"image", "resolution", "origin", "occupied_thresh",
                                    "free_thresh", "negate", "mode"};
      const std::string& key = entry.first;  // (clang 14 cannot capture a structured binding)
      if (std::find_if(std::begin(known), std::end(known),
                       [&](const char* k) { return key == k; }) == std::end(known)) {
        unknown.emplace_back(entry.second.line, key);
      }
    }
    std::sort(unknown.begin(), unknown.end());
    for (const auto& [line, key] : unknown) {
      notes->push_back(line_at(line) + ": " + key + ": unknown key ignored");
    }
  }
  RosMapYaml y;
  const YamlEntry* image = get("image");
  if (!image || image->value.empty()) throw InputError(label, "image", "required key missing");
  y.image = image->value;
  const YamlEntry* res = get("resolution");
  if (!res) throw InputError(label, "resolution", "required key missing");
  y.resolution = number("resolution", 0.0);
  check_resolution(y.resolution, label, line_at(res->line));
  if (const YamlEntry* o = get("origin")) {
    const std::string where = line_at(o->line);
    const std::string v = o->value;
    if (v.size() < 2 || v.front() != '[' || v.back() != ']') {
      throw InputError(label, where, "origin: expected [x, y, yaw]");
    }
    std::vector<double> xs;
    std::istringstream parts(v.substr(1, v.size() - 2));
    std::string part;
    while (std::getline(parts, part, ',')) {
      double d = 0;
      if (!parse_double(part, &d)) {
        throw InputError(label, where, "origin: expected [x, y, yaw] of numbers");
      }
      xs.push_back(d);
    }
    if (xs.size() != 3) throw InputError(label, where, "origin: expected [x, y, yaw]");
    if (xs[2] != 0.0) {
      throw InputError(label, where,
                       "origin: a rotated map (yaw != 0) is not supported; rotate the image instead");
    }
    y.origin = {xs[0], xs[1]};
    if (!(std::abs(y.origin.x) <= kMaxCoordinate && std::abs(y.origin.y) <= kMaxCoordinate)) {
      throw InputError(label, where, "origin: lies outside the supported coordinate range "
                                     "|x|, |y| <= 1e6 m");
    }
  }
  y.occupied_thresh = number("occupied_thresh", 0.65);
  y.free_thresh = number("free_thresh", 0.196);
  if (!(y.free_thresh >= 0.0 && y.free_thresh <= y.occupied_thresh && y.occupied_thresh <= 1.0)) {
    throw InputError(label, "free_thresh",
                     "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  if (const YamlEntry* n = get("negate")) {
    if (n->value == "0" || n->value == "false") {
      y.negate = false;
    } else if (n->value == "1" || n->value == "true") {
      y.negate = true;
    } else {
      throw InputError(label, line_at(n->line), "negate: expected 0 or 1");
    }
  }
  if (const YamlEntry* m = get("mode")) {
    if (m->value != "trinary" && m->value != "scale") {
      throw InputError(label, line_at(m->line),
                       "mode: only trinary and scale are supported (free cells are p < free_thresh)");
    }
  }
  return y;
}

OccupancyGrid parse_ros_map(const std::string& yaml_text, const std::string& label,
                            const RosImageReader& read_image, std::vector<std::string>* notes) {
  const RosMapYaml y = parse_ros_yaml(yaml_text, label, notes);
  const RosImage image = read_image(y.image);
  OccupancyGrid grid = parse_pgm(image.bytes, image.label, y.resolution, y.origin,
                                 y.occupied_thresh, y.free_thresh, y.negate);
  grid.label = label;
  return grid;
}

OccupancyGrid read_ros_map(const std::filesystem::path& yaml_file, std::vector<std::string>* notes) {
  return parse_ros_map(read_file(yaml_file), yaml_file.string(),
                       [&](const std::string& image) {
                         std::filesystem::path path = image;
                         if (path.is_relative()) path = yaml_file.parent_path() / path;
                         return RosImage{path.string(), read_file(path)};
                       },
                       notes);
}

OccupancyGrid parse_ascii_grid(const std::string& text, const std::string& label, double resolution) {
  check_resolution(resolution, label, "resolution");
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  int number = 0, width = -1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
    if (line.empty()) {
      rows.push_back(line);  // checked below: only trailing empty lines are allowed
      continue;
    }
    for (std::size_t c = 0; c < line.size(); ++c) {
      if (line[c] != '#' && line[c] != '.') {
        throw InputError(label, line_at(number) + ", column " + std::to_string(c + 1),
                         std::string("unexpected character '") + line[c] +
                             "' (use '#' for an obstacle cell, '.' for a free cell)");
      }
    }
    rows.push_back(line);
  }
  while (!rows.empty() && rows.back().empty()) rows.pop_back();
  if (rows.empty()) throw InputError(label, "", "empty grid");
  check_grid_size(static_cast<long>(rows[0].size()), static_cast<long>(rows.size()), resolution,
                  {}, label, "");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int w = static_cast<int>(rows[r].size());
    if (width < 0) width = w;
    if (w != width) {
      throw InputError(label, line_at(static_cast<int>(r) + 1),
                       "row has " + std::to_string(w) + " cells, expected " + std::to_string(width) +
                           " like the first row");
    }
  }
  OccupancyGrid grid;
  grid.width = width;
  grid.height = static_cast<int>(rows.size());
  grid.resolution = resolution;
  grid.label = label;
  grid.cells.resize(static_cast<std::size_t>(grid.width) * grid.height);
  for (int r = 0; r < grid.height; ++r) {
    const int j = grid.height - 1 - r;  // first line = top row
    for (int i = 0; i < width; ++i) {
      grid.cells[static_cast<std::size_t>(j) * width + i] =
          rows[r][i] == '.' ? GridCell::kFree : GridCell::kOccupied;
    }
  }
  return grid;
}

OccupancyGrid read_ascii_grid(const std::filesystem::path& file, double resolution) {
  return parse_ascii_grid(read_file(file), file.string(), resolution);
}

}  // namespace dcv
