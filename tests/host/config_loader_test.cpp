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
  EXPECT_EQ(c.sampling.t_count, 6u);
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
  EXPECT_EQ(error_of("vehicle:\n  length: .nan\n"), "test.yaml:2:11: vehicle.length: expected a finite decimal number, got '.nan'");
  EXPECT_EQ(error_of("vehicle:\n  length: [1, 2]\n"), "test.yaml:2:11: vehicle.length: expected a scalar value");
  EXPECT_EQ(error_of("vehicle: 3\n"), "test.yaml:1:1: vehicle: expected a mapping of keys (unknown section?)");
}

TEST(ConfigLoader, SwitchesAreTrueOrFalse) {
  EXPECT_TRUE(parse_config("collision:\n  check_all: true\n", "test.yaml").collision.check_all);
  EXPECT_FALSE(parse_config("reference:\n  fit_road: false\n", "test.yaml").reference.fit_road);
  // A count where a switch is meant (the old 0 / 1), or YAML 1.1's words, say what is expected.
  EXPECT_EQ(error_of("collision:\n  check_all: 1\n"), "test.yaml:2:14: collision.check_all: expected true or false, got '1'");
  EXPECT_EQ(error_of("pursuit:\n  enabled: yes\n"), "test.yaml:2:12: pursuit.enabled: expected true or false, got 'yes'");
  EXPECT_NE(dump_config(PlannerConfig{}).find("  keep_curves: true  # [-]\n"), std::string::npos);
}

