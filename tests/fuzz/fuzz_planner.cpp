// libFuzzer target: the planner's inputs. The bytes choose a configuration, a reference
// path (a random walk, sometimes with raw non-finite values), road boundaries, obstacles
// and an ego state. Whatever they are, init and plan return a status; an outcome comes with
// a trajectory of steps + 1 finite states; for Ok and Fallback (which pass every check)
// also inside the speed range and the acceleration limits. A violation aborts, which libFuzzer reports with the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "rtplan/planner.hpp"
#include "byte_reader.hpp"

namespace {

using rtplan::fuzz::ByteReader;

rtplan::PlannerConfig make_config(ByteReader& in) {
  rtplan::PlannerConfig c;
  c.sampling.t_count = 1 + in.u8() % 5;
  c.sampling.d_count = 1 + in.u8() % 5;
  c.sampling.v_count = 1 + in.u8() % 5;
  c.sampling.t_min = in.value(0.3, 3.0);
  c.sampling.t_max = c.sampling.t_min + in.range(0.0, 3.0);
  c.sampling.d_min = -in.range(0.0, 4.0);
  c.sampling.d_max = in.range(0.0, 4.0);
  c.sampling.v_max = in.value(0.0, 40.0);
  c.horizon.steps = 1 + in.u8() % 50;
  c.horizon.dt = in.value(0.02, 0.2);
  c.reference.smoothing_length = in.range(0.0, 10.0);
  c.reference.keep_curves = (in.u8() & 1) != 0;
  c.collision.check_all = (in.u8() & 1) != 0;
  return c;
}

std::vector<rtplan::Point2> make_path(ByteReader& in) {
  std::vector<rtplan::Point2> pts;
  const std::size_t n = in.u8() % 64;
  double x = 0.0, y = 0.0, h = in.range(-3.2, 3.2);
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back({x, y});
    h += in.range(-0.4, 0.4);
    const double step = in.value(0.05, 8.0);
    x += step * std::cos(h);
    y += step * std::sin(h);
  }
  return pts;
}

std::vector<rtplan::Point2> shifted(const std::vector<rtplan::Point2>& path, double dy) {
  std::vector<rtplan::Point2> out = path;
  for (auto& p : out) p.y += dy;
  return out;
}

void make_obstacles(ByteReader& in, const std::vector<rtplan::Point2>& path, std::size_t steps,
                    std::vector<rtplan::Obstacle>& out) {
  const std::size_t k = in.u8() % 10;  // up to kMaxObstacles and a bit beyond
  for (std::size_t j = 0; j < k && !path.empty(); ++j) {
    rtplan::Obstacle o;
    o.id = static_cast<std::int32_t>(j);
    const rtplan::Point2 at = path[in.u8() % path.size()];
    o.current = {at.x + in.value(-5.0, 5.0), at.y + in.value(-5.0, 5.0), in.range(-3.2, 3.2)};
    o.speed = in.value(0.0, 20.0);
    const std::uint8_t shape = in.u8() % 3;
    o.shape.type = shape == 0 ? rtplan::ShapeType::Rectangle : (shape == 1 ? rtplan::ShapeType::Circle : rtplan::ShapeType::Polygon);
    o.shape.length = in.value(0.1, 8.0);
    o.shape.width = in.value(0.1, 3.0);
    o.shape.radius = in.value(0.1, 3.0);
    const std::size_t verts = in.u8() % 10;
    for (std::size_t v = 0; v < verts && v < rtplan::kMaxPolygonVertices; ++v)
      o.shape.vertices.push_back({in.value(-3.0, 3.0), in.value(-3.0, 3.0)});
    if (in.u8() & 1)
      for (std::size_t i = 0; i <= steps && i < rtplan::kMaxPoints; ++i)
        o.prediction.push_back({o.current.x + 0.1 * static_cast<double>(i) * o.speed, o.current.y, o.current.theta});
    o.first_step = in.u8() % 8;
    o.last_step = static_cast<std::uint8_t>(o.first_step + in.u8());
    out.push_back(o);
  }
}

