#pragma once
/// \file
/// The one way the project reads JSON that comes from a user: map files (map_io.h) and run
/// configs (cli/run_config_json.h). It refuses documents nested deeper than kMaxJsonDepth
/// before any recursive code sees them (docs/map-format.md, "Limits"), and reports syntax
/// errors and number overflows (1e999) as InputError naming the file and, for an
/// overflow, the JSON path of the number.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dcv {

/// Deepest nesting of arrays and objects accepted in any JSON input. A map file needs 4
/// levels (object → obstacles → ring → vertex), a run config 3; 64 leaves room for any
/// reasonable extension and keeps every recursive walk (nlohmann's DOM, dump(), our
/// readers) far from the stack limit.
inline constexpr int kMaxJsonDepth = 64;

/// Position of the first `[` or `{` (outside strings) that opens level kMaxJsonDepth + 1,
/// or std::string_view::npos if the text never nests that deep. A linear scan that does
/// not validate the JSON (a malformed document is left to the parser).
std::size_t find_excess_nesting(std::string_view text, int max_depth = kMaxJsonDepth);

/// Parses `text` as one JSON document. Throws InputError(label, path, fault):
///  - nested deeper than kMaxJsonDepth: `nested deeper than 64 levels (line L, column C)`;
///  - a number that overflows a double: path of the number, `overflow_fault (number
///    overflow parsing '1e999')`;
///  - any other syntax error: `not valid JSON: parse error at line L, column C: ...`.
nlohmann::json parse_json_input(std::string_view text, const std::string& label,
                                const std::string& overflow_fault = "not a finite number");

}  // namespace dcv
