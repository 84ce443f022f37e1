#pragma once
/// One vehicle's closed loop, in steps: the ego of `rtplan sim`, or an agent of a
/// multi-agent run (sim/multi_agent.hpp), which drives every vehicle step by step from one
/// snapshot of the scene.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/junction_priority.hpp"
#include "commonroad/route_rules.hpp"
#include "commonroad/scenario.hpp"
#include "sim/closed_loop.hpp"
#include "sim/goal_slices.hpp"
#include "sim/road_judge.hpp"
#include "sim/route_window.hpp"
#include "sim/scene_obstacles.hpp"

namespace rtplan::sim {

/// How far the sampled speeds reach beyond the speed a run cruises at (the goal's, or the
/// one its deadline asks for) [m/s].
inline constexpr double kCruiseHeadroom = 5.0;

/// What differs between the ego and an agent.
struct VehicleRole {
  /// The desired speed per scenario step from `speeds_from_step` on, the last one beyond
  /// (an agent's recorded speeds) [m/s]; empty: the ego's cruise speed.
  std::vector<double> desired_speeds;
  int speeds_from_step = 0;
  bool keep_candidates = true;  ///< every cycle's candidates for the replay (the ego's, not an agent's)
  std::optional<double> length{}, width{};  ///< the footprint when not the configuration's [m]
  const char* name = "ego";  ///< how its messages name it
  int ego_obstacle = -1;     ///< the ego's obstacle id in a multi-agent scene (messages name it "the ego")
};

/// The curvature [1/m] a CommonRoad state starts with: its yaw rate over its speed, within
/// +-kappa_max; 0 without a yaw rate or at a standstill.
double initial_curvature(const commonroad::State& s, double kappa_max);

/// The closed loop of one vehicle: start(), then per step prepare(), plan(), advance() and
/// judge() until one says the run ended; result() then gives it.
class VehicleRun {
public:
  VehicleRun(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp, std::string run_dir,
             const SimOptions& opt, VehicleRole role = {});

  /// Route, planner and the first state's judgement; false: the run ended.
  bool start();
  /// Goal reached, time-out or stop before the cycle of `step`; false: the run ended.
  bool prepare(int step);
  /// The cycle of `step`: input, plan, record; false: the planner's error ended the run.
  bool plan(int step);
  /// The vehicle reaches step 1 of its plan (a perfect tracking controller).
  void advance(int step);
  /// The state of step + 1: collision, a jump or off the road; false: the run ended.
  bool judge(int step);
  /// Ends the run now (with `outcome` and `message`) unless it has ended.
  void end(RunOutcome outcome, const std::string& message);

