#include "config/config_loader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace rtplan::host {
namespace {

std::string where(const std::string& name, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return name;
  return name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// Longest piece of a bad value echoed in a message [characters].
constexpr std::size_t kEchoLimit = 40;

std::string echo(const std::string& text) {
  return text.size() <= kEchoLimit ? text : text.substr(0, kEchoLimit) + "... (" + std::to_string(text.size()) + " characters)";
}

std::size_t digits(const std::string& t, std::size_t i) {
  while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
  return i;
}

/// Plain decimal notation only, [-+]DIGITS[.DIGITS][e[-+]DIGITS]: strtod would also take
/// hexadecimal floats, "inf" and leading blanks, none of which a configuration means.
bool is_decimal(const std::string& t) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  const std::size_t int_end = digits(t, i);
  std::size_t end = int_end;
  bool any = int_end > i;
  if (end < t.size() && t[end] == '.') {
    const std::size_t frac_end = digits(t, end + 1);
    any = any || frac_end > end + 1;
    end = frac_end;
  }
  if (!any) return false;
  if (end < t.size() && (t[end] == 'e' || t[end] == 'E')) {
    std::size_t e = end + 1;
    if (e < t.size() && (t[e] == '-' || t[e] == '+')) ++e;
    end = digits(t, e);
    if (end == e) return false;
  }
  return end == t.size();
}

/// What a field of this kind takes, for messages.
const char* expected(const ConfigField& f) {
  if (f.real != nullptr) return "expected a finite decimal number";
  if (f.flag != nullptr) return "expected true or false";
  return "expected a non-negative integer";
}

void set_field(const ConfigField& f, const YAML::Node& value, const std::string& name) {
  const std::string at = where(name, value) + ": " + f.key + ": ";
  if (!value.IsScalar()) throw ConfigError(at + "expected a scalar value");
  const std::string text = value.Scalar();
  try {
    if (f.real != nullptr) {
      if (!is_decimal(text)) throw std::invalid_argument(text);
      const double v = std::stod(text);
      if (!std::isfinite(v)) throw std::invalid_argument(text);
      *f.real = v;
    } else if (f.flag != nullptr) {
      // YAML 1.2's core schema: true / false only (not 1.1's yes, on, y; not 0 / 1).
      if (text != "true" && text != "false") throw std::invalid_argument(text);
      *f.flag = text == "true";
    } else {
      if (text.empty() || digits(text, 0) != text.size()) throw std::invalid_argument(text);
      const unsigned long v = std::stoul(text);
      if (v > 1000000UL) throw std::invalid_argument(text);
      *f.count = static_cast<std::uint32_t>(v);
    }
  } catch (const std::logic_error&) {
    throw ConfigError(at + expected(f) + ", got '" + echo(text) + "'");
  }
}

}  // namespace

