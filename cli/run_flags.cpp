// The run config's flags (run_flags.h): a registrar and an overlay, two visitors of the field
// list (integrators/run_config_fields.h).
#include "run_flags.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>
#include <utility>

#include "dcv/integrators/run_config_fields.h"
#include "dcv/maps/input_error.h"
#include "run_config_json.h"

namespace dcv::cli {
namespace {

/// `sensing_range` → `--sensing-range`, `solver.max_step` → `--solver.max-step`.
std::string flag_name(const char* key) {
  std::string flag = std::string("--") + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

Vec2 parse_point(const std::string& text, std::size_t index);
nlohmann::json parse_failure(const std::string& text, std::size_t index);

/// One flag per field of run_config_fields.h (a visitor).
class FlagRegistrar {
 public:
  FlagRegistrar(CLI::App& cmd, RunFlags& flags, const std::vector<std::string>& skip)
      : cmd_(cmd), flags_(flags), skip_(skip) {}
  void text(const FieldSpec& f, const std::string&) { add(f, f.help); }
  template <class E>
  void choice(const FieldSpec& f, E, NameTable<E> names) {
    std::string help = std::string(f.help) + ": " + names_list(names);
    add(f, help);
  }
  void number(const FieldSpec& f, double) { add(f, f.help); }
  void integer(const FieldSpec& f, int) { add(f, f.help); }
  void seed(const FieldSpec& f, std::uint64_t) { add(f, f.help); }
  void boolean(const FieldSpec& f, bool) { add(f, std::string(f.help) + ": true or false"); }
  void robot_count(const FieldSpec& f, const std::optional<int>&) {
    if (!skipped(f)) cmd_.add_option(flag_name(f.key) + ",-N", flags_.fields[f.key], f.help);
  }
  void points(const FieldSpec& f, const std::vector<Vec2>&) {
    if (!skipped(f)) cmd_.add_option(flag_name(f.key), flags_.start, f.help);
  }
  void failures(const FieldSpec& f, const std::vector<RobotFailure>&) {
    if (!skipped(f)) cmd_.add_option("--failure", flags_.failures, f.help);
  }

 private:
  bool skipped(const FieldSpec& f) const {
    return std::find(skip_.begin(), skip_.end(), f.key) != skip_.end();
  }
  void add(const FieldSpec& f, const std::string& help) {
    if (skipped(f)) return;
    cmd_.add_option(flag_name(f.key), flags_.fields[f.key], help);
  }
  CLI::App& cmd_;
  RunFlags& flags_;
  const std::vector<std::string>& skip_;
};

/// The flags given, as a JSON object of the config's keys (a visitor): applied on top of
/// the config file by the same reader, so flags obey the same types and limits.
class FlagOverlay {
 public:
  explicit FlagOverlay(const RunFlags& flags) : flags_(flags) {}
  void text(const FieldSpec& f, const std::string&) {
    if (const auto* t = given(f)) slot(f) = *t;
  }
  template <class E>
  void choice(const FieldSpec& f, E, NameTable<E>) {
    if (const auto* t = given(f)) slot(f) = *t;
  }
  void number(const FieldSpec& f, double) { whole<double>(f, "must be a finite number"); }
  void integer(const FieldSpec& f, int) { whole<std::int64_t>(f, "must be an integer"); }
  void robot_count(const FieldSpec& f, const std::optional<int>&) {
    whole<std::int64_t>(f, "must be an integer");
  }
  void seed(const FieldSpec& f, std::uint64_t) {
    whole<std::uint64_t>(f, "must be a non-negative integer");
  }
  void boolean(const FieldSpec& f, bool) {
    const std::string* t = given(f);
    if (!t) return;
    if (*t != "true" && *t != "false") {
      throw InputError("command line", flag_name(f.key), "must be true or false, got '" + *t + "'");
    }
    slot(f) = *t == "true";
  }
  void points(const FieldSpec& f, const std::vector<Vec2>&) {
    if (flags_.start.empty()) return;
    nlohmann::json& a = slot(f);
    a = nlohmann::json::array();
    for (std::size_t i = 0; i < flags_.start.size(); ++i) {
      const Vec2 p = parse_point(flags_.start[i], i);
      a.push_back({p.x, p.y});
    }
  }
  void failures(const FieldSpec& f, const std::vector<RobotFailure>&) {
    if (flags_.failures.empty()) return;
    nlohmann::json& a = slot(f);
    a = nlohmann::json::array();
    for (std::size_t k = 0; k < flags_.failures.size(); ++k) {
      a.push_back(parse_failure(flags_.failures[k], k));
    }
  }
  nlohmann::json result() && { return std::move(j_); }

 private:
  const std::string* given(const FieldSpec& f) const {
    const auto it = flags_.fields.find(f.key);
    return it == flags_.fields.end() || !it->second ? nullptr : &*it->second;
  }
  /// The flag's whole text as a T (std::from_chars; a double must also be finite) into the
  /// overlay, else InputError naming the flag with `fault`.
  template <class T>
  void whole(const FieldSpec& f, const char* fault) {
    const std::string* t = given(f);
    if (!t) return;
    T v{};
    const auto [end, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
    bool ok = ec == std::errc() && end == t->data() + t->size();
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
    if (!ok) {
      throw InputError("command line", flag_name(f.key), std::string(fault) + ", got '" + *t + "'");
    }
    slot(f) = v;
  }
  nlohmann::json& slot(const FieldSpec& f) { return field_slot(j_, f.key); }
  const RunFlags& flags_;
  nlohmann::json j_ = nlohmann::json::object();
};


Vec2 parse_point(const std::string& text, std::size_t index) {
  const std::string where = "--start[" + std::to_string(index) + "]";
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof()) {
    throw InputError("", where, "must be x,y (two numbers), got '" + text + "'");
  }
  return Vec2{x, y};
}

/// "ROBOT@T" → {"robot": ROBOT, "t": T}; the reader checks the values.
nlohmann::json parse_failure(const std::string& text, std::size_t index) {
  const std::string where = "--failure[" + std::to_string(index) + "]";
  std::istringstream in(text);
  long robot = 0;
  double t = 0;
  char at = 0;
  if (!(in >> robot >> at >> t) || at != '@' || !(in >> std::ws).eof() || !std::isfinite(t)) {
    throw InputError("", where, "must be ROBOT@T (a robot index and a time), got '" + text + "'");
  }
  return {{"robot", robot}, {"t", t}};
}

}  // namespace

RunConfig assemble_config(const RunFlags& f) {
  RunConfig c = f.config.empty() ? RunConfig{} : read_config_file(f.config);
  FlagOverlay overlay_builder(f);
  visit_fields(std::as_const(c), overlay_builder);
  const nlohmann::json overlay = std::move(overlay_builder).result();
  // --start without --robots drops the file's robot count; --robots N alone asks for
  // random starts (drops the file's starts).
  const bool robots_given = overlay.contains("robots");
  if (overlay.contains("start") && !robots_given) c.robots.reset();
  if (robots_given && !overlay.contains("start")) c.start.clear();
  apply_config_json(overlay, c, "command line");
  validate(c, f.config.empty() ? std::string("command line") : f.config);
  return c;
}

void apply_flags(RunConfig& config, const RunFlags& flags, const std::vector<std::string>& ignore) {
  FlagOverlay overlay_builder(flags);
  visit_fields(std::as_const(config), overlay_builder);
  nlohmann::json overlay = std::move(overlay_builder).result();
  for (const std::string& key : ignore) overlay.erase(key);
  apply_config_json(overlay, config, "command line");
}

void add_run_config_flags(CLI::App& cmd, RunFlags& flags, const std::vector<std::string>& skip) {
  cmd.add_option("--config", flags.config, "Run config JSON (docs/run-config.md)");
  FlagRegistrar registrar(cmd, flags, skip);
  const RunConfig defaults;
  visit_fields(defaults, registrar);
}

}  // namespace dcv::cli
