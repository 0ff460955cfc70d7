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
  if (width <= 0 || height <= 0 || width > 100000 || height > 100000) {
    throw InputError(label, "PGM header", "image size must be between 1 and 100000 pixels per side");
  }
  if (maxval <= 0 || maxval > 65535) throw InputError(label, "PGM header", "maxval must be in 1..65535");
  OccupancyGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.resolution = resolution;
  grid.origin = origin;
  grid.label = label;
  grid.cells.resize(static_cast<std::size_t>(width * height));
  if (binary) ++pos;  // exactly one whitespace byte after maxval
  const int sample_bytes = maxval < 256 ? 1 : 2;
  for (long row = 0; row < height; ++row) {
    for (long col = 0; col < width; ++col) {
      const std::string where =
          "pixel (row " + std::to_string(row) + ", column " + std::to_string(col) + ")";
      long v = 0;
      if (binary) {
        if (pos + sample_bytes > bytes.size()) {
          throw InputError(label, where, "image data ends early (expected " +
                                             std::to_string(width * height) + " pixels)");
        }
        v = static_cast<unsigned char>(bytes[pos]);
        if (sample_bytes == 2) v = v * 256 + static_cast<unsigned char>(bytes[pos + 1]);
        pos += sample_bytes;
      } else {
        skip_space_and_comments();
        if (pos >= bytes.size()) {
          throw InputError(label, where, "image data ends early (expected " +
                                             std::to_string(width * height) + " pixels)");
        }
        const auto res = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), v);
        if (res.ec != std::errc()) throw InputError(label, where, "expected a pixel value");
        pos = static_cast<std::size_t>(res.ptr - bytes.data());
      }
      if (v > maxval) throw InputError(label, where, "pixel value exceeds maxval");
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

OccupancyGrid read_ros_map(const std::filesystem::path& yaml_file) {
  const std::string label = yaml_file.string();
  const auto entries = parse_yaml_subset(read_file(yaml_file), label);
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
  for (const auto& [key, entry] : entries) {
    static const char* known[] = {"image", "resolution", "origin", "occupied_thresh",
                                  "free_thresh", "negate", "mode"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) ==
        std::end(known)) {
      throw InputError(label, line_at(entry.line),
                       key + ": unknown key (known: image, resolution, origin, occupied_thresh, "
                             "free_thresh, negate, mode)");
    }
  }
  const YamlEntry* image = get("image");
  if (!image || image->value.empty()) throw InputError(label, "image", "required key missing");
  const YamlEntry* res = get("resolution");
  if (!res) throw InputError(label, "resolution", "required key missing");
  const double resolution = number("resolution", 0.0);
  check_resolution(resolution, label, line_at(res->line));
  Vec2 origin{};
  if (const YamlEntry* o = get("origin")) {
    const std::string v = o->value;
    if (v.size() < 2 || v.front() != '[' || v.back() != ']') {
      throw InputError(label, line_at(o->line), "origin: expected [x, y, yaw]");
    }
    std::vector<double> xs;
    std::istringstream parts(v.substr(1, v.size() - 2));
    std::string part;
    while (std::getline(parts, part, ',')) {
      double d = 0;
      if (!parse_double(part, &d)) {
        throw InputError(label, line_at(o->line), "origin: expected [x, y, yaw] of numbers");
      }
      xs.push_back(d);
    }
    if (xs.size() != 3) throw InputError(label, line_at(o->line), "origin: expected [x, y, yaw]");
    if (xs[2] != 0.0) {
      throw InputError(label, line_at(o->line),
                       "origin: a rotated map (yaw != 0) is not supported; rotate the image instead");
    }
    origin = {xs[0], xs[1]};
  }
  const double occupied = number("occupied_thresh", 0.65);
  const double free = number("free_thresh", 0.196);
  if (!(free >= 0.0 && free <= occupied && occupied <= 1.0)) {
    throw InputError(label, "free_thresh",
                     "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  bool negate = false;
  if (const YamlEntry* n = get("negate")) {
    if (n->value == "0" || n->value == "false") {
      negate = false;
    } else if (n->value == "1" || n->value == "true") {
      negate = true;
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
  std::filesystem::path image_path = image->value;
  if (image_path.is_relative()) image_path = yaml_file.parent_path() / image_path;
  OccupancyGrid grid = parse_pgm(read_file(image_path), image_path.string(), resolution, origin,
                                 occupied, free, negate);
  grid.label = label;
  return grid;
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
