#pragma once
/// \file
/// RunConfig ⇄ JSON, the one place where a run's configuration is (de)serialised
/// (docs/run-config.md). Unknown keys, mistyped values and impossible values are
/// InputErrors naming the file and the key.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "dcv/integrators/run_config.h"

namespace dcv::cli {

/// The member of a config object that a field key names: `object[key]`, or
/// `object[group][name]` for a nested key "group.name" (created if absent).
template <class Json>
Json& field_slot(Json& object, const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? object[key]
                                  : object[key.substr(0, dot)][key.substr(dot + 1)];
}

/// Applies the keys of `j` (a JSON object) on top of `config`, refusing values beyond the
/// limits of docs/run-config.md. `where` names the source (file name) in messages. Does not
/// call validate().
void apply_config_json(const nlohmann::json& j, RunConfig& config, const std::string& where);

/// A config (JSON text of one object) on top of the defaults; `label` names the source in
/// messages. The JSON goes through parse_json_input (nesting limit, number overflow), the
/// values through the limits of docs/run-config.md. Does not call validate().
RunConfig parse_config_text(std::string_view text, const std::string& label);

/// Reads a config file (JSON object) on top of the defaults: parse_config_text on its bytes.
RunConfig read_config_file(const std::string& path);

/// Every field, in a stable order (written into traces so that a run can be repeated).
nlohmann::ordered_json config_to_json(const RunConfig& config);

}  // namespace dcv::cli
