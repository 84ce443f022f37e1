#include "cycle_replay.hpp"

#include <cstdint>
#include <cstring>

#include "cycle_record.hpp"
#include "line.hpp"
#include "trajectory_hash.hpp"
#include "rtplan/worst_case_scene.hpp"

namespace rtplan::embedded {
namespace {

// Statics: the stack stays small. A frame holds a cycle of kMaxObstacles obstacles with
// every predicted pose many times over; the pool the longest route's path and bounds.
constexpr std::size_t kFrameWords = std::size_t{1} << 17;
constexpr std::size_t kPoolPoints = std::size_t{1} << 16;
double g_words[kFrameWords];
Point2 g_pool[kPoolPoints];
Planner g_planner;
PlannerOutput g_out;
RecordedRun g_run;
RecordedCycle g_cycle;
RecordedCycleStorage g_obstacles;
CycleStorage g_input;

/// Reads the next frame into g_words: its word count, or -1 at the end, -2 on a bad frame.
long read_frame(const ReplaySource& src) {
  double count = 0.0;
  if (!src.read(src.context, &count, sizeof count)) return -1;
  if (!(count >= 0.0 && count <= static_cast<double>(kFrameWords))) return -2;
  const std::size_t n = static_cast<std::size_t>(count);
  if (!src.read(src.context, g_words, n * sizeof(double))) return -2;
  return static_cast<long>(n);
}

/// Whether the plan in g_out is the recorded one, to the bit.
bool same_as_recorded(PlanStatus st, const RecordedOutcome& r) {
  if (static_cast<std::int32_t>(st) != r.status || g_out.selected != r.selected || bits(g_out.cost.total) != r.cost_bits ||
      g_out.trajectory.size() != r.points)
    return false;
  if (g_out.trajectory.empty()) return true;
  const TrajectoryPoint& p = g_out.trajectory[g_out.trajectory.size() - 1];
  return bits(p.x) == bits(r.last[0]) && bits(p.y) == bits(r.last[1]) && bits(p.v) == bits(r.last[2]);
}

/// What the cycle planned and what it took, onto `line`.
void print_cycle(Line& line, PlanStatus st, std::size_t obstacles) {
  line.text(" status ").text(to_string(st)).text(" candidates ").dec(g_out.candidate_count);
  line.text(" feasible ").dec(g_out.feasible_count).text(" evaluated ").dec(g_out.evaluations);
  line.text(" checks ").dec(g_out.collision_checks).text(" narrow ").dec(g_out.narrow_tests);
  line.text(" road ").dec(g_out.road_projections).text(" obstacles ").dec(obstacles);
  line.text(" hash ").hex(trajectory_hash(g_out.trajectory));
}

/// Plans cycle k (decoded in g_cycle) and prints it; false if it is not the recorded plan.
bool plan_cycle(const Sink& sink, std::size_t k, std::int32_t step, const RecordedOutcome& rec) {
  const PlannerInput in = to_input(g_cycle, g_input);
  if (sink.release) sink.release();
  const std::uint64_t i0 = sink.count();
  const PlanStatus st = g_planner.plan(in, g_out);
  const std::uint64_t i1 = sink.count();
  const bool same = same_as_recorded(st, rec);
  Line line;
  line.text("cycle ").dec(k).text(" step ").dec_signed(step);
  print_cycle(line, st, in.obstacles.size());
  // The recording's own cycle time (data of the record, the same on every replay).
  line.text(" sim_ns ").dec(rec.cycle_us > 0.0 && rec.cycle_us < 1e12 ? static_cast<std::uint64_t>(rec.cycle_us * 1000.0) : 0);
  sink.line(line.text(same ? " recorded same" : " recorded differs").c_str());
  if (sink.instructions) {
    Line counts;
    sink.line(counts.text(sink.counter_tag).text(" cycle ").dec(k).text(" plan ").dec(i1 - i0).c_str());
  }
  if (sink.complete) sink.complete();
  return same;
}

}  // namespace

bool parse_budget(const char* text, std::uint32_t& evaluations, std::uint32_t& checks) {
  std::uint32_t* fields[2] = {&evaluations, &checks};
  for (std::uint32_t* f : fields) {
    if (*text++ != ':') return false;
    std::uint32_t v = 0;
    const char* start = text;
    while (*text >= '0' && *text <= '9' && v < 100000000u) v = 10 * v + static_cast<std::uint32_t>(*text++ - '0');
    if (text == start) return false;
    *f = v;
  }
  return *text == '\0';
}

bool plan_constructed(const Sink& sink, const char* label, const BudgetConfig& budget) {
  PlannerConfig config = worst_case_config();
  config.budget = budget;
  const WorstCaseScene scene = worst_case_scene(config);
  const PlanStatus init = g_planner.init(config, scene.path, scene.left, scene.right);
  if (init != PlanStatus::Ok) {
    Line line;
    sink.line(line.text(label).text(" init ").text(to_string(init)).c_str());
    return false;
  }
  if (sink.release) sink.release();
  const std::uint64_t i0 = sink.count();
  const PlanStatus st = g_planner.plan(scene.input, g_out);
  const std::uint64_t i1 = sink.count();
  Line line;
  line.text(label);
  print_cycle(line, st, scene.input.obstacles.size());
  sink.line(line.c_str());
  if (sink.instructions) {
    Line counts;
    sink.line(counts.text(sink.counter_tag).text(" ").text(label).text(" plan ").dec(i1 - i0).c_str());
  }
  if (sink.complete) sink.complete();
  return is_outcome(st);
}

ReplayCounts replay_record(const ReplaySource& src, const Sink& sink) {
  ReplayCounts counts;
  Line head;
  head.text("run ");
  const long n = read_frame(src);
  const char* bad = n < 0 ? "no run frame" : decode_run(g_words, static_cast<std::size_t>(n), g_run, g_pool, kPoolPoints);
  if (bad != nullptr) {
    sink.line(head.text("error ").text(bad).c_str());
    counts.failed = true;
    return counts;
  }
  const PlanStatus st = g_planner.init(g_run.config, {g_run.path, g_run.path_count}, {g_run.left, g_run.left_count},
                                       {g_run.right, g_run.right_count});
  sink.line(head.text(g_run.name, g_run.name_length).text(" init ").text(to_string(st)).c_str());
  if (st != PlanStatus::Ok) {
    counts.failed = true;
    return counts;
  }
  for (std::size_t k = 0;; ++k) {
    const long m = read_frame(src);
    if (m == -1) break;
    std::int32_t step = 0;
    RecordedOutcome rec;
    bad = m < 0 ? "a cycle frame is cut short or too long" : decode_cycle(g_words, static_cast<std::size_t>(m), g_cycle, g_obstacles, step, rec);
    if (bad != nullptr) {
      Line error;
      sink.line(error.text("cycle ").dec(k).text(" error ").text(bad).c_str());
      counts.failed = true;
      break;
    }
    if (!plan_cycle(sink, k, step, rec)) ++counts.mismatches;
    ++counts.cycles;
  }
  return counts;
}

}  // namespace rtplan::embedded
