// rtplan on Zephyr: one planning cycle per CONFIG_RTPLAN_CYCLE_PERIOD_MS in a thread of
// fixed priority CONFIG_RTPLAN_THREAD_PRIORITY, on the built-in scene. The planner and its
// output are static (no heap); init runs once, plan every cycle on absolute deadlines.
#include <zephyr/kernel.h>
#include <zephyr/sys/printk.h>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace {

rtplan::Planner g_planner;
rtplan::PlannerOutput g_out;

void planning_thread(void*, void*, void*) {
  const rtplan::PlannerConfig config{};
  const rtplan::PlanStatus init = g_planner.init(config, rtplan::default_reference_path(),
                                                 rtplan::default_left_boundary(), rtplan::default_right_boundary());
  if (init != rtplan::PlanStatus::Ok) {
    printk("rtplan init failed: %s: %s\n", rtplan::to_string(init), g_planner.last_error().what);
    return;
  }
  rtplan::PlannerInput input = rtplan::default_planner_input();
  input.obstacles = rtplan::default_obstacles(config.horizon.steps + 1, config.horizon.dt);
  int64_t deadline = k_uptime_get();
  for (uint32_t cycle = 0;; ++cycle) {
    const uint32_t t0 = k_cycle_get_32();
    const rtplan::PlanStatus st = g_planner.plan(input, g_out);
    const uint32_t cycles = k_cycle_get_32() - t0;
    printk("rtplan cycle %u status %s candidates %u in %u hw cycles\n", static_cast<unsigned>(cycle),
           rtplan::to_string(st), static_cast<unsigned>(g_out.candidate_count), static_cast<unsigned>(cycles));
    deadline += CONFIG_RTPLAN_CYCLE_PERIOD_MS;
    const int64_t now = k_uptime_get();
    if (now >= deadline) {  // overrun: count it and restart the schedule from now
      printk("rtplan cycle %u overran its period by %d ms\n", static_cast<unsigned>(cycle),
             static_cast<int>(now - deadline));
      deadline = now;
    } else {
      k_sleep(K_MSEC(deadline - now));
    }
  }
}

}  // namespace

K_THREAD_DEFINE(rtplan_planner, 4096, planning_thread, nullptr, nullptr, nullptr, CONFIG_RTPLAN_THREAD_PRIORITY, K_FP_REGS, 0);

int main() { return 0; }
