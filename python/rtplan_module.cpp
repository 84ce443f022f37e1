// Python bindings: `import rtplan`. The planner, its configuration (the same field names
// and units as the YAML and the C++ aggregates), the CommonRoad loader and the closed loop.
// Errors become Python exceptions with the core's message; the GIL is released while
// planning; a plan call converts its inputs into buffers owned by the Planner object and
// allocates only the result arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <array>
#include <memory>
#include <mutex>
#include <string>

#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"
#include "config/config_loader.hpp"
#include "io/plan_io.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/version.hpp"
#include "sim/closed_loop.hpp"
#include "sim/multi_agent.hpp"
#include "sim/results.hpp"

namespace py = pybind11;
using namespace rtplan;

namespace {

/// The configuration as one object with a section per C++ aggregate: config.sampling.t_min.
struct ConfigObject {
  std::shared_ptr<PlannerConfig> c = std::make_shared<PlannerConfig>();
};

/// One section of a ConfigObject (sampling, cost, ...), reading and writing through the field table.
struct ConfigSectionObject {
  std::shared_ptr<PlannerConfig> c;
  std::string name;
  host::ConfigField field(const std::string& attr) const {
    for (const host::ConfigField& f : host::config_fields(*c))
      if (f.key == name + "." + attr) return f;
    throw py::attribute_error("PlannerConfig." + name + " has no field '" + attr + "'");
  }
};

py::object section_get(const ConfigSectionObject& s, const std::string& attr) {
  const host::ConfigField f = s.field(attr);
  if (f.real) return py::float_(*f.real);
  if (f.flag) return py::bool_(*f.flag);
  return py::int_(*f.count);
}

void section_set(ConfigSectionObject& s, const std::string& attr, const py::object& value) {
  const host::ConfigField f = s.field(attr);
  if (f.real) {
    *f.real = value.cast<double>();
  } else if (f.flag) {
    // A switch takes True / False only: 2 or "yes" would be a guess at what was meant.
    if (!py::isinstance<py::bool_>(value)) throw py::type_error(s.name + "." + attr + " is a switch: True or False");
    *f.flag = value.cast<bool>();
  } else {
    const long long v = value.cast<long long>();
    if (v < 0 || v > 0xffffffffLL) throw py::value_error(s.name + "." + attr + " must be a count in [0, 2^32)");
    *f.count = static_cast<std::uint32_t>(v);
  }
}

std::vector<Point2> to_points(const py::object& obj, const char* what) {
  std::vector<Point2> out;
  if (obj.is_none()) return out;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(what) + " must be an (N, 2) array of x, y [m]");
  const auto r = a.unchecked<2>();
  out.reserve(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.push_back({r(i, 0), r(i, 1)});
  return out;
}

/// Points as an (N, 2) array of x, y [m].
py::array_t<double> points_array(std::span<const Point2> p) {
  py::array_t<double> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = p[i].x;
    w(static_cast<py::ssize_t>(i), 1) = p[i].y;
  }
  return a;
}

/// The planner with the buffers of its inputs (no allocation per call for them).
class PyPlanner {
public:
  PyPlanner(const ConfigObject& config, const py::object& path, const py::object& left, const py::object& right)
      : config_(*config.c), path_(to_points(path, "reference_path")), left_(to_points(left, "left")),
        right_(to_points(right, "right")) {
    const PlanStatus st = planner_->init(config_, path_, left_, right_);
    char what[256];
    if (st != PlanStatus::Ok)
      throw py::value_error(std::string("init: ") + to_string(st) + ": " + describe(planner_->last_error(), what, sizeof what));
  }

  py::dict plan(const py::object& state, const py::object& obstacles, const py::object& desired_speed, double lateral_target,
                const py::object& target, const py::object& goal, bool candidates, const py::object& speed_limits,
                const py::object& stop_lines);

private:
  TrafficRules to_rules(const py::object& speed_limits, const py::object& stop_lines);
  void set_obstacles(const py::object& obstacles);
  GoalRegion to_goal(const py::object& goal);

