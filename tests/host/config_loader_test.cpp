#include "config/config_loader.hpp"

#include <gtest/gtest.h>

namespace rtplan::host {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_config(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigLoader, EmptyMeansDefaults) {
  const PlannerConfig c = parse_config("", "empty.yaml");
  EXPECT_EQ(c.sampling.t_count, 4u);
  EXPECT_DOUBLE_EQ(c.vehicle.wheelbase, 2.578913);
}

TEST(ConfigLoader, OverridesFields) {
  const PlannerConfig c = parse_config(
      "sampling:\n  t_count: 5\n  d_min: -2.5\nvehicle:\n  kappa_dot_max: 0.2\ncost:\n  velocity_exponent: 1\n", "x");
  EXPECT_EQ(c.sampling.t_count, 5u);
  EXPECT_DOUBLE_EQ(c.sampling.d_min, -2.5);
  EXPECT_DOUBLE_EQ(c.vehicle.kappa_dot_max, 0.2);
  EXPECT_EQ(c.cost.velocity_exponent, 1u);
}

TEST(ConfigLoader, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(error_of("sampling:\n  t_count: 5\n  t_cuont: 3\n"), "test.yaml:3:3: sampling.t_cuont: unknown key");
  EXPECT_EQ(error_of("sampler:\n  t_count: 5\n"), "test.yaml:2:3: sampler.t_count: unknown key");
}

TEST(ConfigLoader, WrongTypesAreErrors) {
  EXPECT_EQ(error_of("sampling:\n  t_count: five\n"),
            "test.yaml:2:12: sampling.t_count: expected a non-negative integer, got 'five'");
  EXPECT_EQ(error_of("sampling:\n  t_count: -1\n"),
            "test.yaml:2:12: sampling.t_count: expected a non-negative integer, got '-1'");
  EXPECT_EQ(error_of("vehicle:\n  length: .nan\n"), "test.yaml:2:11: vehicle.length: expected a finite number, got '.nan'");
  EXPECT_EQ(error_of("vehicle:\n  length: [1, 2]\n"), "test.yaml:2:11: vehicle.length: expected a scalar value");
  EXPECT_EQ(error_of("vehicle: 3\n"), "test.yaml:1:1: vehicle: expected a mapping of keys (unknown section?)");
}

TEST(ConfigLoader, OutOfRangeValuesUseTheCoreRules) {
  EXPECT_EQ(error_of("sampling:\n  t_min: 4\n  t_max: 3\n"), "test.yaml: sampling.t_max must be in [t_min, 60] s");
  // Found by the config fuzzer ("{{}}w"): a mapping as a key escaped as yaml-cpp's exception.
  EXPECT_EQ(error_of("{{}}w"), "test.yaml:1:2: a key must be a plain name");
  EXPECT_EQ(error_of("sampling:\n  [a]: 1\n"), "test.yaml:2:3: sampling: a key must be a plain name");
  EXPECT_EQ(error_of("vehicle:\n  a_min: 2\n"), "test.yaml: vehicle.a_min must be finite and < 0");
  EXPECT_EQ(error_of("horizon:\n  steps: 500\n"), "test.yaml: horizon.steps exceeds kMaxSteps");
}

TEST(ConfigLoader, MalformedYaml) {
  const std::string e = error_of("sampling:\n  t_count: [1,\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos);
  EXPECT_NE(e.find("invalid YAML"), std::string::npos);
}

TEST(ConfigLoader, MissingFile) {
  EXPECT_THROW(load_config("/nonexistent/rtplan.yaml"), ConfigError);
}

TEST(ConfigLoader, DumpParsesBackToTheSameValues) {
  PlannerConfig c;
  c.sampling.d_min = -1.2345678901234567;
  c.horizon.steps = 40;
  const PlannerConfig back = parse_config(dump_config(c), "dump");
  EXPECT_EQ(back.sampling.d_min, c.sampling.d_min);
  EXPECT_EQ(back.horizon.steps, 40u);
  PlannerConfig a = c, b = back;
  const auto fa = config_fields(a), fb = config_fields(b);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    if (fa[i].real) { EXPECT_EQ(*fa[i].real, *fb[i].real) << fa[i].key; }
    if (fa[i].count) { EXPECT_EQ(*fa[i].count, *fb[i].count) << fa[i].key; }
  }
}

}  // namespace
}  // namespace rtplan::host
