#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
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
  EXPECT_EQ(c.strategy, StrategyType::kCentroidal);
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
  EXPECT_EQ(c.strategy, StrategyType::kMinDist);
  EXPECT_EQ(c.time, TimeMode::kDiscrete);
  EXPECT_EQ(c.dynamics, DynamicsKind::kUnicycle);
  ASSERT_EQ(c.start.size(), 2u);
  EXPECT_DOUBLE_EQ(c.start[1].y, 4.5);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.sigma, 1.5);
  EXPECT_DOUBLE_EQ(c.solver.cvode.max_step, 0.25);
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

TEST(RunConfigJson, HugeValuesAreRefusedNamingTheField) {
  EXPECT_EQ(error_of(R"({"sensing_range": 1e308})"),
            "run.json: sensing_range: must be a finite number of magnitude at most 1e+07, got 1e+308");
  EXPECT_EQ(error_of(R"({"t_max": 1e10})"),
            "run.json: t_max: must be a finite number of magnitude at most 1e+07, got 1e+10");
  EXPECT_EQ(error_of(R"({"solver": {"relative_tolerance": 2}})"),
            "run.json: solver.relative_tolerance: must be a finite number of magnitude at most 1, got 2");
  EXPECT_EQ(error_of(R"({"unicycle": {"max_turn_rate": -1e300}})"),
            "run.json: unicycle.max_turn_rate: must be a finite number of magnitude at most 1e+09, got -1e+300");
  EXPECT_EQ(error_of(R"({"start": [[0, 1e7]]})"),
            "run.json: start[0]: lies outside the supported coordinate range |x|, |y| <= 1e6 m");
  // The largest values allowed pass the reader (validate() checks the rest).
  EXPECT_EQ(error_of(R"({"sensing_range": 1e7, "sagitta": 1, "t_max": 1e7, "sample_spacing": 1})"), "");
}

TEST(RunConfigJson, IntegersMustFitTheirField) {
  // Used to wrap around through get<int>(): 4294967297 robots became 1.
  EXPECT_EQ(error_of(R"({"robots": 4294967297})"),
            "run.json: robots: must be an integer of magnitude at most 1000, got 4294967297");
  EXPECT_EQ(error_of(R"({"robots": -9223372036854775808})"),
            "run.json: robots: must be an integer of magnitude at most 1000, got -9223372036854775808");
  EXPECT_EQ(error_of(R"({"quadrature": {"max_evaluations": 18446744073709551615}})"),
            "run.json: quadrature.max_evaluations: must be an integer of magnitude at most "
            "1000000000, got 18446744073709551615");
  EXPECT_EQ(error_of(R"({"robots": 1000})"), "");
}

TEST(RunConfigJson, LimitsBetweenFields) {
  EXPECT_EQ(error_of(R"({"theta": 1e-300})"), "run.json: theta: must be at least 0.001 rad, got 1e-300");
  EXPECT_EQ(error_of(R"({"sensing_range": 2e6})"),  // with the default sagitta 1e-3
            "run.json: sagitta: must be at least 1e-9 x sensing_range (0.002 m), got 0.001");
  EXPECT_EQ(error_of(R"({"sensing_range": 1e6, "sagitta": 0.01})"), "");
  // A step of 1e-300 s hung the run: t_max / min_step bounds the number of steps.
  EXPECT_EQ(error_of(R"({"solver": {"min_step": 1e-300, "max_step": 1e-300}})"),
            "run.json: solver.min_step: allows more than 1e9 steps up to t_max (t_max / "
            "solver.min_step = 2e+303)");
  EXPECT_EQ(error_of(R"({"sample_spacing": 1e-300})"),
            "run.json: sample_spacing: gives more than 1e7 trace samples up to t_max (t_max / "
            "sample_spacing = 2e+303)");
}