  PlannerConfig config_;
  std::vector<Point2> path_, left_, right_;
  std::unique_ptr<Planner> planner_ = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out_ = std::make_unique<PlannerOutput>();
  std::array<Obstacle, kMaxObstacles> obstacles_{};
  std::vector<GoalSlice> goal_slices_;  ///< the slices of the last plan's goal region
  std::vector<SpeedLimit> limits_;      ///< the last plan's speed limits
  std::vector<StopLine> lines_;         ///< the last plan's stop lines
  std::size_t obstacle_count_ = 0;
  /// One plan() at a time on this object: plan() releases the GIL while it plans, and a
  /// second thread would otherwise overwrite the obstacles and the output in use.
  std::mutex mutex_;
};

GoalRegion PyPlanner::to_goal(const py::object& goal) {
  GoalRegion g;
  goal_slices_.clear();
  if (goal.is_none()) return g;
  if (!py::isinstance<py::dict>(goal))
    throw py::value_error("goal must be a dict: slices (N, 2) [d_lo, d_hi] [m], s0, ds [m], optional t_lo, t_hi [s] "
                          "(both or neither: without, any time counts), v_lo, v_hi [m/s], heading (lo, hi) [rad]");
  const py::dict d = goal.cast<py::dict>();
  for (const char* k : {"slices", "s0", "ds"})
    if (!d.contains(k)) throw py::value_error(std::string("goal lacks '") + k + "'");
  if (d.contains("t_lo") != d.contains("t_hi")) throw py::value_error("goal has one of 't_lo' and 't_hi': give both or neither");
  g.has_time = d.contains("t_lo");
  for (const Point2& p : to_points(d["slices"], "goal.slices")) goal_slices_.push_back({p.x, p.y});
  g.slices = goal_slices_;
  g.s0 = d["s0"].cast<double>();
  g.ds = d["ds"].cast<double>();
  if (g.has_time) {
    g.t_lo = d["t_lo"].cast<double>();
    g.t_hi = d["t_hi"].cast<double>();
  }
  if (d.contains("v_lo")) g.v_lo = d["v_lo"].cast<double>();
  if (d.contains("v_hi")) g.v_hi = d["v_hi"].cast<double>();
  if (d.contains("heading")) {
    const auto h = d["heading"].cast<std::vector<double>>();
    if (h.size() != 2) throw py::value_error("goal.heading must be (lo, hi) [rad]");
    g.has_heading = true;
    g.heading = {h[0], h[1]};
  }
  return g;
}

EgoState to_state(const py::object& s) {
  constexpr const char* kForm = "state must be (x, y, theta, v[, a[, kappa]]) or a dict";
  // pybind's own cast error says only "Unable to cast Python instance to C++ type".
  const std::string given = py::str(py::type::of(s).attr("__name__"));
  if (py::isinstance<py::dict>(s)) {
    const py::dict d = s.cast<py::dict>();
    auto get = [&](const char* k, double def) {
      if (!d.contains(k)) return def;
      try {
        return d[k].cast<double>();
      } catch (const py::cast_error&) {
        throw py::value_error(std::string("state['") + k + "'] is not a number");
      }
    };
    for (const char* k : {"x", "y", "theta", "v"})
      if (!d.contains(k)) throw py::value_error(std::string("state lacks '") + k + "'");
    return {get("x", 0), get("y", 0), get("theta", 0), get("v", 0), get("a", 0.0), get("kappa", 0.0)};
  }
  // A str is a sequence too, of one-character strings: named as what it is, not cast.
  if (py::isinstance<py::str>(s)) throw py::value_error(std::string(kForm) + ", not " + given);
  std::vector<double> v;
  try {
    v = s.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(kForm) + ", not " + given);
  }
  if (v.size() < 4 || v.size() > 6) throw py::value_error(kForm);
  return {v[0], v[1], v[2], v[3], v.size() > 4 ? v[4] : 0.0, v.size() > 5 ? v[5] : 0.0};
}

}  // namespace