/// Reports a broken invariant with the values involved, then aborts (libFuzzer keeps the input).
[[noreturn]] void broken(const char* what, std::size_t step, double value) {
  std::fprintf(stderr, "fuzz_planner: %s at step %zu (value %.17g)\n", what, step, value);
  std::abort();
}

void check_outcome(const rtplan::Planner& planner, const rtplan::PlannerConfig& c, rtplan::PlanStatus st,
                   const rtplan::PlannerOutput& out) {
  if (!rtplan::is_outcome(st)) return;
  if (out.trajectory.size() != c.horizon.steps + 1) broken("trajectory size != steps + 1", 0, static_cast<double>(out.trajectory.size()));
  const rtplan::FeasibilityLimits& lim = planner.limits();
  for (std::size_t i = 0; i < out.trajectory.size(); ++i) {
    const rtplan::TrajectoryPoint& p = out.trajectory[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) || !std::isfinite(p.v) ||
        !std::isfinite(p.a) || !std::isfinite(p.kappa))
      broken("a state is not finite", i, p.x + p.y + p.theta + p.v + p.a + p.kappa);
    // Emergency is the documented exception: its braking trajectory violates a check (the
    // rejection counts say which), so only finiteness is required of it.
    if (st == rtplan::PlanStatus::Emergency) continue;
    if (p.v < -1e-9 || p.v > lim.v_max * (1.0 + 1e-9)) {
      std::fprintf(stderr, "status %s, v0 %.17g a0 %.17g\n", rtplan::to_string(st), out.trajectory[0].v, out.trajectory[0].a);
      broken("speed outside [0, v_max]", i, p.v);
    }
    if (i > 0 && (p.a < lim.a_min - 1e-9 || p.a > lim.a_max + 1e-9)) broken("acceleration outside [a_min, a_max]", i, p.a);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rtplan::Planner planner;  // 1.4 MB: not on the stack
  static rtplan::PlannerOutput out;
  ByteReader in{data, size};
  const rtplan::PlannerConfig config = make_config(in);
  const std::vector<rtplan::Point2> path = make_path(in);
  const std::uint8_t road = in.u8() % 3;
  const double half = in.range(0.5, 6.0);
  const std::vector<rtplan::Point2> left = road == 0 ? std::vector<rtplan::Point2>{} : shifted(path, half);
  const std::vector<rtplan::Point2> right = road == 0 ? std::vector<rtplan::Point2>{} : shifted(path, -half);
  if (planner.init(config, path, left, right) != rtplan::PlanStatus::Ok) return 0;
  std::vector<rtplan::Obstacle> obstacles;
  make_obstacles(in, path, config.horizon.steps, obstacles);
  for (int cycle = 0; cycle < 2; ++cycle) {
    rtplan::PlannerInput input;
    const rtplan::Point2 at = path[in.u8() % path.size()];
    input.ego = {at.x + in.value(-2.0, 2.0), at.y + in.value(-2.0, 2.0), in.value(-3.2, 3.2), in.value(0.0, 30.0),
                 in.value(-5.0, 3.0), in.value(-0.2, 0.2)};
    input.desired_speed = in.value(-1.0, 30.0);
    input.lateral_target = in.value(-3.0, 3.0);
    if (in.u8() & 1) input.target = rtplan::LongitudinalTarget{in.value(0.0, 200.0), in.range(0.0, 3.0), in.range(0.0, 6.0), in.value(0.0, 20.0)};
    input.obstacles = obstacles;
    const rtplan::PlanStatus st = planner.plan(input, out);
    if (st != out.status) broken("returned status differs from out.status", 0, static_cast<double>(st));
    check_outcome(planner, config, st, out);
  }
  return 0;
}
