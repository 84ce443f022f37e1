// The simulation's own traffic-rule judge (rules_judge.hpp).
#include "sim/rules_judge.hpp"

#include <cmath>
#include <limits>

namespace rtplan::sim {
namespace {

constexpr double kSpeedTolerance = 0.05;  // above a limit before a step counts [m/s]
constexpr double kStandSpeed = 0.1;       // standing [m/s]
constexpr double kStandWindow = 5.0;      // the front stands this far before a stop sign's line at most [m]

}  // namespace

RulesJudge::RulesJudge(const commonroad::Scenario& sc, const commonroad::RouteRules& rules, const ReferencePath& path,
                       double half_length)
    : sc_(sc), limits_(sc), lines_(rules.lines()), path_(path), half_length_(half_length), stood_(lines_.size(), false) {}

void RulesJudge::rebase(const commonroad::RouteRules& rules) {
  lines_ = rules.lines();
  stood_.assign(lines_.size(), false);
  // A front the new path does not hold crosses no line at the next step.
  Projection p;
  front_s_ = path_.project(last_.x + half_length_ * std::cos(last_.theta), last_.y + half_length_ * std::sin(last_.theta),
                           p) == PlanStatus::Ok
                 ? p.s
                 : std::numeric_limits<double>::infinity();
}

void RulesJudge::observe(int step, const EgoSample& e) {
  const std::optional<double> limit = limits_.at({e.x, e.y});
  const bool over = limit && std::fabs(e.v) > *limit + kSpeedTolerance;
  if (over) ++counts_.speed_steps;
  if (first_ && over) counts_.start_over = true;
  Projection p;
  const double front = path_.project(e.x + half_length_ * std::cos(e.theta), e.y + half_length_ * std::sin(e.theta), p) ==
                               PlanStatus::Ok
                           ? p.s
                           : front_s_;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const commonroad::RouteStopLine& line = lines_[k];
    const double gap = line.s - front;
    if (line.stop_sign && std::fabs(e.v) <= kStandSpeed && gap >= 0.0 && gap <= kStandWindow) stood_[k] = true;
    if (first_ || !(front_s_ <= line.s && front > line.s)) continue;
    for (const int id : line.lights) {
      const commonroad::LightColor c = sc_.lights.at(id).color_at(step);
      if (c == commonroad::LightColor::Red || c == commonroad::LightColor::RedYellow) {
        ++counts_.red_crossings;
        break;
      }
    }
    if (line.stop_sign && !stood_[k]) ++counts_.stop_sign_misses;
  }
  front_s_ = front;
  last_ = e;
  first_ = false;
}

}  // namespace rtplan::sim