namespace {

py::array trajectory_array(const Trajectory& t) {
  static const char* kFields[] = {"t", "x", "y", "theta", "v", "a", "kappa", "s", "d"};
  py::list names, formats;
  for (const char* f : kFields) {
    names.append(f);
    formats.append("f8");
  }
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  const py::dtype dt = py::dtype::from_args(spec);
  py::array a(dt, std::vector<py::ssize_t>{static_cast<py::ssize_t>(t.size())});
  auto* out = static_cast<double*>(a.mutable_data());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const TrajectoryPoint& p = t[i];
    const double v[9] = {p.t, p.x, p.y, p.theta, p.v, p.a, p.kappa, p.s, p.d};
    for (int k = 0; k < 9; ++k) out[9 * i + k] = v[k];
  }
  return a;
}

py::dict cost_dict(const CostTerms& c) {
  py::dict d;
  d["ref"] = c.ref;
  d["vel"] = c.vel;
  d["lat_acc"] = c.lat_acc;
  d["lon_acc"] = c.lon_acc;
  d["lon_jerk"] = c.lon_jerk;
  d["lat_jerk"] = c.lat_jerk;
  d["prox"] = c.prox;
  d["target"] = c.target;
  d["goal"] = c.goal;
  d["goal_missed"] = static_cast<double>(c.goal_missed);
  d["goal_hold"] = static_cast<double>(c.goal_hold);
  d["goal_left"] = static_cast<double>(c.goal_left);
  d["total"] = c.total;
  return d;
}

py::list obstacles_to_python(std::span<const Obstacle> obs) {
  py::list l;
  for (const Obstacle& o : obs) {
    py::dict d;
    d["id"] = o.id;
    d["length"] = o.shape.length;
    d["width"] = o.shape.width;
    d["x"] = o.current.x;
    d["y"] = o.current.y;
    d["theta"] = o.current.theta;
    d["speed"] = o.speed;
    py::array_t<double> pred({static_cast<py::ssize_t>(o.prediction.size()), py::ssize_t{3}});
    auto w = pred.mutable_unchecked<2>();
    for (std::size_t i = 0; i < o.prediction.size(); ++i) {
      w(static_cast<py::ssize_t>(i), 0) = o.prediction[i].x;
      w(static_cast<py::ssize_t>(i), 1) = o.prediction[i].y;
      w(static_cast<py::ssize_t>(i), 2) = o.prediction[i].theta;
    }
    d["prediction"] = pred;
    l.append(d);
  }
  return l;
}

/// One obstacle from a dict: x, y, theta, speed, length, width (or radius), id,
/// prediction (K, 3) of x, y, theta per step.
void to_obstacle(const py::dict& d, std::size_t index, Obstacle& o) {
  auto get = [&](const char* k, double def) { return d.contains(k) ? d[k].cast<double>() : def; };
  o = Obstacle{};
  o.id = d.contains("id") ? d["id"].cast<int>() : static_cast<int>(index);
  o.current = {get("x", std::numeric_limits<double>::quiet_NaN()), get("y", std::numeric_limits<double>::quiet_NaN()), get("theta", 0.0)};
  o.speed = get("speed", 0.0);
  if (d.contains("radius")) {
    o.shape.type = ShapeType::Circle;
    o.shape.radius = get("radius", 0.5);
  } else {
    o.shape.length = get("length", 4.5);
    o.shape.width = get("width", 1.8);
  }
  if (d.contains("prediction") && !d["prediction"].is_none()) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["prediction"]);
    if (!a || a.ndim() != 2 || a.shape(1) != 3)
      throw py::value_error("obstacles[" + std::to_string(index) + "].prediction must be a (K, 3) array of x, y, theta");
    if (static_cast<std::size_t>(a.shape(0)) > kMaxPoints)
      throw py::value_error("obstacles[" + std::to_string(index) + "].prediction is longer than kMaxPoints");
    const auto r = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) o.prediction.push_back({r(i, 0), r(i, 1), r(i, 2)});
    if (!d.contains("x") && !o.prediction.empty()) o.current = o.prediction[0];
  }
}

