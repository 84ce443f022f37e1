#include "scene_runner.hpp"

#include "line.hpp"
#include "recorded_scene.hpp"
#include "supervisor_cycles.hpp"
#include "trajectory_hash.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/worst_case_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::embedded {
namespace {

Planner g_planner;  // statics: the stack stays small
PlannerOutput g_out;
CycleStorage g_cycle;  // a recorded cycle's obstacles and rules

void print_state(const Sink& sink, const char* tag, const TrajectoryPoint& p) {
  Line line;
  line.text("  ").text(tag).text(" x ").hex(bits(p.x)).text(" y ").hex(bits(p.y)).text(" theta ");
  sink.line(line.hex(bits(p.theta)).text(" v ").hex(bits(p.v)).c_str());
}

/// Plans once, prints the outcome and returns 1 on an error status.
int plan_and_print(const Sink& sink, const char* label, const PlannerInput& in) {
  if (sink.release) sink.release();
  const std::uint64_t i0 = sink.count();
  const PlanStatus st = g_planner.plan(in, g_out);
  const std::uint64_t i1 = sink.count();
  Line outcome;
  outcome.text(label).text(" status ").text(to_string(st)).text(" candidates ").dec(g_out.candidate_count);
  outcome.text(" feasible ").dec(g_out.feasible_count).text(" selected ").dec_signed(g_out.selected);
  outcome.text(" points ").dec(g_out.trajectory.size()).text(" hash ").hex(trajectory_hash(g_out.trajectory));
  sink.line(outcome.c_str());
  const FrenetState& f = g_out.start;
  Line start;
  start.text("  start s ").hex(bits(f.s)).text(" d ").hex(bits(f.d)).text(" s_dot ").hex(bits(f.s_dot));
  sink.line(start.text(" d_dot ").hex(bits(f.d_dot)).text(" cost ").hex(bits(g_out.cost.total)).c_str());
  if (!g_out.trajectory.empty()) {
    print_state(sink, "first", g_out.trajectory[0]);
    print_state(sink, "last ", g_out.trajectory[g_out.trajectory.size() - 1]);
  }
  // The supervisor's online verification, as the safety island runs it, on the plan itself.
  const VerifyResult v = g_planner.verify(g_out.trajectory, in, 0.0);
  const std::uint64_t i2 = sink.count();
  Line verified;
  verified.text("  verify ").text(to_string(v.failed)).text(" index ").dec_signed(v.index);
  sink.line(verified.text(" obstacle ").dec_signed(v.obstacle).c_str());
  if (sink.instructions) {
    const std::uint64_t n = i1 - i0;
    Line counts;
    counts.text(sink.counter_tag).text(" ").text(label).text(" plan ").dec(n).text(" per_trajectory ");
    sink.line(counts.dec(g_out.candidate_count ? n / g_out.candidate_count : 0).text(" verify ").dec(i2 - i1).c_str());
  }
  if (sink.complete) sink.complete();
  return is_outcome(st) ? 0 : 1;
}

/// t x d x v = n with the three as even as possible (t * v and t * d within capacity).
bool sampling_for(std::uint32_t n, SamplingConfig& s) {
  std::uint32_t best = 0xffffffffu;
  for (std::uint32_t t = 1; t <= kMaxTimeSamples; ++t)
    for (std::uint32_t d = 1; d <= kMaxLateralSamples; ++d) {
      if (n % (t * d) != 0) continue;
      const std::uint32_t v = n / (t * d);
      if (v > kMaxVelocitySamples || t * v > kMaxLonProfiles || t * d > kMaxLatProfiles) continue;
      const std::uint32_t hi = t > d ? (t > v ? t : v) : (d > v ? d : v);
      const std::uint32_t lo = t < d ? (t < v ? t : v) : (d < v ? d : v);
      if (hi - lo < best) {
        best = hi - lo;
        s.t_count = t;
        s.d_count = d;
        s.v_count = v;
      }
    }
  return best != 0xffffffffu && n <= kMaxCandidates;
}

/// The paper's evaluation setting: the default scene without obstacles, 30 steps of 0.1 s.
int run_default(const Sink& sink) {
  int failures = 0;
  for (const std::uint32_t n : {16u, 32u, 64u, 100u}) {
    PlannerConfig config;
    if (!sampling_for(n, config.sampling)) continue;
    Line label;
    label.text("default n=").dec(n);
    if (g_planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary()) != PlanStatus::Ok) {
      sink.line("default init failed");
      ++failures;
      continue;
    }
    PlannerInput in = default_planner_input();
    in.obstacles = {};
    failures += plan_and_print(sink, label.c_str(), in);
  }
  // The default scene with its two obstacles.
  PlannerConfig config;
  g_planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary());
  PlannerInput in = default_planner_input();
  in.obstacles = default_obstacles(config.horizon.steps + 1, config.horizon.dt);
  failures += plan_and_print(sink, "default obstacles", in);
  // The default scene with traffic rules (issue 40): the limit drops from 13.9 to 8.3 m/s
  // 20 m ahead, and a light 45 m ahead is red for the next 10 s.
  in.obstacles = {};
  Projection here;
  if (g_planner.reference_path().project(in.ego.x, in.ego.y, here) != PlanStatus::Ok) return failures + 1;
  const SpeedLimit limits[] = {{0.0, here.s + 20.0, 13.9}, {here.s + 20.0, here.s + 1000.0, 8.3}};
  const StopLine lines[] = {{here.s + 45.0, -0.025, 10.0}};
  in.rules = {limits, lines};
  failures += plan_and_print(sink, "default rules", in);
  return failures;
}

int run_recorded(const Sink& sink, const RecordedScene& scene) {
  PlannerConfig config;
  scene.configure(config);
  const PlanStatus st = g_planner.init(config, {scene.path, scene.path_count}, {scene.left, scene.left_count},
                                       {scene.right, scene.right_count});
  Line line;
  sink.line(line.text(scene.name).text(" init ").text(to_string(st)).c_str());
  if (st != PlanStatus::Ok) return 1;
  int failures = 0;
  for (std::size_t c = 0; c < scene.cycle_count; ++c) {
    Line label;
    label.text(scene.name).text(" cycle ").dec(c);
    failures += plan_and_print(sink, label.c_str(), to_input(scene.cycles[c], g_cycle));
  }
  return failures;
}

/// The constructed worst case (rtplan/worst_case_scene.hpp) at worst_case_config(),
/// without a budget and with kDeadlineBudget, the budget that fits it into the deadline.
int run_constructed(const Sink& sink) {
  int failures = 0;
  for (const bool budgeted : {false, true}) {
    PlannerConfig config = worst_case_config();
    if (budgeted) config.budget = kDeadlineBudget;
    const WorstCaseScene scene = worst_case_scene(config);
    if (g_planner.init(config, scene.path, scene.left, scene.right) != PlanStatus::Ok) {
      sink.line("constructed init failed");
      ++failures;
      continue;
    }
    failures += plan_and_print(sink, budgeted ? "constructed budget" : "constructed", scene.input);
  }
  return failures;
}

}  // namespace

int run_scenes(const Sink& sink) {
  sink.line("rtplan embedded scene runner");
  int failures = run_default(sink);
  failures += run_supervisor_cycles(sink, g_planner, g_out);
  failures += run_recorded(sink, tjunction_scene());
  failures += run_recorded(sink, redlight_scene());
  for (const RecordedScene* scene : worst_scenes()) failures += run_recorded(sink, *scene);
  failures += run_constructed(sink);
  Line line;
  sink.line(line.text("failures ").dec_signed(failures).c_str());
  return failures;
}

}  // namespace rtplan::embedded