std::vector<ConfigField> config_fields(PlannerConfig& c) {
  auto r = [](const char* key, const char* unit, double& v) { return ConfigField{key, unit, &v, nullptr}; };
  auto n = [](const char* key, std::uint32_t& v) { return ConfigField{key, "-", nullptr, &v}; };
  auto b = [](const char* key, bool& v) { return ConfigField{key, "-", nullptr, nullptr, &v}; };
  return {
      r("vehicle.length", "m", c.vehicle.length), r("vehicle.width", "m", c.vehicle.width),
      r("vehicle.wheelbase", "m", c.vehicle.wheelbase),
      r("vehicle.max_steering_angle", "rad", c.vehicle.max_steering_angle),
      r("vehicle.a_max", "m/s^2", c.vehicle.a_max), r("vehicle.a_min", "m/s^2", c.vehicle.a_min),
      r("vehicle.v_switch", "m/s", c.vehicle.v_switch), r("vehicle.v_max", "m/s", c.vehicle.v_max),
      r("vehicle.kappa_dot_max", "1/(m s)", c.vehicle.kappa_dot_max), r("vehicle.a_lat_max", "m/s^2", c.vehicle.a_lat_max),
      r("vehicle.friction_max", "m/s^2", c.vehicle.friction_max),
      r("sampling.t_min", "s", c.sampling.t_min), r("sampling.t_max", "s", c.sampling.t_max),
      n("sampling.t_count", c.sampling.t_count), r("sampling.d_min", "m", c.sampling.d_min),
      r("sampling.d_max", "m", c.sampling.d_max), n("sampling.d_count", c.sampling.d_count),
      r("sampling.v_min", "m/s", c.sampling.v_min), r("sampling.v_max", "m/s", c.sampling.v_max),
      n("sampling.v_count", c.sampling.v_count), r("sampling.low_speed", "m/s", c.sampling.low_speed),
      r("sampling.refine_width", "m", c.sampling.refine_width),
      r("sampling.refine_speed", "m/s", c.sampling.refine_speed),
      n("horizon.steps", c.horizon.steps),
      r("horizon.dt", "s", c.horizon.dt), r("cost.w_ref", "1/m^2", c.cost.w_ref),
      r("cost.w_vel", "-", c.cost.w_vel), r("cost.w_lat_acc", "-", c.cost.w_lat_acc),
      r("cost.w_lon_acc", "-", c.cost.w_lon_acc), r("cost.w_lon_jerk", "-", c.cost.w_lon_jerk),
      r("cost.w_lat_jerk", "-", c.cost.w_lat_jerk), n("cost.velocity_exponent", c.cost.velocity_exponent),
      r("cost.desired_speed", "m/s", c.cost.desired_speed), r("cost.w_prox", "1/m^2", c.cost.w_prox),
      r("cost.w_target", "1/m^2", c.cost.w_target), r("cost.w_goal", "1/m^2", c.cost.w_goal), r("cost.w_goal_miss", "-", c.cost.w_goal_miss),
      r("cost.w_goal_hold", "1/m^2", c.cost.w_goal_hold),
      r("cost.w_goal_stay", "-", c.cost.w_goal_stay),
      r("cost.goal_speed_time", "s", c.cost.goal_speed_time), r("cost.goal_heading_margin", "rad", c.cost.goal_heading_margin),
      r("cost.prox_distance", "m", c.cost.prox_distance), b("collision.check_all", c.collision.check_all), b("collision.prune", c.collision.prune),
      r("collision.road_tolerance", "m", c.collision.road_tolerance),
      b("reference.keep_curves", c.reference.keep_curves), r("reference.ds", "m", c.reference.ds),
      r("reference.min_point_distance", "m", c.reference.min_point_distance),
      r("reference.smoothing_length", "m", c.reference.smoothing_length),
      r("reference.kappa_max", "1/m", c.reference.kappa_max),
      r("reference.projection_width", "m", c.reference.projection_width),
      b("reference.fit_road", c.reference.fit_road), r("reference.fit_margin", "m", c.reference.fit_margin),
      r("reference.fit_max_shift", "m", c.reference.fit_max_shift),
      r("reference.fit_slope", "m/m", c.reference.fit_slope),
      r("fallback.comfort_decel", "m/s^2", c.fallback.comfort_decel), n("fallback.levels", c.fallback.levels),
      r("fallback.settle_time", "s", c.fallback.settle_time),
      b("pursuit.enabled", c.pursuit.enabled), r("pursuit.stop_speed", "m/s", c.pursuit.stop_speed),
      r("pursuit.stop_decel", "m/s^2", c.pursuit.stop_decel), r("pursuit.stop_time_fraction", "-", c.pursuit.stop_time_fraction),
      r("pursuit.approach_distance", "m", c.pursuit.approach_distance),
      r("pursuit.approach_time", "s", c.pursuit.approach_time),
      r("pursuit.lateral_distance", "m", c.pursuit.lateral_distance),
      r("pursuit.lateral_fraction", "-", c.pursuit.lateral_fraction),
      r("pursuit.min_cruise", "m/s", c.pursuit.min_cruise),
      r("pursuit.arrival_band", "-", c.pursuit.arrival_band), r("pursuit.speed_margin", "m/s", c.pursuit.speed_margin),
      r("pursuit.timing_horizon", "s", c.pursuit.timing_horizon),
      r("rules.speed_margin", "m/s", c.rules.speed_margin), r("rules.limit_decel", "m/s^2", c.rules.limit_decel),
      r("rules.stop_gap", "m", c.rules.stop_gap), r("rules.stop_decel_max", "m/s^2", c.rules.stop_decel_max),
      b("rules.exceed_limit_to_avoid_collision", c.rules.exceed_limit_to_avoid_collision),
      b("rules.break_to_avoid_collision", c.rules.break_to_avoid_collision),
      b("budget.enabled", c.budget.enabled), n("budget.evaluations", c.budget.evaluations), n("budget.checks", c.budget.checks),
  };
}

namespace {

/// A mapping key as text; a key that is not a scalar ({a: 1}: 2, [x]: 3) is an error at it.
std::string key_text(const YAML::Node& key, const std::string& name, const std::string& inside) {
  if (!key.IsScalar()) throw ConfigError(where(name, key) + ": " + inside + "a key must be a plain name");
  return key.Scalar();
}

/// Parses the first YAML document of `text`.
YAML::Node load_first_document(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp says "bad file" for this.
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": invalid YAML: nested deeper than " + std::to_string(e.depth()) +
                      " levels (a configuration is sections of keys)");
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": invalid YAML: " + e.msg);
  }
}