/// Rows of a (K, width) array, or nothing for None; a ValueError names `what` and `columns`.
/// `short_width` (if not 0) is a width also taken, its missing columns from `fill`.
template <std::size_t W>
std::vector<std::array<double, W>> rows(const py::object& o, const char* what, const char* columns,
                                        py::ssize_t short_width = 0, std::array<double, W> fill = {}) {
  std::vector<std::array<double, W>> out;
  if (o.is_none()) return out;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  const py::ssize_t width = static_cast<py::ssize_t>(W);
  if (!a || a.ndim() != 2 || (a.shape(1) != width && (short_width == 0 || a.shape(1) != short_width)))
    throw py::value_error(std::string(what) + " must be a (K, " + (short_width != 0 ? std::to_string(short_width) + " or " : "") +
                          std::to_string(W) + ") array of " + columns);
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    std::array<double, W> row = fill;
    for (py::ssize_t j = 0; j < a.shape(1); ++j) row[static_cast<std::size_t>(j)] = r(i, j);
    out.push_back(row);
  }
  return out;
}

}  // namespace

TrafficRules PyPlanner::to_rules(const py::object& speed_limits, const py::object& stop_lines) {
  limits_.clear();
  lines_.clear();
  // A limit without its band holds across the whole width.
  const SpeedLimit whole{};
  for (const auto& r : rows<5>(speed_limits, "speed_limits", "s_lo, s_hi [m], v [m/s] (, d_lo, d_hi [m])", 3,
                               {0.0, 0.0, 0.0, whole.d_lo, whole.d_hi}))
    limits_.push_back({r[0], r[1], r[2], r[3], r[4]});
  for (const auto& r : rows<3>(stop_lines, "stop_lines", "s [m], t_lo, t_hi [s from now]")) lines_.push_back({r[0], r[1], r[2]});
  return {limits_, lines_};
}

void PyPlanner::set_obstacles(const py::object& obstacles) {
  obstacle_count_ = 0;
  if (obstacles.is_none()) return;
  const py::list l = obstacles.cast<py::list>();
  if (l.size() > kMaxObstacles)
    throw py::value_error("more than kMaxObstacles (" + std::to_string(kMaxObstacles) + ") obstacles");
  for (std::size_t i = 0; i < l.size(); ++i) to_obstacle(l[i].cast<py::dict>(), i, obstacles_[obstacle_count_++]);
}

py::dict PyPlanner::plan(const py::object& state, const py::object& obstacles, const py::object& desired_speed, double lateral_target,
                         const py::object& target, const py::object& goal, bool candidates, const py::object& speed_limits,
                         const py::object& stop_lines) {
  // Wait for the object without the GIL: the thread that holds it needs the GIL to finish.
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  {
    py::gil_scoped_release release;
    lock.lock();
  }
  PlannerInput in;
  in.ego = to_state(state);
  if (!desired_speed.is_none()) in.desired_speed = desired_speed.cast<double>();  // None: config.cost.desired_speed
  in.lateral_target = lateral_target;
  if (!target.is_none()) {
    const auto t = target.cast<std::vector<double>>();
    if (t.size() != 4) throw py::value_error("target must be (s, t_lo, t_hi, v)");
    in.target = LongitudinalTarget{t[0], t[1], t[2], t[3]};
  }
  in.goal = to_goal(goal);
  in.rules = to_rules(speed_limits, stop_lines);  // the core validates them (InvalidInput names what is wrong)
  set_obstacles(obstacles);
  in.obstacles = {obstacles_.data(), obstacle_count_};
  PlanStatus st;
  {
    py::gil_scoped_release release;  // planning touches no Python object
    st = planner_->plan(in, *out_);
  }
  char what[256];
  if (!is_outcome(st)) throw py::value_error(std::string("plan: ") + to_string(st) + ": " + describe(out_->error, what, sizeof what));
  py::dict r;
  r["status"] = st;
  r["trajectory"] = trajectory_array(out_->trajectory);
  r["cost"] = cost_dict(out_->cost);
  py::dict rej;
  for (std::size_t k = 1; k < out_->rejections.size(); ++k)
    rej[to_string(static_cast<RejectReason>(k))] = out_->rejections[k];
  r["rejections"] = rej;
  r["selected"] = out_->selected;
  r["candidate_count"] = out_->candidate_count;
  r["feasible_count"] = out_->feasible_count;
  r["collision_checks"] = out_->collision_checks;
  r["rules_broken"] = out_->rules_broken;
  r["stop_lines_passed"] = out_->stop_lines_passed;
  // What the cycle drove with: the goal's (config.pursuit) or the arguments.
  const Pursuit& p = out_->pursuit;
  r["pursuit"] = py::dict(py::arg("desired_speed") = p.desired_speed, py::arg("lateral_target") = p.lateral_target,
                          py::arg("target") = !p.target ? py::object(py::none())
                                                        : py::object(py::make_tuple(p.target->s, p.target->t_lo,
                                                                                    p.target->t_hi, p.target->v)));
  if (candidates) {
    const auto n = static_cast<py::ssize_t>(out_->candidates.size());
    py::array_t<double> xy({n, static_cast<py::ssize_t>(config_.horizon.steps + 1), py::ssize_t{2}});
    py::array_t<double> cost(n);
    py::list reason;
    auto w = xy.mutable_unchecked<3>();
    auto c = cost.mutable_unchecked<1>();
    Trajectory t;
    for (py::ssize_t i = 0; i < n; ++i) {
      planner_->candidate_trajectory(static_cast<std::size_t>(i), t);
      for (std::size_t j = 0; j < t.size(); ++j) {
        w(i, static_cast<py::ssize_t>(j), 0) = t[j].x;
        w(i, static_cast<py::ssize_t>(j), 1) = t[j].y;
      }
      c(i) = out_->candidates[static_cast<std::size_t>(i)].cost.total;
      reason.append(to_string(out_->candidates[static_cast<std::size_t>(i)].reason));
    }
    py::dict cd;
    cd["xy"] = xy;
    cd["cost"] = cost;
    cd["reason"] = reason;
    r["candidates"] = cd;
  }
  return r;
}

