#include "scene_runner.hpp"

#include <cstdio>
#include <cstring>

#include "recorded_scene.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::embedded {
namespace {

Planner g_planner;  // statics: the stack stays small
PlannerOutput g_out;
Obstacle g_obstacles[kMaxObstacles];

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// FNV-1a over the bit patterns of every state of the trajectory.
std::uint64_t trajectory_hash(const Trajectory& t) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const TrajectoryPoint& p = t[i];
    for (double v : {p.t, p.x, p.y, p.theta, p.v, p.a, p.kappa, p.s, p.d}) {
      std::uint64_t b = bits(v);
      for (int k = 0; k < 8; ++k, b >>= 8) h = (h ^ (b & 0xffu)) * 1099511628211ull;
    }
  }
  return h;
}

void print_state(const Sink& sink, const char* tag, const TrajectoryPoint& p) {
  char line[200];
  std::snprintf(line, sizeof line, "  %s x %016llx y %016llx theta %016llx v %016llx", tag,
                static_cast<unsigned long long>(bits(p.x)), static_cast<unsigned long long>(bits(p.y)),
                static_cast<unsigned long long>(bits(p.theta)), static_cast<unsigned long long>(bits(p.v)));
  sink.line(line);
}

/// Plans once, prints the outcome and returns 1 on an error status.
int plan_and_print(const Sink& sink, const char* label, const PlannerInput& in) {
  const std::uint64_t i0 = sink.instructions ? sink.instructions() : 0;
  const PlanStatus st = g_planner.plan(in, g_out);
  const std::uint64_t i1 = sink.instructions ? sink.instructions() : 0;
  char line[200];
  std::snprintf(line, sizeof line, "%s status %s candidates %u feasible %u selected %d points %u hash %016llx", label,
                to_string(st), static_cast<unsigned>(g_out.candidate_count), static_cast<unsigned>(g_out.feasible_count),
                static_cast<int>(g_out.selected), static_cast<unsigned>(g_out.trajectory.size()),
                static_cast<unsigned long long>(trajectory_hash(g_out.trajectory)));
  sink.line(line);
  const FrenetState& f = g_out.start;
  std::snprintf(line, sizeof line, "  start s %016llx d %016llx s_dot %016llx d_dot %016llx cost %016llx",
                static_cast<unsigned long long>(bits(f.s)), static_cast<unsigned long long>(bits(f.d)),
                static_cast<unsigned long long>(bits(f.s_dot)), static_cast<unsigned long long>(bits(f.d_dot)),
                static_cast<unsigned long long>(bits(g_out.cost.total)));
  sink.line(line);
  if (!g_out.trajectory.empty()) {
    print_state(sink, "first", g_out.trajectory[0]);
    print_state(sink, "last ", g_out.trajectory[g_out.trajectory.size() - 1]);
  }
  // The supervisor's online verification, as the safety island runs it, on the plan itself.
  const VerifyResult v = g_planner.verify(g_out.trajectory, in, 0.0);
  const std::uint64_t i2 = sink.instructions ? sink.instructions() : 0;
  std::snprintf(line, sizeof line, "  verify %s index %d obstacle %d", to_string(v.failed), static_cast<int>(v.index),
                static_cast<int>(v.obstacle));
  sink.line(line);
  if (sink.instructions) {
    const unsigned long long n = i1 - i0;
    std::snprintf(line, sizeof line, "instr %s plan %llu per_trajectory %llu verify %llu", label, n,
                  g_out.candidate_count ? n / g_out.candidate_count : 0ull, static_cast<unsigned long long>(i2 - i1));
    sink.line(line);
  }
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
    char label[40];
    std::snprintf(label, sizeof label, "default n=%u", static_cast<unsigned>(n));
    if (g_planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary()) != PlanStatus::Ok) {
      sink.line("default init failed");
      ++failures;
      continue;
    }
    PlannerInput in = default_planner_input();
    in.obstacles = {};
    failures += plan_and_print(sink, label, in);
  }
  // The default scene with its two obstacles.
  PlannerConfig config;
  g_planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary());
  PlannerInput in = default_planner_input();
  in.obstacles = default_obstacles(config.horizon.steps + 1, config.horizon.dt);
  failures += plan_and_print(sink, "default obstacles", in);
  return failures;
}

int run_recorded(const Sink& sink, const RecordedScene& scene) {
  PlannerConfig config;
  scene.configure(config);
  const PlanStatus st = g_planner.init(config, {scene.path, scene.path_count}, {scene.left, scene.left_count},
                                       {scene.right, scene.right_count});
  char line[120];
  std::snprintf(line, sizeof line, "%s init %s", scene.name, to_string(st));
  sink.line(line);
  if (st != PlanStatus::Ok) return 1;
  int failures = 0;
  for (std::size_t c = 0; c < scene.cycle_count; ++c) {
    std::snprintf(line, sizeof line, "%s cycle %u", scene.name, static_cast<unsigned>(c));
    failures += plan_and_print(sink, line, to_input(scene.cycles[c], g_obstacles));
  }
  return failures;
}

}  // namespace

int run_scenes(const Sink& sink) {
  sink.line("rtplan embedded scene runner");
  int failures = run_default(sink);
  failures += run_recorded(sink, tjunction_scene());
  char line[60];
  std::snprintf(line, sizeof line, "failures %d", failures);
  sink.line(line);
  return failures;
}

}  // namespace rtplan::embedded
