#include "bench/paper_bench.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "bench/planner_bench.hpp"
#include "rt/realtime.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "viz/svg_plot.hpp"

namespace rtplan::bench {
namespace {

/// Busy threads on every CPU but `cpu` while alive (the paper's synthetic load).
class SyntheticLoad {
public:
  explicit SyntheticLoad(int cpu) {
    const unsigned n = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i) {
      if (static_cast<int>(i) == cpu) continue;
      threads_.emplace_back([this, i] {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(static_cast<int>(i), &set);
        pthread_setaffinity_np(pthread_self(), sizeof set, &set);
        volatile double x = 1.0;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
    }
  }
  ~SyntheticLoad() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }

private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

struct Condition {
  const char* name;
  bool load;
  bool rt;
};
constexpr Condition kConditions[] = {
    {"idle, rt off", false, false}, {"idle, rt on", false, true}, {"load, rt off", true, false}, {"load, rt on", true, true}};

PaperStats summarize(const std::vector<PaperSample>& s, const std::string& condition, std::size_t n) {
  PaperStats st;
  st.condition = condition;
  st.trajectories = n;
  std::vector<double> t;
  double gen = 0.0, eval = 0.0;
  for (const PaperSample& x : s) {
    t.push_back(x.runtime_ms);
    gen += x.generation_ms;
    eval += x.evaluation_ms;
    st.overruns += x.overrun ? 1 : 0;
    st.max_latency_us = std::max(st.max_latency_us, x.latency_us);
  }
  if (t.empty()) return st;
  st.min_ms = *std::min_element(t.begin(), t.end());
  st.max_ms = *std::max_element(t.begin(), t.end());
  double sum = 0.0;
  for (double v : t) sum += v;
  st.avg_ms = sum / static_cast<double>(t.size());
  for (double v : t) st.jitter_ms = std::max(st.jitter_ms, std::fabs(v - st.avg_ms));
  st.jitter_pct = 100.0 * st.jitter_ms / st.avg_ms;
  st.per_trajectory_ms = st.avg_ms / static_cast<double>(n);
  st.generation_ms = gen / static_cast<double>(t.size());
  st.evaluation_ms = eval / static_cast<double>(t.size());
  return st;
}

/// The runs of one (condition, count): planner initialised once, memory pre-touched.
void run_count(const PaperOptions& o, const PlannerConfig& base, const Condition& c, std::size_t n,
               Planner& planner, PlannerOutput& out, PaperResult& result) {
  PlannerConfig config = base;
  if (!sampling_for(n, config.sampling)) throw std::invalid_argument("cannot sample " + std::to_string(n) + " candidates");
  if (planner.init(config, default_reference_path(), default_left_boundary(), default_right_boundary()) != PlanStatus::Ok)
    throw std::runtime_error(std::string("init failed: ") + planner.last_error().what);
  PlannerInput in = default_planner_input();
  in.obstacles = {};
  planner.plan(in, out);  // warm-up: caches and pages
  std::vector<PaperSample> mine;
  PaperStats bounds;
  for (std::size_t run = 0; run < o.runs; ++run) {
    std::vector<PaperSample> cycle(o.cycles);
    const auto timing = host::run_periodic(o.period_ns, o.cycles, [&](std::size_t i) {
      planner.plan(in, out);
      cycle[i].generation_ms = static_cast<double>(out.generation_ns) * 1e-6;
      cycle[i].evaluation_ms = static_cast<double>(out.evaluation_ns) * 1e-6;
      // Evaluated: the candidates less those pruned unevaluated (collision.prune).
      const std::uint32_t evaluated =
          out.candidate_count - out.rejections[static_cast<std::size_t>(RejectReason::Pruned)];
      bounds.max_evaluations = std::max(bounds.max_evaluations, evaluated);
      bounds.max_collision_checks = std::max(bounds.max_collision_checks, out.collision_checks);
    });
    for (std::size_t i = 0; i < o.cycles; ++i) {
      PaperSample& s = cycle[i];
      s.condition = c.name;
      s.trajectories = n;
      s.run = run;
      s.cycle = i;
      s.runtime_ms = static_cast<double>(timing[i].exec_ns) * 1e-6;
      s.latency_us = static_cast<double>(timing[i].latency_ns) * 1e-3;
      s.overrun = timing[i].overrun;
      mine.push_back(s);
    }
  }
  PaperStats st = summarize(mine, c.name, n);
  st.max_evaluations = bounds.max_evaluations;
  st.max_collision_checks = bounds.max_collision_checks;
  result.stats.push_back(st);
  result.samples.insert(result.samples.end(), mine.begin(), mine.end());
}

}  // namespace

PaperResult run_paper_bench(const PaperOptions& o, const PlannerConfig& base) {
  PaperResult result;
  result.period_ms = static_cast<double>(o.period_ns) * 1e-6;
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  planner->set_clock(&steady_ns);
  for (const Condition& c : kConditions) {
    std::unique_ptr<SyntheticLoad> load;
    if (c.load) load = std::make_unique<SyntheticLoad>(o.cpu);
    host::RealtimeReport rt;
    if (c.rt) {
      host::RealtimeOptions ro;
      ro.priority = o.priority;
      ro.cpu = o.cpu;
      rt = host::apply_realtime(ro);
      host::pretouch(planner.get(), sizeof(Planner));
      host::pretouch(out.get(), sizeof(PlannerOutput));
      for (const std::string& w : rt.warnings) result.warnings.push_back(std::string(c.name) + ": " + w);
    }
    for (const std::size_t n : o.counts) run_count(o, base, c, n, *planner, *out, result);
    if (c.rt) host::restore_normal(rt);
  }
  return result;
}

std::string paper_markdown(const PaperResult& r) {
  std::string md;
  char b[256];
  for (const Condition& c : kConditions) {
    std::vector<const PaperStats*> row;
    for (const PaperStats& s : r.stats)
      if (s.condition == c.name) row.push_back(&s);
    if (row.empty()) continue;
    md += std::string("\n**") + c.name + "**\n\n| Metric |";
    for (const PaperStats* s : row) md += " " + std::to_string(s->trajectories) + " |";
    md += "\n|---|";
    for (std::size_t i = 0; i < row.size(); ++i) md += "---:|";
    md += "\n";
    auto line = [&](const char* name, auto get, const char* fmt) {
      md += std::string("| ") + name + " |";
      for (const PaperStats* s : row) {
        std::snprintf(b, sizeof b, fmt, get(*s));
        md += std::string(" ") + b + " |";
      }
      md += "\n";
    };
    line("Min. runtime (ms)", [](const PaperStats& s) { return s.min_ms; }, "%.4f");
    line("Max. runtime (ms)", [](const PaperStats& s) { return s.max_ms; }, "%.4f");
    line("Avg. runtime (ms)", [](const PaperStats& s) { return s.avg_ms; }, "%.4f");
    line("Jitter (ms)", [](const PaperStats& s) { return s.jitter_ms; }, "%.4f");
    line("Jitter (%)", [](const PaperStats& s) { return s.jitter_pct; }, "%.1f");
    const double period = r.period_ms;
    line("Jitter (% of the period)", [period](const PaperStats& s) { return 100.0 * s.jitter_ms / period; }, "%.3f");
    line("Avg. time / trajectory (us)", [](const PaperStats& s) { return 1e3 * s.per_trajectory_ms; }, "%.3f");
    line("Avg. generation (ms)", [](const PaperStats& s) { return s.generation_ms; }, "%.4f");
    line("Avg. evaluation (ms)", [](const PaperStats& s) { return s.evaluation_ms; }, "%.4f");
    line("Overruns", [](const PaperStats& s) { return static_cast<double>(s.overruns); }, "%.0f");
    line("Max. release latency (us)", [](const PaperStats& s) { return s.max_latency_us; }, "%.1f");
    line("Max. candidates evaluated / cycle", [](const PaperStats& s) { return static_cast<double>(s.max_evaluations); }, "%.0f");
    line("Max. collision checks / cycle", [](const PaperStats& s) { return static_cast<double>(s.max_collision_checks); }, "%.0f");
  }
  return md;
}

std::string paper_csv(const PaperResult& r) {
  std::string csv = "condition,trajectories,run,cycle,runtime_ms,generation_ms,evaluation_ms,latency_us,overrun\n";
  char b[256];
  for (const PaperSample& s : r.samples) {
    std::snprintf(b, sizeof b, "\"%s\",%zu,%zu,%zu,%.6f,%.6f,%.6f,%.3f,%d\n", s.condition.c_str(), s.trajectories, s.run,
                  s.cycle, s.runtime_ms, s.generation_ms, s.evaluation_ms, s.latency_us, s.overrun ? 1 : 0);
    csv += b;
  }
  return csv;
}

}  // namespace rtplan::bench
