#include <gtest/gtest.h>

#include <string>

#include "dcv/maps/input_error.h"
#include "run_config_json.h"

namespace dcv::cli {
namespace {

RunConfig parse(const std::string& text) {
  RunConfig c;
  apply_config_json(nlohmann::json::parse(text), c, "run.json");
  return c;
}

std::string error_of(const std::string& text, bool also_validate = false) {
  try {
    const RunConfig c = parse(text);
    if (also_validate) validate(c, "run.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfigJson, DefaultsAreTheThesisParameters) {
  const RunConfig c = parse(R"({"map": "maps/library/four_rooms_15x10.json"})");
  EXPECT_EQ(c.strategy, StrategyKind::kCentroidal);
  EXPECT_EQ(c.time, TimeMode::kContinuous);
  EXPECT_DOUBLE_EQ(c.sensing_range, 2.0);       // section 5.3
  EXPECT_DOUBLE_EQ(c.integration_range, 0.5);
  EXPECT_DOUBLE_EQ(c.sigma, 2.0);
  EXPECT_DOUBLE_EQ(c.speed, 0.2);
  EXPECT_DOUBLE_EQ(c.theta, 0.5);
  EXPECT_DOUBLE_EQ(c.epsilon, 0.0);
  EXPECT_NO_THROW(validate(c, "run.json"));
}

TEST(RunConfigJson, ReadsEveryKindOfField) {
  const RunConfig c = parse(R"({"map": "m.json", "strategy": "mindist", "time": "discrete",
      "dynamics": "unicycle", "start": [[1, 2], [3, 4.5]], "seed": 42, "sigma": 1.5,
      "solver": {"max_step": 0.25}, "separatrix": {"perturbation": 0.1}})");
  EXPECT_EQ(c.strategy, StrategyKind::kMinDist);
  EXPECT_EQ(c.time, TimeMode::kDiscrete);
  EXPECT_EQ(c.dynamics, DynamicsKind::kUnicycle);
  ASSERT_EQ(c.start.size(), 2u);
  EXPECT_DOUBLE_EQ(c.start[1].y, 4.5);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.sigma, 1.5);
  EXPECT_DOUBLE_EQ(c.solver.max_step, 0.25);
  EXPECT_DOUBLE_EQ(c.separatrix.perturbation, 0.1);
}

TEST(RunConfigJson, UnknownKeysAreNamed) {
  EXPECT_EQ(error_of(R"({"map": "m.json", "sigma_typo": 1})"), "run.json: sigma_typo: unknown key");
  EXPECT_EQ(error_of(R"({"map": "m.json", "solver": {"rtol": 1}})"),
            "run.json: solver.rtol: unknown key");
}

TEST(RunConfigJson, MistypedAndUnknownValuesAreNamed) {
  EXPECT_EQ(error_of(R"({"sigma": "two"})"), "run.json: sigma: must be a number");
  EXPECT_NE(error_of(R"({"strategy": "random-walk"})").find("strategy: unknown value"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"start": [[1]]})"), "run.json: start[0]: must be a point [x, y] of two numbers");
}

TEST(RunConfigJson, ImpossibleValuesFailValidation) {
  EXPECT_NE(error_of(R"({"map": "m.json", "sigma": 0})", true).find("sigma: must be a positive"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"map": "m.json", "sensing_range": -1})", true).find("sensing_range"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"map": "m.json", "epsilon": -0.1})", true).find("epsilon"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"map": "m.json", "robots": 0})", true).find("robots"), std::string::npos);
  EXPECT_NE(error_of(R"({"map": "m.json", "robots": 3, "start": [[1, 1]]})", true).find("robots"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"sigma": 1})", true).find("map: is required"), std::string::npos);
}

TEST(RunConfigJson, SerialisedConfigReadsBackIdentically) {
  RunConfig c = parse(R"({"map": "m.json", "strategy": "orientation", "start": [[1, 2]],
      "seed": 7, "sigma": 0.3})");
  const nlohmann::ordered_json once = config_to_json(c);
  RunConfig back;
  apply_config_json(nlohmann::json::parse(once.dump()), back, "trace");
  EXPECT_EQ(config_to_json(back).dump(), once.dump());
}

}  // namespace
}  // namespace dcv::cli