TEST(RunConfigText, GoesThroughTheSharedJsonReader) {
  auto error = [](const std::string& text) {
    try {
      parse_config_text(text, "c.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(R"({"sigma": 1e999})"), "c.json: sigma: not a finite number (number overflow parsing '1e999')");
  EXPECT_EQ(error("{\"solver\": " + std::string(100000, '[')), "c.json: JSON nested deeper than 64 levels (line 1, column 75)");
  EXPECT_EQ(error("[1]"), "c.json: (top level): must be a JSON object");
  EXPECT_EQ(parse_config_text(R"({"sigma": 1.5})", "c.json").sigma, 1.5);
}

// docs/run-config.md documents every key the config has (the writer visits every field of
// run_config_fields.h): a field added to the list without its row fails here.
TEST(RunConfigJson, DocsListEveryKey) {
  std::ifstream in(std::string(DCV_SOURCE_DIR) + "/docs/run-config.md");
  ASSERT_TRUE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  RunConfig every;
  every.failures = {{0, 1.0}};  // written only when non-empty
  const nlohmann::ordered_json j = config_to_json(every);
  int keys = 0;
  for (const auto& [key, value] : j.items()) {
    if (value.is_object()) {
      for (const auto& [inner, unused] : value.items()) {
        ++keys;
        EXPECT_NE(doc.str().find("`" + key + "." + inner + "`"), std::string::npos)
            << key << "." << inner;
      }
    } else {
      ++keys;
      EXPECT_NE(doc.str().find("`" + key + "`"), std::string::npos) << key;
    }
  }
  EXPECT_EQ(keys, 46);  // run_config_fields.h: a new field needs its row in docs/run-config.md
}

TEST(RunConfigJson, GroupsMustBeObjectsAndChoicesListTheirNames) {
  EXPECT_EQ(error_of(R"({"solver": 3})"), "run.json: solver: must be a JSON object");
  EXPECT_EQ(error_of(R"({"density": "uniform"})"),
            "run.json: density: unknown value \"uniform\"; allowed: gaussian, negative-distance");
  const RunConfig c = parse(R"({"density": "negative-distance", "heading_search": "global",
      "quadrature": {"relative_tolerance": 1e-3}, "separatrix": {"stall_escape": "none"}})");
  EXPECT_EQ(c.density, FrontierDensityKind::kNegativeDistance);
  EXPECT_EQ(c.heading_search, HeadingSearchMode::kGlobal);
  EXPECT_DOUBLE_EQ(c.quadrature.relative, 1e-3);
  EXPECT_DOUBLE_EQ(c.quadrature.absolute, 1e-12);  // the run config's default, not the engine's
  EXPECT_EQ(c.separatrix.stall_escape, StallEscape::kNone);
  EXPECT_EQ(error_of(R"({"map": "m.json", "strategy": "mindist", "quadrature": {"max_evaluations": 999}})", true),
            "run.json: quadrature.max_evaluations: must be an integer >= 1000");
}

TEST(RunConfigJson, FailuresReadWriteAndTheirFaultsAreNamed) {
  const RunConfig c = parse(R"({"map": "m.json", "robots": 3,
      "failures": [{"robot": 2, "t": 40.5}, {"robot": 0, "t": 0}]})");
  ASSERT_EQ(c.failures.size(), 2u);
  EXPECT_EQ(c.failures[0].robot, 2);
  EXPECT_EQ(c.failures[0].t, 40.5);
  const nlohmann::ordered_json once = config_to_json(c);
  EXPECT_EQ(once["failures"].dump(), R"([{"robot":2,"t":40.5},{"robot":0,"t":0.0}])");
  // No failures: no key (the traces of runs without failures keep their bytes).
  EXPECT_FALSE(config_to_json(parse(R"({"map": "m.json"})")).contains("failures"));
  EXPECT_EQ(error_of(R"({"failures": {"robot": 0, "t": 1}})"),
            R"(run.json: failures: must be an array of {"robot": index, "t": time})");
  EXPECT_EQ(error_of(R"({"failures": [{"robot": 0}]})"), "run.json: failures[0].t: is required");
  EXPECT_EQ(error_of(R"({"failures": [{"robot": 0, "t": 1, "why": 2}]})"),
            "run.json: failures[0].why: unknown key");
  EXPECT_EQ(error_of(R"({"failures": [{"robot": 0.5, "t": 1}]})"),
            "run.json: failures[0].robot: must be an integer");
  EXPECT_EQ(error_of(R"({"map": "m.json", "robots": 2, "failures": [{"robot": 2, "t": 1}]})", true),
            "run.json: failures[0].robot: robot 2 does not exist (robots = 2, numbered from 0)");
  EXPECT_EQ(error_of(R"({"map": "m.json", "failures": [{"robot": 1, "t": -3}]})", true),
            "run.json: failures[0].t: must be a finite time >= 0");
  EXPECT_EQ(error_of(R"({"map": "m.json", "robots": 2,
      "failures": [{"robot": 1, "t": 3}, {"robot": 0, "t": 4}]})", true),
            "run.json: failures: all 2 robots would fail: at least one must survive to finish "
            "the run");
}

}  // namespace
}  // namespace dcv::cli