namespace {

/// The scenario at `path`; a LoadError becomes a ValueError with its message.
commonroad::Scenario load_or_raise(const std::string& path) {
  try {
    return commonroad::load_scenario(path);
  } catch (const commonroad::LoadError& e) {
    throw py::value_error(e.what());
  }
}

py::dict load_commonroad(const std::string& path) {
  const commonroad::Scenario sc = load_or_raise(path);
  py::dict d;
  d["name"] = sc.name;
  d["benchmark_id"] = sc.benchmark_id;
  d["version"] = sc.version;
  d["dt"] = sc.dt;
  py::list lanelets;
  for (const auto& [id, l] : sc.lanelets) {
    py::dict ld;
    ld["id"] = id;
    ld["left"] = points_array(l.left);
    ld["right"] = points_array(l.right);
    ld["successors"] = l.successors;
    lanelets.append(ld);
  }
  d["lanelets"] = lanelets;
  py::list obstacles;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    py::dict od;
    od["id"] = o.id;
    od["dynamic"] = o.dynamic;
    od["type"] = o.type;
    od["initial"] = py::make_tuple(o.initial.step, o.initial.x, o.initial.y, o.initial.theta, o.initial.v);
    od["trajectory_length"] = o.trajectory.size();
    obstacles.append(od);
  }
  d["obstacles"] = obstacles;
  py::list problems;
  for (const commonroad::PlanningProblem& p : sc.problems) {
    py::dict pd;
    pd["id"] = p.id;
    pd["initial"] = py::make_tuple(p.initial.x, p.initial.y, p.initial.theta, p.initial.v, p.initial.a);
    pd["goal_count"] = p.goals.size();
    problems.append(pd);
  }
  d["planning_problems"] = problems;
  return d;
}

py::dict route(const std::string& path, std::size_t problem) {
  const commonroad::Scenario sc = load_or_raise(path);
  if (problem >= sc.problems.size()) throw py::value_error(path + ": no planning problem " + std::to_string(problem));
  commonroad::Route r;
  try {
    r = commonroad::find_route(sc, sc.problems[problem]);
  } catch (const std::runtime_error& e) {
    throw py::value_error(path + ": route: " + e.what());
  }
  py::dict d;
  d["lanelets"] = r.lanelets;
  d["reference_path"] = points_array(r.reference);
  d["left"] = points_array(r.left);
  d["right"] = points_array(r.right);
  return d;
}