  [[nodiscard]] bool running() const { return !ended_; }
  [[nodiscard]] const EgoSample& state() const { return ego_; }
  /// The trajectory of the last cycle's plan (empty before the first).
  [[nodiscard]] const Trajectory& last_plan() const { return out_->trajectory; }
  [[nodiscard]] const commonroad::PlanningProblem& problem() const { return pp_; }
  [[nodiscard]] const PlannerConfig& config() const { return cfg_; }
  /// The last step its run may reach (its goals' time windows' end).
  [[nodiscard]] int end_step() const { return end_step_; }
  /// Candidates of the last cycle.
  [[nodiscard]] std::uint32_t candidate_count() const { return out_->candidate_count; }
  /// The obstacle its last judged step collided with, if any.
  [[nodiscard]] std::optional<int> collided_with() const { return collided_with_; }
  /// How the run ended and why (once it has).
  [[nodiscard]] RunOutcome outcome() const { return res_.outcome; }
  [[nodiscard]] const std::string& message() const { return res_.message; }
  /// Obstacle `id` may drive up to `v` [m/s] (a live vehicle of a multi-agent scene, whose
  /// record does not bound it): the reach filter keeps it in view accordingly.
  void assume_speed(int id, double v) { scene_->assume_speed(id, v); }
  /// These obstacles are predicted to hold their position in the next cycles (SceneObstacles::hold).
  void hold(std::vector<int> ids) { scene_->hold(std::move(ids)); }
  /// The scenario's obstacles changed (vehicles came or went: live traffic): its view of
  /// them is prepared again (the prediction model stays; assume_speed and hold do not).
  void scene_changed();
  /// The right of way its route's signs give a meeting at arc length s of its path (Unsigned
  /// with traffic_rules off).
  [[nodiscard]] commonroad::ApproachRank approach_rank(double s) const { return priorities_.at(s); }
  /// The result; once, after the run ended.
  SimResult result();

private:
  std::string setup();
  /// Ends the run at step 0 if the initial state already meets a goal (goal reached, or what
  /// step 0's judge finds), though `why_no_drive` (setup's error) leaves nothing to drive on;
  /// whether it did.
  bool started_in_goal(const std::string& why_no_drive);
  /// `c` with the vehicle's own length and width where its role gives them.
  PlannerConfig with_role_size(PlannerConfig c) const;
  std::string init_on_route(const PlannerConfig& base, commonroad::Route& route);
  /// Where the route has no tube the car fits in (route_window.hpp): a window onto it, from
  /// the start; whether one was placed (else the planner and cfg_ are as init_on_route left them).
  bool open_route_window(const PlannerConfig& base, commonroad::Route& route);
  /// Moves the route window on when the car nears its end, and what hangs on the path with it.
  void follow_route_window();
  /// How far along the whole route the goal lies ahead of p (the car), while it lies beyond the
  /// route window [m]; none otherwise (the planner's pursuit sees it).
  std::optional<double> route_to_goal(Point2 p) const;
  /// The speed that covers the route to a goal beyond the window within kDeadlineShare of
  /// the time left in its interval (the cruise speed the run asks for at least) [m/s]; 0: none.
  double deadline_speed(int step, Point2 p) const;
  double desired_speed(int step) const;
  PlanStatus plan_cycle(int step);
  void trace_cycle(int step, PlanStatus st, const PlannerInput& in, const Projection& here);
  PlanStatus exchange_plan(const PlannerInput& in, int step);
  int blocking_obstacle() const;
  void record_cycle();
  std::optional<RunOutcome> check_step(int step);
  std::string collision_message(int step, const Proximity& near) const;
  double goal_middle_s() const;
  std::string timeout_message(int step) const;
  std::string goal_conflict() const;
  std::string reference_message(PlanStatus st, const commonroad::Route& route) const;
  double reach() const;

  const commonroad::Scenario& sc_;
  const commonroad::PlanningProblem& pp_;
  const SimOptions& opt_;
  VehicleRole role_;
  SimResult res_;
  PlannerConfig cfg_{};
  std::unique_ptr<Planner> planner_ = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out_ = std::make_unique<PlannerOutput>();
  std::unique_ptr<SceneObstacles> scene_ = std::make_unique<SceneObstacles>(sc_, pp_);
  std::unique_ptr<LanePredictor> predictor_;  ///< the prediction model (SimOptions::prediction), else none
  std::vector<rtplan::Obstacle> obstacles_;
  std::unique_ptr<RoadJudge> judge_;
  commonroad::RouteRules rules_{};     ///< the map's rules along the route (none with traffic_rules off)
  commonroad::RoutePriorities priorities_{};  ///< the right of way at its junctions (none with traffic_rules off)
  commonroad::CycleRules cycle_rules_{};  ///< this cycle's, which the planner's input views
  std::unique_ptr<RulesJudge> rules_judge_;  ///< the sim's own judge of them
  GoalSlices goal_slices_{};  ///< the first goal state's position along the reference
  std::unique_ptr<RouteWindow> window_;  ///< the window onto the route, where it needs one
  PlannerConfig window_base_{};          ///< the settings each window is prepared from
  commonroad::Route window_route_;       ///< the current window's route
  bool window_moved_ = false;            ///< the planner's path is no longer the run's first
  double window_tried_at_ = -kWindowStep;  ///< where on the path a move found no window [m]
  std::optional<double> goal_route_arc_;  ///< where the goal lies along the whole route [m]
  EgoSample ego_{};
  std::vector<double> cycle_us_;
  std::size_t held_ = 0;  ///< steps the ego follows the previous plan after missed deadlines
  std::string exchange_message_;
  double v_des_ = 8.0;
  EgoSample jump_from_{};  ///< the state before the last step of a plan
  double jump_ = 0.0;      ///< that step's motion_excess: > 0 a jump [m]
  double step_accel_ = 0.0;  ///< the acceleration that step needed (step_acceleration) [m/s^2]
  int end_step_ = 0;
  std::string end_message_;
  std::optional<int> collided_with_{};
  bool ended_ = false;
};

}  // namespace rtplan::sim
