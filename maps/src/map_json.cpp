// The map file format (docs/map-format.md): JSON parsing with precise paths, serialisation
// with a stable key order and shortest round-trip doubles, atomic writes.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

using Json = nlohmann::json;

std::string describe(const Json& j) {
  std::string text = j.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(j.type_name()) + " " + text;
}

Vec2 parse_vertex(const Json& j, const std::string& path, const std::string& label) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw InputError(label, path, "expected a vertex [x, y] of two numbers, got " + describe(j));
  }
  const Vec2 v{j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
    throw InputError(label, path, "coordinate is not a finite number");
  }
  return v;
}

std::vector<Vec2> parse_vertices(const Json& j, const std::string& path, const std::string& label,
                                 const char* what) {
  if (!j.is_array()) {
    throw InputError(label, path, std::string("expected ") + what + ", got " + describe(j));
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    out.push_back(parse_vertex(j[i], path + "[" + std::to_string(i) + "]", label));
  }
  return out;
}

std::string parse_text(const Json& doc, const char* key, const std::string& label) {
  if (!doc.contains(key)) return {};
  const Json& j = doc.at(key);
  if (!j.is_string()) throw InputError(label, key, "expected a string, got " + describe(j));
  return j.get<std::string>();
}

std::string number(double v) { return Json(v).dump(); }

/// A JSON string literal; bytes that are not UTF-8 (a file name's stem used as the map's
/// name, say) become U+FFFD instead of making dump() throw.
std::string text_literal(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string ring_text(const Ring& ring, const std::string& indent) {
  std::string s = "[";
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (i > 0 && i % 6 == 0) {
      s.append(",\n").append(indent).append(" ");
    } else if (i > 0) {
      s.append(", ");
    }
    s.append("[").append(number(ring[i].x)).append(", ").append(number(ring[i].y)).append("]");
  }
  return s.append("]");
}

constexpr const char* kKeys[] = {"name", "description", "source", "boundary", "obstacles", "start"};

}  // namespace

PolygonMap parse_map(const std::string& json_text, const std::string& label,
                     std::vector<std::string>* notes) {
  const Json doc = parse_json_input(json_text, label, "coordinate is not a finite number");
  if (!doc.is_object()) {
    throw InputError(label, "", "expected a JSON object at the top level, got " + describe(doc));
  }
  for (const auto& [key, value] : doc.items()) {
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      throw InputError(label, key,
                       "unknown key (allowed: name, description, source, boundary, obstacles, start)");
    }
  }
  PolygonMap raw;
  raw.name = parse_text(doc, "name", label);
  if (raw.name.empty()) raw.name = std::filesystem::path(label).stem().string();
  raw.description = parse_text(doc, "description", label);
  raw.source = parse_text(doc, "source", label);
  if (!doc.contains("boundary")) throw InputError(label, "boundary", "required field missing");
  raw.boundary = parse_vertices(doc.at("boundary"), "boundary", label, "an array of vertices");
  if (!doc.contains("obstacles")) {
    throw InputError(label, "obstacles", "required field missing (use [] for a map without obstacles)");
  }
  const Json& obstacles = doc.at("obstacles");
  if (!obstacles.is_array()) {
    throw InputError(label, "obstacles", "expected an array of rings, got " + describe(obstacles));
  }
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    raw.obstacles.push_back(parse_vertices(obstacles[k], "obstacles[" + std::to_string(k) + "]",
                                           label, "a ring (an array of vertices)"));
  }
  if (doc.contains("start")) {
    raw.start = parse_vertices(doc.at("start"), "start", label, "an array of points");
  }
  return normalise_map(raw, label, notes);
}

PolygonMap load_map(const std::filesystem::path& file, std::vector<std::string>* notes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_map(text.str(), file.string(), notes);
}

std::string map_to_json(const PolygonMap& map) {
  std::string s = "{\n  \"name\": " + text_literal(map.name);
  if (!map.description.empty()) s += ",\n  \"description\": " + text_literal(map.description);
  if (!map.source.empty()) s += ",\n  \"source\": " + text_literal(map.source);
  s += ",\n  \"boundary\": " + ring_text(map.boundary, "  ");
  s += ",\n  \"obstacles\": [";
  for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
    s += (k ? ",\n    " : "\n    ") + ring_text(map.obstacles[k], "    ");
  }
  s += map.obstacles.empty() ? "]" : "\n  ]";
  if (!map.start.empty()) s += ",\n  \"start\": " + ring_text(map.start, "  ");
  return s + "\n}\n";
}

void save_map(const PolygonMap& map, const std::filesystem::path& file) {
  const std::string text = map_to_json(map);
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  std::random_device rd;
  const std::filesystem::path tmp =
      dir / ("." + file.filename().string() + ".tmp" + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(file.string(), "", std::string("cannot write: ") + std::strerror(errno));
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw InputError(file.string(), "", "cannot write: write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(file.string(), "", "cannot write: " + ec.message());
  }
}

}  // namespace dcv
