#include "config/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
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

void set_field(const ConfigField& f, const YAML::Node& value, const std::string& name) {
  const std::string at = where(name, value) + ": " + f.key + ": ";
  if (!value.IsScalar()) throw ConfigError(at + "expected a scalar value");
  const std::string text = value.Scalar();
  std::size_t used = 0;
  try {
    if (f.real != nullptr) {
      const double v = std::stod(text, &used);
      if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
      *f.real = v;
    } else {
      if (!text.empty() && text[0] == '-') throw std::invalid_argument(text);
      const unsigned long v = std::stoul(text, &used);
      if (used != text.size() || v > 1000000UL) throw std::invalid_argument(text);
      *f.count = static_cast<std::uint32_t>(v);
    }
  } catch (const std::logic_error&) {
    throw ConfigError(at + (f.real != nullptr ? "expected a finite number" : "expected a non-negative integer") +
                      ", got '" + text + "'");
  }
}

}  // namespace

std::vector<ConfigField> config_fields(PlannerConfig& c) {
  auto r = [](const char* key, const char* unit, double& v) { return ConfigField{key, unit, &v, nullptr}; };
  auto n = [](const char* key, std::uint32_t& v) { return ConfigField{key, "-", nullptr, &v}; };
  return {
      r("vehicle.length", "m", c.vehicle.length), r("vehicle.width", "m", c.vehicle.width),
      r("vehicle.wheelbase", "m", c.vehicle.wheelbase),
      r("vehicle.max_steering_angle", "rad", c.vehicle.max_steering_angle),
      r("vehicle.a_max", "m/s^2", c.vehicle.a_max), r("vehicle.a_min", "m/s^2", c.vehicle.a_min),
      r("vehicle.v_switch", "m/s", c.vehicle.v_switch), r("vehicle.v_max", "m/s", c.vehicle.v_max),
      r("vehicle.kappa_dot_max", "1/(m s)", c.vehicle.kappa_dot_max), r("vehicle.a_lat_max", "m/s^2", c.vehicle.a_lat_max),
      r("sampling.t_min", "s", c.sampling.t_min), r("sampling.t_max", "s", c.sampling.t_max),
      n("sampling.t_count", c.sampling.t_count), r("sampling.d_min", "m", c.sampling.d_min),
      r("sampling.d_max", "m", c.sampling.d_max), n("sampling.d_count", c.sampling.d_count),
      r("sampling.v_min", "m/s", c.sampling.v_min), r("sampling.v_max", "m/s", c.sampling.v_max),
      n("sampling.v_count", c.sampling.v_count), r("sampling.low_speed", "m/s", c.sampling.low_speed),
      n("horizon.steps", c.horizon.steps),
      r("horizon.dt", "s", c.horizon.dt), r("cost.w_ref", "1/m^2", c.cost.w_ref),
      r("cost.w_vel", "-", c.cost.w_vel), r("cost.w_lat_acc", "-", c.cost.w_lat_acc),
      r("cost.w_lon_acc", "-", c.cost.w_lon_acc), r("cost.w_lon_jerk", "-", c.cost.w_lon_jerk),
      r("cost.w_lat_jerk", "-", c.cost.w_lat_jerk), n("cost.velocity_exponent", c.cost.velocity_exponent),
      r("cost.desired_speed", "m/s", c.cost.desired_speed), r("cost.w_prox", "1/m^2", c.cost.w_prox),
      r("cost.w_target", "1/m^2", c.cost.w_target),
      r("cost.prox_distance", "m", c.cost.prox_distance), n("collision.check_all", c.collision.check_all),
      n("reference.keep_curves", c.reference.keep_curves),
      r("collision.road_tolerance", "m", c.collision.road_tolerance), r("reference.ds", "m", c.reference.ds),
      r("reference.min_point_distance", "m", c.reference.min_point_distance),
      r("reference.smoothing_length", "m", c.reference.smoothing_length),
      r("reference.kappa_max", "1/m", c.reference.kappa_max),
      r("reference.projection_width", "m", c.reference.projection_width),
      r("fallback.comfort_decel", "m/s^2", c.fallback.comfort_decel), n("fallback.levels", c.fallback.levels),
      r("fallback.settle_time", "s", c.fallback.settle_time),
  };
}

namespace {

/// A mapping key as text; a key that is not a scalar ({a: 1}: 2, [x]: 3) is an error at it.
std::string key_text(const YAML::Node& key, const std::string& name, const std::string& inside) {
  if (!key.IsScalar()) throw ConfigError(where(name, key) + ": " + inside + "a key must be a plain name");
  return key.Scalar();
}

}  // namespace

PlannerConfig parse_config(const std::string& text, const std::string& name) {
  PlannerConfig config;
  std::map<std::string, ConfigField> fields;
  for (ConfigField& f : config_fields(config)) fields.emplace(f.key, f);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": invalid YAML: " + e.msg);
  }
  if (root.IsNull()) return config;  // an empty file means the defaults
  if (!root.IsMap()) throw ConfigError(where(name, root) + ": the configuration must be a mapping of sections");
  for (const auto& section : root) {
    const std::string sec = key_text(section.first, name, "");
    if (!section.second.IsMap())
      throw ConfigError(where(name, section.first) + ": " + sec + ": expected a mapping of keys (unknown section?)");
    for (const auto& item : section.second) {
      const std::string key = sec + "." + key_text(item.first, name, sec + ": ");
      const auto it = fields.find(key);
      if (it == fields.end()) throw ConfigError(where(name, item.first) + ": " + key + ": unknown key");
      set_field(it->second, item.second, name);
    }
  }
  ErrorDetail detail;
  if (validate(config, detail) != PlanStatus::Ok) throw ConfigError(name + ": " + detail.what);
  return config;
}

PlannerConfig load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_config(ss.str(), path);
}

std::string dump_config(const PlannerConfig& config) {
  PlannerConfig copy = config;
  std::ostringstream out;
  out.precision(17);
  std::string section;
  for (const ConfigField& f : config_fields(copy)) {
    const std::string sec = f.key.substr(0, f.key.find('.'));
    if (sec != section) {
      out << sec << ":\n";
      section = sec;
    }
    out << "  " << f.key.substr(sec.size() + 1) << ": ";
    if (f.real != nullptr) out << *f.real; else out << *f.count;
    out << "  # [" << f.unit << "]\n";
  }
  return out.str();
}

}  // namespace rtplan::host
