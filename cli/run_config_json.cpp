// RunConfig ⇄ JSON: two visitors of the field list (integrators/run_config_fields.h).
#include "run_config_json.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_limits.h"

namespace dcv::cli {
namespace {

/// "solver.max_step" → ("solver", "max_step"); "sigma" → ("", "sigma").
std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

/// An integer in [−max, max] (the JSON number may be of any size).
long read_integer(const nlohmann::json& v, const std::string& where, const std::string& path,
                  long max) {
  if (!v.is_number_integer()) throw InputError(where, path, "must be an integer");
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(max)
                        : v.get<std::int64_t>() >= -max && v.get<std::int64_t>() <= max;
  if (!fits) {
    throw InputError(where, path, "must be an integer of magnitude at most " + std::to_string(max) +
                                      ", got " + v.dump());
  }
  return static_cast<long>(v.get<std::int64_t>());
}

Vec2 read_point(const nlohmann::json& v, const std::string& where, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    throw InputError(where, path, "must be a point [x, y] of two numbers");
  }
  const Vec2 p{v[0].get<double>(), v[1].get<double>()};
  if (!(std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate)) {
    throw InputError(where, path, "lies outside the supported coordinate range |x|, |y| <= 1e6 m");
  }
  return p;
}

/// JSON → RunConfig: reads each field present, type- and limit-checked, and remembers the
/// keys used so that the leftovers can be reported as unknown.
class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) throw InputError(where_, "(top level)", "must be a JSON object");
  }

  void text(const FieldSpec& f, std::string& out) {
    if (const auto* v = find(f)) {
      if (!v->is_string()) throw InputError(where_, f.key, "must be a string");
      out = v->get<std::string>();
    }
  }
  template <class E>
  void choice(const FieldSpec& f, E& out, NameTable<E> names) {
    std::string name;
    if (!find(f)) return;
    text(f, name);
    const std::optional<E> parsed = value_named(names, name);
    if (!parsed) {
      throw InputError(where_, f.key,
                       "unknown value \"" + name + "\"; allowed: " + names_list(names));
    }
    out = *parsed;
  }
  void number(const FieldSpec& f, double& out) {
    if (const auto* v = find(f)) {
      if (!v->is_number()) throw InputError(where_, f.key, "must be a number");
      out = v->get<double>();
      check_upper_limit(f, out, where_);
    }
  }
  void integer(const FieldSpec& f, int& out) {
    if (const auto* v = find(f)) {
      out = static_cast<int>(read_integer(*v, where_, f.key, static_cast<long>(f.max)));
    }
  }
  void robot_count(const FieldSpec& f, std::optional<int>& out) {
    if (const auto* v = find(f); v && !v->is_null()) {
      out = static_cast<int>(read_integer(*v, where_, f.key, static_cast<long>(f.max)));
    }
  }
  void points(const FieldSpec& f, std::vector<Vec2>& out) {
    if (const auto* v = find(f)) {
      if (!v->is_array()) throw InputError(where_, f.key, "must be an array of points [x, y]");
      out.clear();
      for (std::size_t i = 0; i < v->size(); ++i) {
        out.push_back(read_point((*v)[i], where_, std::string(f.key) + "[" + std::to_string(i) + "]"));
      }
    }
  }
  void failures(const FieldSpec& f, std::vector<RobotFailure>& out) {
    const auto* v = find(f);
    if (!v) return;
    const auto fault = "must be an array of {\"robot\": index, \"t\": time}";
    if (!v->is_array()) throw InputError(where_, f.key, fault);
    out.clear();
    for (std::size_t k = 0; k < v->size(); ++k) {
      const std::string at = std::string(f.key) + "[" + std::to_string(k) + "]";
      const nlohmann::json& e = (*v)[k];
      if (!e.is_object()) throw InputError(where_, at, fault);
      for (const auto& [key, unused] : e.items()) {
        if (key != "robot" && key != "t") throw InputError(where_, at + "." + key, "unknown key");
      }
      if (!e.contains("robot")) throw InputError(where_, at + ".robot", "is required");
      if (!e.contains("t")) throw InputError(where_, at + ".t", "is required");
      RobotFailure failure;
      failure.robot = static_cast<int>(read_integer(e["robot"], where_, at + ".robot", 1000000));
      if (!e["t"].is_number()) throw InputError(where_, at + ".t", "must be a number");
      failure.t = e["t"].get<double>();
      check_upper_limit({(at + ".t").c_str(), "", f.max}, failure.t, where_);
      out.push_back(failure);
    }
  }
  void boolean(const FieldSpec& f, bool& out) {
    if (const auto* v = find(f)) {
      if (!v->is_boolean()) throw InputError(where_, f.key, "must be true or false");
      out = v->get<bool>();
    }
  }
  void seed(const FieldSpec& f, std::uint64_t& out) {
    if (const auto* v = find(f)) {
      if (!v->is_number_unsigned()) throw InputError(where_, f.key, "must be a non-negative integer");
      out = v->get<std::uint64_t>();
    }
  }

  /// Every key of the object (and of its nested groups) not a field is an error.
  void reject_unknown() const {
    for (const auto& [key, value] : j_.items()) {
      if (const auto group = groups_.find(key); group != groups_.end()) {
        for (const auto& [inner, unused] : value.items()) {
          if (!group->second.count(inner)) throw InputError(where_, key + "." + inner, "unknown key");
        }
      } else if (!top_.count(key)) {
        throw InputError(where_, key, "unknown key");
      }
    }
  }

 private:
  /// The JSON value of the field, or null if absent; a group that is not an object is an error.
  const nlohmann::json* find(const FieldSpec& f) {
    const auto [group, key] = split_key(f.key);
    if (group.empty()) {
      top_.insert(key);
      const auto it = j_.find(key);
      return it == j_.end() ? nullptr : &*it;
    }
    groups_[group].insert(key);
    const auto g = j_.find(group);
    if (g == j_.end()) return nullptr;
    if (!g->is_object()) throw InputError(where_, group, "must be a JSON object");
    const auto it = g->find(key);
    return it == g->end() ? nullptr : &*it;
  }

  const nlohmann::json& j_;
  std::string where_;
  std::set<std::string> top_;                            ///< keys of the top level
  std::map<std::string, std::set<std::string>> groups_;  ///< nested object → its keys
};