/// `agents` of sim.run: None (recorded traffic), "all", a count, or a list of obstacle ids.
std::optional<sim::AgentSelection> agent_selection(const py::object& agents) {
  if (agents.is_none()) return std::nullopt;
  sim::AgentSelection sel;
  if (py::isinstance<py::str>(agents)) {
    if (agents.cast<std::string>() != "all") throw py::value_error("agents: 'all', a count or a list of obstacle ids");
  } else if (py::isinstance<py::int_>(agents) && !py::isinstance<py::bool_>(agents)) {
    const long long n = agents.cast<long long>();
    if (n < 0) throw py::value_error("agents: a count must not be negative");
    sel.kind = sim::AgentSelection::Kind::Nearest;
    sel.count = static_cast<std::size_t>(n);
  } else {
    sel.kind = sim::AgentSelection::Kind::Ids;
    for (const py::handle id : agents) sel.ids.push_back(id.cast<int>());
  }
  return sel;
}

py::object run_sim(const std::string& path, const py::object& config, const py::object& agents) {
  sim::SimOptions opt;
  if (!config.is_none()) opt.config = *config.cast<const ConfigObject&>().c;
  opt.agents = agent_selection(agents);
  const commonroad::Scenario sc = load_or_raise(path);
  std::vector<sim::SimResult> results;
  {
    py::gil_scoped_release release;
    // The code `rtplan sim` runs: in lockstep with the agents when there are any.
    for (std::size_t i = 0; i < sc.problems.size(); ++i)
      results.push_back(opt.agents ? sim::run_multi_agent(sc, i, opt).ego : sim::run_closed_loop(sc, i, opt));
  }
  return py::module_::import("json").attr("loads")(sim::summary_json(results));
}

/// summary.json and summary.csv of `rows` (dicts with summary.json's fields), written by the
/// code that writes `rtplan sim`'s: a campaign's files are the same as a batch's.
py::tuple summary_text(const py::list& rows) {
  const std::string text = py::module_::import("json").attr("dumps")(rows).cast<std::string>();
  std::vector<sim::SimResult> results;
  try {
    results = sim::summary_from_json(text);
  } catch (const std::exception& e) {
    throw py::value_error(std::string("summary rows: ") + e.what());
  }
  return py::make_tuple(sim::summary_json(results), sim::summary_csv(results));
}

}  // namespace

