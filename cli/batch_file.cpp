#include "batch_file.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_common.h"
#include "dcv/analysis/batch_plan.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "run_config_json.h"

namespace dcv::cli {
namespace {

/// The config of `base` with `params` on top, validated; errors name the combination.
RunConfig combination_config(const nlohmann::json& base,
                             const std::vector<std::pair<std::string, std::string>>& params,
                             const std::string& path) {
  nlohmann::json overlay = base;
  std::string label;
  for (const auto& [key, value] : params) {
    field_slot(overlay, key) = nlohmann::json::parse(value);
    label += (label.empty() ? "" : ", ") + key + " = " + value;
  }
  const std::string where = path + (label.empty() ? std::string(": base") : ": combination {" + label + "}");
  RunConfig c;
  apply_config_json(overlay, c, where);
  if (!c.out.empty() || !c.svg.empty()) {
    throw InputError(path, "base.out", "a batch writes its own outputs: remove out and svg");
  }
  validate(c, where);
  return c;
}

}  // namespace

BatchSpec read_batch_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the batch file");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = parse_json_input(text.str(), path);
  if (!j.is_object()) throw InputError(path, "(top level)", "must be a JSON object (a batch)");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k != "base" && k != "vary" && k != "list" && k != "runs" && k != "seed" && k != "keep") {
      throw InputError(path, k, "unknown key; allowed: base, vary, list, runs, seed, keep");
    }
  }
  BatchSpec spec;
  spec.id = content_hash(j.dump());  // nlohmann::json sorts keys: formatting does not matter
  if (!j.contains("base") || !j.at("base").is_object()) {
    throw InputError(path, "base", "must be a run config object (docs/run-config.md)");
  }
  const nlohmann::json& base = j.at("base");
  if (j.contains("runs")) {
    const nlohmann::json& r = j.at("runs");
    if (!r.is_number_unsigned() || r.get<std::uint64_t>() < 1 || r.get<std::uint64_t>() > 10'000'000) {
      throw InputError(path, "runs", "must be an integer in [1, 1e7] (runs per combination)");
    }
    spec.runs = static_cast<std::size_t>(r.get<std::uint64_t>());
  }
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned()) throw InputError(path, "seed", "must be a non-negative integer");
    spec.seed = j.at("seed").get<std::uint64_t>();
  }
  if (j.contains("keep")) {
    const nlohmann::json& k = j.at("keep");
    if (k == "summary") spec.keep = BatchKeep::kSummary;
    else if (k == "trace") spec.keep = BatchKeep::kTrace;
    else throw InputError(path, "keep", "must be \"summary\" or \"trace\"");
  }
  if (j.contains("vary") && j.contains("list")) {
    throw InputError(path, "list", "give either vary (a cartesian product) or list, not both");
  }
  std::vector<std::vector<std::pair<std::string, std::string>>> combos;
  if (j.contains("list")) {
    const nlohmann::json& list = j.at("list");
    if (!list.is_array() || list.empty()) throw InputError(path, "list", "must be a non-empty array of objects");
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (!list[k].is_object()) throw InputError(path, "list[" + std::to_string(k) + "]", "must be an object");
      std::vector<std::pair<std::string, std::string>> params;
      for (auto it = list[k].begin(); it != list[k].end(); ++it) params.emplace_back(it.key(), it.value().dump());
      combos.push_back(std::move(params));
    }
  } else {
    std::vector<std::string> keys;
    std::vector<std::vector<std::string>> values;
    if (j.contains("vary")) {
      const nlohmann::json& vary = j.at("vary");
      if (!vary.is_object()) throw InputError(path, "vary", "must be an object of config key -> array of values");
      for (auto it = vary.begin(); it != vary.end(); ++it) {
        if (!it.value().is_array() || it.value().empty()) {
          throw InputError(path, "vary." + it.key(), "must be a non-empty array of values");
        }
        keys.push_back(it.key());
        values.emplace_back();
        for (const nlohmann::json& v : it.value()) values.back().push_back(v.dump());
      }
    }
    std::vector<std::size_t> sizes;
    for (const auto& v : values) sizes.push_back(v.size());
    const std::size_t n = combination_count(sizes);
    if (n > 1'000'000) throw InputError(path, "vary", "has more than 1e6 combinations");
    for (std::size_t c = 0; c < n; ++c) {
      const std::vector<std::size_t> pick = combination_values(c, sizes);
      std::vector<std::pair<std::string, std::string>> params;
      for (std::size_t k = 0; k < keys.size(); ++k) params.emplace_back(keys[k], values[k][pick[k]]);
      combos.push_back(std::move(params));
    }
  }
  for (auto& params : combos) {
    BatchCombination c;
    c.config = combination_config(base, params, path);
    c.params = std::move(params);
    spec.combinations.push_back(std::move(c));
  }
  if (spec.total_runs() > 100'000'000) throw InputError(path, "runs", "the batch has more than 1e8 runs");
  return spec;
}

}  // namespace dcv::cli
