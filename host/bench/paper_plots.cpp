// The SVG figures of `rtplan bench --paper`.
#include <algorithm>
#include <string>

#include "bench/paper_bench.hpp"
#include "bench/planner_bench.hpp"
#include "viz/svg_plot.hpp"

namespace rtplan::bench {
namespace {

const char* kColors[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
const char* kConditionNames[] = {"idle, rt off", "idle, rt on", "load, rt off", "load, rt on"};

std::vector<double> runtimes(const PaperResult& r, const std::string& condition, std::size_t count, std::size_t run) {
  std::vector<double> v;
  for (const PaperSample& s : r.samples)
    if (s.condition == condition && s.trajectories == count && s.run == run) v.push_back(s.runtime_ms);
  return v;
}

}  // namespace

std::string plot_runtime_over_cycles(const PaperResult& r, std::size_t count) {
  host::SvgPlot plot("rtplan runtime per cycle, " + std::to_string(count) + " trajectories (run 1)", "cycle",
                     "runtime [ms]", false);
  for (int c = 0; c < 4; ++c) {
    const std::vector<double> t = runtimes(r, kConditionNames[c], count, 0);
    if (t.empty()) continue;
    host::SvgLine line;
    for (std::size_t i = 0; i < t.size(); ++i) {
      line.x.push_back(static_cast<double>(i));
      line.y.push_back(t[i]);
    }
    line.color = kColors[c];
    plot.add_line(line);
    plot.add_legend(kConditionNames[c], kColors[c], 2.0);
  }
  return plot.render();
}

std::string plot_run_boxes(const PaperResult& r, std::size_t count) {
  host::SvgPlot plot("rtplan runtime over the runs, " + std::to_string(count) + " trajectories (box: quartiles, whiskers: min/max)",
                     "condition x run", "runtime [ms]", false);
  double x = 0.0;
  for (int c = 0; c < 4; ++c) {
    bool any = false;
    for (std::size_t run = 0;; ++run, x += 1.0) {
      const std::vector<double> t = runtimes(r, kConditionNames[c], count, run);
      if (t.empty()) break;
      any = true;
      const double q1 = quantile(t, 0.25), q2 = quantile(t, 0.5), q3 = quantile(t, 0.75);
      const double lo = quantile(t, 0.0), hi = quantile(t, 1.0);
      plot.add_polygon({x - 0.3, x + 0.3, x + 0.3, x - 0.3}, {q1, q1, q3, q3}, kColors[c], "#000");
      plot.add_line({{x - 0.3, x + 0.3}, {q2, q2}, "#000", 1.5, false, ""});
      plot.add_line({{x, x}, {lo, q1}, "#000", 1.0, false, ""});
      plot.add_line({{x, x}, {q3, hi}, "#000", 1.0, false, ""});
    }
    if (any) plot.add_legend(kConditionNames[c], kColors[c], 6.0);
    x += 1.0;
  }
  return plot.render();
}

std::string plot_generation_evaluation(const PaperResult& r) {
  host::SvgPlot plot("rtplan generation and evaluation time per cycle (idle, rt on; average)", "trajectories (bar index)",
                     "time [ms]", false);
  double x = 0.0;
  for (const PaperStats& s : r.stats) {
    if (s.condition != "idle, rt on") continue;
    plot.add_polygon({x - 0.35, x + 0.35, x + 0.35, x - 0.35}, {0.0, 0.0, s.generation_ms, s.generation_ms}, "#ff7f0e", "#000");
    const double top = s.generation_ms + s.evaluation_ms;
    plot.add_polygon({x - 0.35, x + 0.35, x + 0.35, x - 0.35}, {s.generation_ms, s.generation_ms, top, top}, "#1f77b4", "#000");
    plot.add_legend(std::to_string(s.trajectories) + " trajectories at bar " + std::to_string(static_cast<int>(x)), "#fff", 0.1);
    x += 1.0;
  }
  plot.add_legend("generation (sampling, 1-D profiles)", "#ff7f0e", 6.0);
  plot.add_legend("evaluation (combine, transform, check, cost)", "#1f77b4", 6.0);
  return plot.render();
}

}  // namespace rtplan::bench
