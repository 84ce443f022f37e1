#include "sim/cycle_record.hpp"

#include <bit>
#include <cstring>
#include <type_traits>
#include <vector>

namespace rtplan::sim {
namespace {

static_assert(std::endian::native == std::endian::little, "the cycle record is little-endian");

/// A frame's words, appended as their count and then the words themselves.
struct Frame {
  std::vector<double> w;
  void put(double v) { w.push_back(v); }
  void put(std::size_t v) { w.push_back(static_cast<double>(v)); }
  void put(int v) { w.push_back(static_cast<double>(v)); }
  void put(bool v) { w.push_back(v ? 1.0 : 0.0); }
  /// `bytes` bytes, zero-padded to whole words.
  void put_bytes(const void* p, std::size_t bytes) {
    const std::size_t at = w.size();
    w.resize(at + (bytes + 7) / 8, 0.0);
    std::memcpy(w.data() + at, p, bytes);
  }
  void put_points(std::span<const Point2> pts) {
    put(pts.size());
    for (const Point2& p : pts) put(p.x), put(p.y);
  }
  void append_to(std::string& out) const {
    const double n = static_cast<double>(w.size());
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    out.append(reinterpret_cast<const char*>(w.data()), w.size() * sizeof(double));
  }
};

void put_obstacle(Frame& f, const Obstacle& o) {
  f.put(static_cast<int>(o.id));
  f.put(static_cast<int>(o.shape.type));
  f.put(o.shape.length), f.put(o.shape.width), f.put(o.shape.radius);
  f.put(o.shape.vertices.size());
  for (const Point2& v : o.shape.vertices) f.put(v.x), f.put(v.y);
  f.put(o.prediction.size());
  for (const Pose& p : o.prediction) f.put(p.x), f.put(p.y), f.put(p.theta);
  f.put(o.current.x), f.put(o.current.y), f.put(o.current.theta);
  f.put(o.speed);
  f.put(static_cast<int>(o.first_step)), f.put(static_cast<int>(o.last_step));
}

void put_goal(Frame& f, const GoalRegion& g) {
  const bool has = !g.slices.empty();
  f.put(has);
  for (const double v : {g.s0, g.ds, g.has_time ? 1.0 : 0.0, g.t_lo, g.t_hi, g.v_lo, g.v_hi, g.has_heading ? 1.0 : 0.0,
                         g.heading.lo, g.heading.hi})
    f.put(v);
  f.put(g.slices.size());
  for (const GoalSlice& s : g.slices) f.put(s.d_lo), f.put(s.d_hi);
}

}  // namespace

void append_run_frame(std::string& out, const std::string& name, const PlannerConfig& config, std::span<const Point2> path,
                      std::span<const Point2> left, std::span<const Point2> right) {
  static_assert(std::is_trivially_copyable_v<PlannerConfig>, "the record holds the configuration's bytes");
  Frame f;
  f.put_bytes("RTPCYC01", 8);
  f.put(2.0);  // the format's version (embedded::kCycleRecordVersion; 2: limits carry their band)
  f.put(name.size());
  f.put_bytes(name.data(), name.size());
  f.put(sizeof(PlannerConfig));
  f.put_bytes(&config, sizeof(PlannerConfig));
  f.put_points(path);
  f.put_points(left);
  f.put_points(right);
  f.append_to(out);
}

void append_cycle_frame(std::string& out, int step, const PlannerInput& in, const PlannerOutput& output, double cycle_us) {
  Frame f;
  f.put(step);
  for (const double v : {in.ego.x, in.ego.y, in.ego.theta, in.ego.v, in.ego.a, in.ego.kappa}) f.put(v);
  f.put(in.desired_speed.has_value()), f.put(in.desired_speed.value_or(0.0));
  f.put(in.lateral_target);
  const LongitudinalTarget t = in.target.value_or(LongitudinalTarget{});
  f.put(in.target.has_value()), f.put(t.s), f.put(t.t_lo), f.put(t.t_hi), f.put(t.v);
  f.put(in.obstacles.size());
  for (const Obstacle& o : in.obstacles) put_obstacle(f, o);
  f.put(in.rules.speed_limits.size());
  for (const SpeedLimit& l : in.rules.speed_limits) f.put(l.s_lo), f.put(l.s_hi), f.put(l.v), f.put(l.d_lo), f.put(l.d_hi);
  f.put(in.rules.stop_lines.size());
  for (const StopLine& l : in.rules.stop_lines) f.put(l.s), f.put(l.t_lo), f.put(l.t_hi);
  put_goal(f, in.goal);
  f.put(static_cast<int>(output.status)), f.put(static_cast<int>(output.selected)), f.put(output.cost.total);
  f.put(output.trajectory.size());
  const bool any = !output.trajectory.empty();
  const TrajectoryPoint last = any ? output.trajectory[output.trajectory.size() - 1] : TrajectoryPoint{};
  f.put(last.x), f.put(last.y), f.put(last.v);
  f.put(cycle_us);
  f.append_to(out);
}

}  // namespace rtplan::sim