/// Whether `text` has content (a line that is neither blank, a comment nor a document
/// marker). A second document is an error: a reader that ignored it would silently drop
/// its settings. Found by its marker, a line that starts with "---" or "..." after content
/// (YAML::LoadAll, which would count documents, loops forever on some malformed input).
bool one_document_has_content(const std::string& text, const std::string& name) {
  bool content = false, ended = false;
  std::size_t line = 0;
  for (std::size_t at = 0; at < text.size(); ++line) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string l = text.substr(at, end - at);
    at = end + 1;
    const bool marker = (l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0) &&
                        (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    const std::size_t first = l.find_first_not_of(" \t\r");
    const bool blank = first == std::string::npos || l[first] == '#';
    if (marker && l[0] == '.') {
      ended = content;
      continue;
    }
    if ((marker && content) || (ended && !blank))
      throw ConfigError(name + ":" + std::to_string(line + 1) + ":1: a second YAML document; a configuration is one document");
    if (!marker && !blank) content = true;
  }
  return content;
}

/// Records `what` at `at`; a second occurrence is an error naming both places (yaml-cpp
/// keeps duplicate keys, and "the last one wins" would hide a typo or a merge mistake).
void first_time(std::map<std::string, std::string>& seen, const std::string& what, const std::string& at,
                const char* kind) {
  const auto [it, fresh] = seen.emplace(what, at);
  if (!fresh) throw ConfigError(at + ": " + what + ": " + kind + " given twice (first at " + it->second + ")");
}

}  // namespace

PlannerConfig parse_config(const std::string& text, const std::string& name) {
  PlannerConfig config;
  std::map<std::string, ConfigField> fields;
  for (ConfigField& f : config_fields(config)) fields.emplace(f.key, f);
  const YAML::Node root = load_first_document(text, name);
  const bool content = one_document_has_content(text, name);
  if (root.IsNull()) {
    // An empty file (or only comments) means the defaults; content that yaml-cpp reads as
    // nothing (an unterminated quote, found by the fuzzer) is not an empty file.
    if (content) throw ConfigError(name + ":1:1: invalid YAML: the content does not read as a mapping");
    return config;
  }
  if (!root.IsMap()) throw ConfigError(where(name, root) + ": the configuration must be a mapping of sections");
  std::map<std::string, std::string> seen;  // section or key -> where it was first given
  for (const auto& section : root) {
    const std::string sec = key_text(section.first, name, "");
    if (!section.second.IsMap())
      throw ConfigError(where(name, section.first) + ": " + sec + ": expected a mapping of keys (unknown section?)");
    first_time(seen, sec, where(name, section.first), "section");
    for (const auto& item : section.second) {
      const std::string key = sec + "." + key_text(item.first, name, sec + ": ");
      const auto it = fields.find(key);
      if (it == fields.end()) throw ConfigError(where(name, item.first) + ": " + key + ": unknown key");
      first_time(seen, key, where(name, item.first), "key");
      set_field(it->second, item.second, name);
    }
  }
  ErrorDetail detail;
  if (validate(config, detail) != PlanStatus::Ok) throw ConfigError(name + ": " + detail.what);
  return config;
}

/// The largest configuration file read [bytes]: a planner configuration is a few KiB.
constexpr std::size_t kMaxConfigBytes = 1 << 20;

PlannerConfig load_config(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a directory, not a configuration file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  // Read at most kMaxConfigBytes (+1 to see more): /dev/zero or an endless pipe is no
  // configuration, and reading it whole ended in std::bad_alloc.
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": cannot read the configuration file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes)
    throw ConfigError(path + ": more than " + std::to_string(kMaxConfigBytes / 1024) + " KiB: not a configuration file");
  return parse_config(text, path);
}

std::string dump_config(const PlannerConfig& config) {
  PlannerConfig copy = config;
  // Each section once, its keys in table order: a reader that takes the last of two
  // equal keys (PyYAML) must see every field.
  std::vector<std::pair<std::string, std::ostringstream>> sections;
  for (const ConfigField& f : config_fields(copy)) {
    const std::string sec = f.key.substr(0, f.key.find('.'));
    auto it = std::find_if(sections.begin(), sections.end(), [&](const auto& s) { return s.first == sec; });
    if (it == sections.end()) {
      sections.emplace_back(sec, std::ostringstream());
      it = sections.end() - 1;
      it->second.precision(17);
    }
    std::ostringstream& out = it->second;
    out << "  " << f.key.substr(sec.size() + 1) << ": ";
    if (f.real != nullptr)
      out << *f.real;
    else if (f.flag != nullptr)
      out << (*f.flag ? "true" : "false");
    else
      out << *f.count;
    out << "  # [" << f.unit << "]\n";
  }
  std::string text;
  for (const auto& [sec, body] : sections) text += sec + ":\n" + body.str();
  return text;
}

}  // namespace rtplan::host