TEST(ConfigLoader, OutOfRangeValuesUseTheCoreRules) {
  EXPECT_EQ(error_of("sampling:\n  t_min: 4\n  t_max: 3\n"), "test.yaml: sampling.t_max must be in [t_min, 60] s");
  // Found by the config fuzzer ("{{}}w"): a mapping as a key escaped as yaml-cpp's exception.
  EXPECT_EQ(error_of("{{}}w"), "test.yaml:1:2: a key must be a plain name");
  EXPECT_EQ(error_of("sampling:\n  [a]: 1\n"), "test.yaml:2:3: sampling: a key must be a plain name");
  EXPECT_EQ(error_of("vehicle:\n  a_min: 2\n"), "test.yaml: vehicle.a_min must be in [-30, 0) m/s^2");
  // Physical ranges (issue 42: vehicle.length 4294967297 made a cycle run for ever; a weight
  // of 1e308 overflowed the costs).
  EXPECT_EQ(error_of("vehicle:\n  length: 4294967297\n"), "test.yaml: vehicle.length must be in (0, 30] m");
  EXPECT_EQ(error_of("vehicle:\n  length: 1e9\n"), "test.yaml: vehicle.length must be in (0, 30] m");
  EXPECT_EQ(error_of("vehicle:\n  friction_max: 100\n"), "test.yaml: vehicle.friction_max must be in (0, 30] m/s^2");
  EXPECT_EQ(error_of("cost:\n  w_ref: 1e308\n"), "test.yaml: cost.w_ref must be in [0, 1e6]");
  EXPECT_EQ(error_of("vehicle:\n  length: 30\n"), "");  // a bus with its trailer fits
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


// Issue 19 item 7: what yaml-cpp or strtod would accept silently is an error at its place.
TEST(ConfigLoader, AKeyOrSectionGivenTwiceIsAnError) {
  EXPECT_EQ(error_of("horizon:\n  dt: 0.1\n  dt: 0.2\n"), "test.yaml:3:3: horizon.dt: key given twice (first at test.yaml:2:3)");
  EXPECT_EQ(error_of("horizon:\n  dt: 0.1\ncost:\n  w_ref: 2\nhorizon:\n  steps: 20\n"),
            "test.yaml:5:1: horizon: section given twice (first at test.yaml:1:1)");
}

TEST(ConfigLoader, ASecondDocumentIsAnError) {
  EXPECT_EQ(error_of("horizon:\n  dt: 0.1\n---\nhorizon:\n  dt: 0.2\n"),
            "test.yaml:3:1: a second YAML document; a configuration is one document");
  EXPECT_EQ(error_of("horizon:\n  dt: 0.1\n...\n# a comment\ncost:\n  w_ref: 2\n"),
            "test.yaml:5:1: a second YAML document; a configuration is one document");
  // A leading marker and a closing one are one document.
  EXPECT_EQ(error_of("---\nhorizon:\n  dt: 0.1\n...\n"), "");
  // Found by the config fuzzer: YAML::LoadAll never returned on this (an unterminated quote).
  EXPECT_NE(error_of(",orizon:\n  steps: [1, 2]\n  dt: \"fashor").find("invalid YAML"), std::string::npos);
}

TEST(ConfigLoader, DeepNestingIsNamedAsSuch) {
  // yaml-cpp stops at 500 levels with "bad file"; the message says what is wrong.
  const std::string deep = "sampling: " + std::string(2000, '[') + std::string(2000, ']') + "\n";
  const std::string e = error_of(deep);
  EXPECT_NE(e.find("test.yaml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid YAML: nested deeper than"), std::string::npos) << e;
  EXPECT_EQ(e.find("bad file"), std::string::npos) << e;
}

TEST(ConfigLoader, NumbersArePlainDecimals) {
  for (const char* bad : {"0x0.1p0", "' 0.1'", "'0.1 '", "inf", "1e", "1.2.3", ".", "+-1", "0x10"})
    EXPECT_NE(error_of(std::string("vehicle:\n  length: ") + bad + "\n").find("expected a finite decimal number"),
              std::string::npos)
        << bad;
  EXPECT_NE(error_of("horizon:\n  steps: '+30'\n").find("expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of("horizon:\n  steps: 0x1e\n").find("expected a non-negative integer"), std::string::npos);
  const PlannerConfig c = parse_config("vehicle:\n  length: +4.5e0\n  width: .5\n  wheelbase: 3.\n", "x");
  EXPECT_EQ(c.vehicle.length, 4.5);
  EXPECT_EQ(c.vehicle.width, 0.5);
  EXPECT_EQ(c.vehicle.wheelbase, 3.0);
}

TEST(ConfigLoader, ALongBadValueIsNotEchoedWhole) {
  const std::string e = error_of("vehicle:\n  length: " + std::string(100000, '7') + "x\n");
  EXPECT_LT(e.size(), 200u) << e.substr(0, 300);
  EXPECT_NE(e.find("(100001 characters)"), std::string::npos) << e;
}

TEST(ConfigLoader, ADirectoryIsNotAConfiguration) {
  try {
    load_config("/tmp");
    ADD_FAILURE() << "a directory was read as a configuration";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/tmp: is a directory, not a configuration file");
  }
}

// Issue 22 item 1: the field table interleaved collision: and reference:, so the dump had
// each of them twice and a reader keeping the last section lost check_all and keep_curves.
TEST(ConfigLoader, DumpGivesEverySectionOnce) {
  PlannerConfig c;
  c.collision.check_all = true;
  c.reference.keep_curves = false;
  const std::string text = dump_config(c);
  for (const char* sec : {"vehicle:", "sampling:", "horizon:", "cost:", "collision:", "reference:", "fallback:"}) {
    const std::size_t first = text.find(std::string("\n") + sec);
    const std::size_t at = text.rfind(sec, 0) == 0 ? 0 : first;
    ASSERT_NE(at, std::string::npos) << sec;
    EXPECT_EQ(text.find(std::string("\n") + sec, at + 1), std::string::npos) << sec << " twice in\n" << text;
  }
  const PlannerConfig back = parse_config(text, "dump");  // now strict: a repeated section would throw
  EXPECT_TRUE(back.collision.check_all);
  EXPECT_FALSE(back.reference.keep_curves);
}

}  // namespace
}  // namespace rtplan::host
