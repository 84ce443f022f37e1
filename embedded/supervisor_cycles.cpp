#include "supervisor_cycles.hpp"

#include <limits>

#include "line.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/supervisor.hpp"
#include "trajectory_hash.hpp"

namespace rtplan::embedded {
namespace {

constexpr std::size_t kPrimaryPoints = 200;  ///< as Autoware's primaries send
static_assert(kPrimaryPoints <= kMaxPrimaryPoints);

Supervisor g_supervisor;  // statics: the stack stays small
SupervisorOutput g_decision;
TrajectoryPoint g_primary[kPrimaryPoints];
Trajectory g_plan;  ///< rtplan's own plan, the primary's source

/// What a mode does to the primary of its second cycle (the first is always good).
enum class Fault { None, Stale, NotFinite, Infeasible, Collide, OffRoad, Timeout };

struct Mode {
  const char* name;
  Fault fault;
  SupervisorState expected;  ///< after the last cycle
};

constexpr Mode kModes[] = {
    {"good", Fault::None, SupervisorState::Normal},
    {"stale", Fault::Stale, SupervisorState::Fallback},
    {"not_finite", Fault::NotFinite, SupervisorState::Fallback},
    {"infeasible", Fault::Infeasible, SupervisorState::Fallback},
    {"collide", Fault::Collide, SupervisorState::Fallback},
    {"off_road", Fault::OffRoad, SupervisorState::Fallback},
    {"timeout", Fault::Timeout, SupervisorState::MrmOperating},
};

/// The own plan as a 200-point primary, with `fault` applied; false: none is sent.
bool make_primary(Fault fault, const Planner& planner, const PlannerInput& in, const Trajectory& plan) {
  if (fault == Fault::Stale || fault == Fault::Timeout) return false;
  spread_like_a_primary({plan.begin(), plan.end()}, g_primary);
  const double dt = planner.config().horizon.dt;
  for (std::size_t j = 0; j < kPrimaryPoints; ++j) {
    TrajectoryPoint& p = g_primary[j];
    if (fault == Fault::NotFinite && j == 57) p.x = std::numeric_limits<double>::quiet_NaN();
    if (fault == Fault::Infeasible && j > 0) p.a = 2.0 * planner.config().vehicle.a_max;
    if (fault == Fault::OffRoad && p.t > 1.0) p.y += 8.0;
    if (fault == Fault::Collide && p.t > 1.0) {  // onto the slower car ahead, where it will be
      const Obstacle& o = in.obstacles[1];
      const Pose& at = o.prediction[static_cast<std::size_t>(p.t / dt + 0.5)];
      p.x = at.x;
      p.y = at.y;
    }
  }
  return true;
}

/// One cycle: prints the decision and, with a counter, its cost.
void cycle(const Sink& sink, const char* mode, int k, Planner& planner, const PlannerInput& in, const PlannerOutput& own,
           bool sent) {
  if (sink.release) sink.release();
  const std::uint64_t i0 = sink.count();
  g_supervisor.cycle(planner, in, own, {sent, {g_primary, sent ? kPrimaryPoints : 0}, 0.0}, 1.0 + 0.1 * k, g_decision);
  const std::uint64_t i1 = sink.count();
  const SupervisorOutput& d = g_decision;
  Line line;
  line.text("supervisor ").text(mode).text(" cycle ").dec(static_cast<std::uint64_t>(k)).text(" state ").text(to_string(d.state));
  line.text(" check ").text(to_string(d.primary_check.failed)).text(" index ").dec_signed(d.primary_check.index);
  line.text(" active ").text(to_string(d.active)).text(" points ").dec(d.trajectory.size());
  sink.line(line.text(" hash ").hex(trajectory_hash(d.trajectory)).c_str());
  Line why;
  sink.line(why.text("  reason ").text(to_string(d.reason)).text(" switches ").dec(d.switches).c_str());
  if (sink.instructions) {
    Line counts;
    counts.text(sink.counter_tag).text(" supervisor ").text(mode).text(" cycle ").dec(static_cast<std::uint64_t>(k));
    sink.line(counts.text(" supervisor ").dec(i1 - i0).c_str());
  }
  if (sink.complete) sink.complete();
}

}  // namespace

int run_supervisor_cycles(const Sink& sink, Planner& planner, PlannerOutput& own) {
  PlannerConfig config;
  if (planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary()) != PlanStatus::Ok)
    return 1;
  PlannerInput in = default_planner_input();
  in.obstacles = default_obstacles(config.horizon.steps + 1, config.horizon.dt);
  if (planner.plan(in, own) != PlanStatus::Ok) return 1;
  g_plan = own.trajectory;
  const Trajectory& plan = g_plan;
  int failures = 0;
  for (const Mode& m : kModes) {
    SupervisorConfig sc;
    if (m.fault == Fault::Timeout) sc.fallback_timeout = 0.0;  // Fallback, then the manoeuvre
    if (g_supervisor.init(sc) != PlanStatus::Ok) return failures + 1;
    make_primary(Fault::None, planner, in, plan);
    cycle(sink, m.name, 0, planner, in, own, true);
    const int last = m.fault == Fault::Timeout ? 2 : 1;
    for (int k = 1; k <= last; ++k) cycle(sink, m.name, k, planner, in, own, make_primary(m.fault, planner, in, plan));
    failures += g_supervisor.state() == m.expected ? 0 : 1;
  }
  return failures;
}

}  // namespace rtplan::embedded