/// RunConfig → JSON, every field in the order of the list.
class JsonWriter {
 public:
  void text(const FieldSpec& f, const std::string& v) { slot(f) = v; }
  template <class E>
  void choice(const FieldSpec& f, E v, NameTable<E>) { slot(f) = to_string(v); }
  void number(const FieldSpec& f, double v) { slot(f) = v; }
  void integer(const FieldSpec& f, int v) { slot(f) = v; }
  void robot_count(const FieldSpec& f, const std::optional<int>& v) {
    slot(f) = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
  }
  void points(const FieldSpec& f, const std::vector<Vec2>& v) {
    nlohmann::ordered_json& a = slot(f);
    a = nlohmann::ordered_json::array();
    for (const Vec2& p : v) a.push_back({p.x, p.y});
  }
  void seed(const FieldSpec& f, std::uint64_t v) { slot(f) = v; }
  void boolean(const FieldSpec& f, bool v) { slot(f) = v; }
  /// Written only when there are failures: a config without them reads back the same, and
  /// the traces of runs without failures keep their bytes.
  void failures(const FieldSpec& f, const std::vector<RobotFailure>& v) {
    if (v.empty()) return;
    nlohmann::ordered_json& a = slot(f);
    a = nlohmann::ordered_json::array();
    for (const RobotFailure& e : v) a.push_back({{"robot", e.robot}, {"t", e.t}});
  }
  nlohmann::ordered_json result() && { return std::move(j_); }

 private:
  nlohmann::ordered_json& slot(const FieldSpec& f) { return field_slot(j_, f.key); }
  nlohmann::ordered_json j_ = nlohmann::ordered_json::object();
};

}  // namespace

void apply_config_json(const nlohmann::json& j, RunConfig& c, const std::string& where) {
  JsonReader reader(j, where);
  visit_fields(c, reader);
  reader.reject_unknown();
  check_limits_between_fields(c, where);
}

RunConfig parse_config_text(std::string_view text, const std::string& label) {
  RunConfig c;
  apply_config_json(parse_json_input(text, label), c, label);
  return c;
}

RunConfig read_config_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_config_text(text.str(), path);
}

nlohmann::ordered_json config_to_json(const RunConfig& c) {
  JsonWriter writer;
  visit_fields(c, writer);
  return std::move(writer).result();
}

}  // namespace dcv::cli
