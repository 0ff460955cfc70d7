// The shared JSON reader (dcv/maps/json_input.h): the nesting limit checked before the
// parser, and the messages for syntax errors and number overflows.

#include <gtest/gtest.h>

#include <string>

#include "dcv/maps/input_error.h"
#include "dcv/maps/json_input.h"
#include "dcv/maps/map_io.h"

namespace dcv {
namespace {

std::string nested_arrays(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string error_of(const std::string& text) {
  try {
    parse_json_input(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "parsed";
}

TEST(JsonNesting, ExactlyTheLimitIsAcceptedOneMoreIsNot) {
  EXPECT_EQ(find_excess_nesting(nested_arrays(kMaxJsonDepth)), std::string::npos);
  EXPECT_EQ(find_excess_nesting(nested_arrays(kMaxJsonDepth + 1)),
            static_cast<std::size_t>(kMaxJsonDepth));
  EXPECT_EQ(error_of(nested_arrays(kMaxJsonDepth)), "parsed");
  EXPECT_EQ(error_of(nested_arrays(kMaxJsonDepth + 1)),
            "t.json: JSON nested deeper than 64 levels (line 1, column 65)");
}

TEST(JsonNesting, ObjectsCountAndSiblingsDoNot) {
  std::string deep;
  for (int i = 0; i < kMaxJsonDepth; ++i) deep += "{\"a\":";
  deep += "[1]";
  for (int i = 0; i < kMaxJsonDepth; ++i) deep += "}";
  EXPECT_NE(find_excess_nesting(deep), std::string::npos);  // 64 objects + 1 array
  std::string wide = "[";
  for (int i = 0; i < 10000; ++i) wide += "[[1]],";
  wide += "[]]";
  EXPECT_EQ(find_excess_nesting(wide), std::string::npos);  // depth 3, many siblings
}

TEST(JsonNesting, BracketsInsideStringsAreText) {
  const std::string brackets(1000, '[');
  EXPECT_EQ(find_excess_nesting("{\"name\": \"" + brackets + "\"}"), std::string::npos);
  // An escaped quote does not end the string; an escaped backslash does not escape it.
  EXPECT_EQ(find_excess_nesting("[\"\\\"" + brackets + "\"]"), std::string::npos);
  EXPECT_NE(find_excess_nesting("[\"\\\\\"" + brackets + "\"]"), std::string::npos);
}

TEST(JsonNesting, LineAndColumnOfTheDeepestBracket) {
  const std::string text = "{\n  \"boundary\":\n" + nested_arrays(80) + "}";
  EXPECT_EQ(error_of(text), "t.json: JSON nested deeper than 64 levels (line 3, column 64)");
}

TEST(JsonNesting, AHundredThousandLevelsAreOneErrorNotACrash) {
  // Before the limit, nlohmann's recursive code overflowed the stack on this input.
  const std::string text = nested_arrays(100000);
  EXPECT_EQ(error_of(text), "t.json: JSON nested deeper than 64 levels (line 1, column 65)");
  EXPECT_THROW(parse_map(text, "deep.json"), InputError);
  EXPECT_THROW(parse_map("{\"boundary\": " + text + "}", "deep.json"), InputError);
}

TEST(JsonInput, SyntaxErrorsAndOverflowsNameTheFileAndPath) {
  EXPECT_EQ(error_of("{\"a\": [1, 2,]}").rfind("t.json: not valid JSON: parse error at line 1, column 13", 0),
            0u);
  EXPECT_EQ(error_of("{\"solver\": {\"max_step\": 1e999}}"),
            "t.json: solver.max_step: not a finite number (number overflow parsing '1e999')");
  EXPECT_EQ(error_of("[0, [1, -1e400]]"),
            "t.json: [1][1]: not a finite number (number overflow parsing '-1e400')");
  EXPECT_EQ(error_of(std::string("[1,\0 2]", 7)).rfind("t.json: not valid JSON", 0), 0u);
  EXPECT_EQ(error_of(""), "t.json: not valid JSON: parse error at line 1, column 1: syntax "
                          "error while parsing value - unexpected end of input; expected '[', '{', "
                          "or a literal");
}

}  // namespace
}  // namespace dcv
