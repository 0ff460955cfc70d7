#include "batch_results_json.h"

#include <nlohmann/json.hpp>

#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "trace_json.h"

namespace dcv::cli {

std::string result_line(const BatchRunResult& r) {
  nlohmann::ordered_json j;
  j["batch"] = r.batch;
  j["index"] = r.index;
  j["replicate"] = r.replicate;
  j["seed"] = r.seed;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [key, value] : r.params) params[key] = nlohmann::ordered_json::parse(value);
  j["params"] = std::move(params);
  j["status"] = r.status;
  j["message"] = r.message;
  j["milestones"] = milestones_json(r.milestones);
  j["final_time"] = r.final_time;
  j["mapping_updates"] = r.mapping_updates;
  j["wall_seconds"] = r.wall_seconds;
  j["time_optimal"] = r.time_optimal;
  j["sample_spacing"] = r.sample_spacing;
  j["explored"] = r.explored;
  j["unemployment"] = r.unemployment;
  if (!r.trace.empty()) j["trace"] = r.trace;
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

BatchRunResult parse_result_line(const std::string& line, const std::string& where) {
  const nlohmann::json j = parse_json_input(line, where);
  if (!j.is_object()) throw InputError(where, "(line)", "must be a JSON object (a batch result)");
  const auto member = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw InputError(where, key, "is missing");
    return j.at(key);
  };
  const auto number = [&](const nlohmann::json& v, const std::string& key) {
    if (!v.is_number()) throw InputError(where, key, "must be a number");
    return v.get<double>();
  };
  const auto count = [&](const char* key) {
    const nlohmann::json& v = member(key);
    if (!v.is_number_unsigned()) throw InputError(where, key, "must be a non-negative integer");
    return v.get<std::uint64_t>();
  };
  const auto text = [&](const char* key) {
    const nlohmann::json& v = member(key);
    if (!v.is_string()) throw InputError(where, key, "must be a string");
    return v.get<std::string>();
  };
  const auto series = [&](const char* key) {
    const nlohmann::json& v = member(key);
    if (!v.is_array()) throw InputError(where, key, "must be an array of numbers");
    std::vector<double> out;
    for (std::size_t k = 0; k < v.size(); ++k) out.push_back(number(v[k], std::string(key) + "[" + std::to_string(k) + "]"));
    return out;
  };
  BatchRunResult r;
  r.batch = text("batch");
  r.index = static_cast<std::size_t>(count("index"));
  r.replicate = static_cast<std::size_t>(count("replicate"));
  r.seed = count("seed");
  const nlohmann::json& params = member("params");
  if (!params.is_object()) throw InputError(where, "params", "must be an object");
  // nlohmann::json keeps an object's keys sorted: the batch writes them in that order too.
  for (auto it = params.begin(); it != params.end(); ++it) r.params.emplace_back(it.key(), it.value().dump());
  r.status = text("status");
  r.message = text("message");
  const nlohmann::json& milestones = member("milestones");
  if (!milestones.is_object()) throw InputError(where, "milestones", "must be an object");
  for (std::size_t k = 0; k < kMilestoneFractions.size(); ++k) {
    const std::string key = milestone_key(kMilestoneFractions[k]);
    if (!milestones.contains(key)) throw InputError(where, "milestones." + key, "is missing");
    const nlohmann::json& v = milestones.at(key);
    if (!v.is_null()) r.milestones[k] = number(v, "milestones." + key);
  }
  r.final_time = number(member("final_time"), "final_time");
  r.mapping_updates = static_cast<long>(count("mapping_updates"));
  r.wall_seconds = number(member("wall_seconds"), "wall_seconds");
  r.time_optimal = number(member("time_optimal"), "time_optimal");
  r.sample_spacing = number(member("sample_spacing"), "sample_spacing");
  r.explored = series("explored");
  r.unemployment = series("unemployment");
  if (j.contains("trace")) r.trace = text("trace");
  return r;
}

}  // namespace dcv::cli