// The extension behind the package `rtplan` (python/rtplan/__init__.py re-exports it).
PYBIND11_MODULE(_rtplan, m) {
  m.attr("__version__") = RTPLAN_VERSION;
  m.doc() = "rtplan: deterministic real-time Frenet trajectory planner";
  py::enum_<PlanStatus> status(m, "PlanStatus", "Outcome (>= 0) or error (< 0) of init and plan");
  for (PlanStatus s : {PlanStatus::Ok, PlanStatus::Fallback, PlanStatus::Emergency, PlanStatus::BudgetExhausted, PlanStatus::InvalidInput,
                       PlanStatus::NotInitialized, PlanStatus::InvalidConfig, PlanStatus::PathTooShort,
                       PlanStatus::PathNotFinite, PlanStatus::PathSelfIntersecting, PlanStatus::PathCurvatureTooHigh,
                       PlanStatus::PathCapacity, PlanStatus::OutsideProjectionDomain, PlanStatus::Capacity})
    status.value(to_string(s), s);

  py::class_<ConfigSectionObject>(m, "ConfigSection", "One section of PlannerConfig (field names and units as in the YAML)")
      .def("__getattr__", &section_get)
      .def("__setattr__", &section_set)
      .def("__dir__", [](const ConfigSectionObject& s) {
        py::list l;
        for (const host::ConfigField& f : host::config_fields(*s.c))
          if (f.key.rfind(s.name + ".", 0) == 0) l.append(f.key.substr(s.name.size() + 1));
        return l;
      });
  py::class_<ConfigObject>(m, "PlannerConfig", "The planner configuration: config.<section>.<field>")
      .def(py::init<>())
      .def_static("from_yaml", [](const std::string& path) {
        ConfigObject c;
        try {
          *c.c = host::load_config(path);
        } catch (const host::ConfigError& e) {
          throw py::value_error(e.what());
        }
        return c;
      }, "Loads a YAML configuration (the same file the CLI's --config reads)")
      .def("to_yaml", [](const ConfigObject& c) { return host::dump_config(*c.c); })
      .def_static("units", [] {
        PlannerConfig tmp;
        py::dict d;
        for (const host::ConfigField& f : host::config_fields(tmp)) d[py::str(f.key)] = f.unit;
        return d;
      }, "field -> unit")
      .def("validate", [](const ConfigObject& c) {
        ErrorDetail e;
        const PlanStatus st = validate(*c.c, e);
        if (st != PlanStatus::Ok) throw py::value_error(std::string(to_string(st)) + ": " + e.what);
      })
      .def("__getattr__", [](const ConfigObject& c, const std::string& section) {
        for (const host::ConfigField& f : host::config_fields(*c.c))
          if (f.key.rfind(section + ".", 0) == 0) return ConfigSectionObject{c.c, section};
        throw py::attribute_error("PlannerConfig has no section '" + section + "'");
      });

  py::class_<PyPlanner>(m, "Planner", "Planner(config, reference_path, left=None, right=None); arrays (N, 2) [m]")
      .def(py::init<const ConfigObject&, const py::object&, const py::object&, const py::object&>(), py::arg("config"),
           py::arg("reference_path"), py::arg("left") = py::none(), py::arg("right") = py::none())
      .def("plan", &PyPlanner::plan, py::arg("state"), py::arg("obstacles") = py::none(), py::arg("desired_speed") = py::none(),
           py::arg("lateral_target") = 0.0, py::arg("target") = py::none(), py::arg("goal") = py::none(),
           py::arg("candidates") = false, py::arg("speed_limits") = py::none(), py::arg("stop_lines") = py::none(),
           "Plans one cycle from state (x, y, theta, v[, a, kappa]) or a dict; returns a dict (see README). "
           "speed_limits: (K, 3) s_lo, s_hi [m], v [m/s] along the path, or (K, 5) with the band d_lo, d_hi [m] across it; stop_lines: (K, 3) s [m], t_lo, t_hi "
           "[s from now] (docs/traffic_rules.md). "
           "Thread-safe: calls on one Planner from several threads run one after the other; "
           "one Planner per thread plans in parallel.");

  m.def("default_scene", [] {
    const PlannerInput in = default_planner_input();
    py::dict d;
    d["reference_path"] = points_array(default_reference_path());
    d["left"] = points_array(default_left_boundary());
    d["right"] = points_array(default_right_boundary());
    d["state"] = py::make_tuple(in.ego.x, in.ego.y, in.ego.theta, in.ego.v, in.ego.a, in.ego.kappa);
    d["desired_speed"] = in.desired_speed ? py::object(py::float_(*in.desired_speed)) : py::object(py::none());
    return d;
  }, "The built-in default scene (the one `rtplan plan` plans)");
  m.def("default_obstacles", [](std::size_t steps, double dt) { return obstacles_to_python(default_obstacles(steps, dt)); },
        py::arg("steps") = 30, py::arg("dt") = 0.1, "The default scene's obstacles as plan() takes them");

  py::module_ cr = m.def_submodule("commonroad", "CommonRoad scenarios");
  cr.def("load", &load_commonroad, py::arg("path"), "Loads a CommonRoad XML file; a dict of its content");
  cr.def("route", &route, py::arg("path"), py::arg("problem") = 0,
         "The route of planning problem `problem`: lanelet ids, reference path and road boundaries, (N, 2) arrays [m]");
  py::module_ sim = m.def_submodule("sim", "The closed-loop simulation");
  sim.def("run", &run_sim, py::arg("path"), py::arg("config") = py::none(), py::arg("agents") = py::none(),
          "Runs every planning problem of a scenario; a list of dicts with the fields of summary.json. "
          "agents: None (recorded traffic), 'all', a count (the nearest) or a list of obstacle ids driven by "
          "planners of their own (`rtplan sim --agents`)");
  sim.def("summary_text", &summary_text, py::arg("rows"),
          "(summary.json, summary.csv) of a list of summary rows, as `rtplan sim` writes them");
}
