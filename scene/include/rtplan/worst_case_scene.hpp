#pragma once
/// The constructed worst case (issue 43, docs/wcet.md): a cycle built to drive every cost of
/// `Planner::plan` to this build's capacities at the given configuration. The longest
/// reference path the capacity holds (kMaxPathPoints points over 90 % of the reference
/// samples' length, gently curved) with its road; an arrival target (its profiles on top of
/// the grid), a goal region of kMaxGoalSlices slices within reach and a speed limit that
/// rejects the fastest end speeds (so that the pass that may break a rule runs too); and
/// kMaxObstacles obstacles, all within reach: one that covers the road at the horizon's last
/// step only (every candidate and every fallback meets it there, after every earlier step
/// was checked: nothing is free, so pruning evaluates everything, all four passes run and the
/// fallback is an emergency), the others standing just beside the road along the whole reach
/// (every step's broad phase passes them, every narrow test clears them); the ego starts
/// beyond the widest lateral sample, where the road's quick check leaves its footprints to
/// its corner-by-corner test. Freestanding.
#include <span>

#include "rtplan/planner_config.hpp"
#include "rtplan/planner_input.hpp"

namespace rtplan {

/// The scene: what `init` takes and the cycle's input (views into static storage, valid until
/// the next call).
struct WorstCaseScene {
  std::span<const Point2> path;
  std::span<const Point2> left;
  std::span<const Point2> right;
  PlannerInput input{};
};

/// The configuration the construction is planned with: the defaults, with the pass that may
/// break a rule allowed (RulesConfig::break_to_avoid_collision, off by default), so that the
/// count bounds either setting.
inline PlannerConfig worst_case_config() {
  PlannerConfig config{};
  config.rules.break_to_avoid_collision = true;
  return config;
}

/// The constructed worst case for `config` (its horizon, sampling and reference spacing).
WorstCaseScene worst_case_scene(const PlannerConfig& config);

}  // namespace rtplan
