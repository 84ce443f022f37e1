#pragma once
/// Closed-loop simulation of one CommonRoad planning problem with rtplan.
/// Each cycle plans from the state the ego reached, which is step 1 of the previous plan:
/// the simulation assumes a perfect tracking controller, so measured and planned states
/// agree and re-planning from the measured state is the honest and simplest choice.
/// Obstacles follow their recorded trajectories and exist only within their recorded time
/// span; the planner gets their recorded future as prediction (beyond it, the last pose).
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "sim/ego_sample.hpp"
#include "sim/lane_prediction.hpp"
#include "sim/rules_judge.hpp"
#include "sim/plan_exchange.hpp"
#include "sim/run_outcome.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::sim {

/// What one cycle was asked and what it chose (trace.csv), to explain a run.
struct CycleTrace {
  int step = 0;                   ///< scenario time step of the cycle
  int status = 0;                 ///< PlanStatus
  double s = 0.0, d = 0.0;        ///< ego position on the reference path [m]
  double kappa_r = 0.0, dkappa_r = 0.0;  ///< the path's curvature there [1/m] and its slope [1/m^2]
  double v_des = 0.0;             ///< desired speed given to the planner [m/s]
  double d_target = 0.0;          ///< lateral target [m]
  std::optional<LongitudinalTarget> target{};  ///< arrival target, if any
  int selected = -1;              ///< selected candidate, -1 the fallback
  double tau = 0.0, d_end = 0.0, v_end = 0.0;  ///< its end-state samples [s, m, m/s]
  CostTerms cost{};               ///< its cost terms
  std::uint32_t candidates = 0, feasible = 0;  ///< generated and feasible candidates
  std::array<std::uint32_t, kRejectReasonCount> rejections{};  ///< rejected per reason
  int blocking_obstacle = -1;     ///< CommonRoad id of the obstacle most candidates collide with, -1 none
  std::optional<double> speed_limit{};  ///< the posted limit at the ego's position, if any [m/s]
  int closed_lines = 0;           ///< closed windows of stop lines ahead given to the planner
  bool rules_broken = false;      ///< the plan breaks a rule to avoid a collision (PlannerOutput::rules_broken)
  int lines_passed = 0;           ///< stop lines too close to stand before, driven through (PlannerOutput::stop_lines_passed)
};

/// The configuration of a campaign's row (`python3 -m rtplan.campaign --grid`): its folder
/// in the campaign and the values it set; `rtplan sim`'s rows have none.
struct RunConfig {
  std::string id;  ///< the configuration's folder below the campaign's output ("c0", "c1", ...)
  /// The grid's settings, key ("sampling.t_max") and value as a JSON literal ("4.5", "true").
  std::vector<std::pair<std::string, std::string>> values;
};

/// One agent of a multi-agent run (sim/multi_agent.hpp): a dynamic obstacle driven by its
/// own planner, or one that stays recorded (`driven` false, `message` says why).
struct AgentResult {
  int id = 0;         ///< its CommonRoad obstacle id
  std::string type;   ///< its CommonRoad obstacle type ("car", "pedestrian", ...)
  bool driven = false;
  RunOutcome outcome = RunOutcome::Error;  ///< how its run ended (driven ones)
  std::string message;
  int steps = 0;      ///< steps it drove
  std::optional<double> time_to_goal_s{};  ///< [s]
  std::vector<EgoSample> states;           ///< its driven states, one per step from its first
  int first_step = 0;                      ///< the scenario step of states[0]
  std::vector<std::vector<Point2>> plans;  ///< its chosen trajectory per cycle (every other point)
};

/// The work of a multi-agent run: every vehicle's cycles and the wall time of the steps.
struct AgentThroughput {
  std::size_t vehicles = 0;        ///< the ego and the driven agents
  std::size_t vehicle_cycles = 0;  ///< planner cycles of all of them
  std::uint64_t candidates = 0;    ///< candidates of those cycles
  double plan_s = 0.0;             ///< wall time of the planning of all steps [s]
  double step_ms_median = 0.0, step_ms_max = 0.0;  ///< per simulated step, all vehicles planned [ms]
  /// Vehicle-pair cycles where the signs of their approaches gave the right of way (the rest:
  /// the first to arrive).
  std::size_t yields_by_sign = 0;
};

/// A run among live traffic (`rtplan sim --traffic sumo`): what the simulator did with its
/// vehicles and what its steps cost apart from the planning.
struct TrafficReport {
  std::string simulator = "sumo";
  int seed = 0;                    ///< the simulator's random seed
  std::size_t vehicles = 0;        ///< vehicles seen during the run (the ego not counted)
  std::size_t most_vehicles = 0;   ///< the most in one step
  std::size_t arrived = 0;         ///< left the network at their routes' end
  /// "id@step" of each vehicle the simulator teleported (it leaves and comes back elsewhere:
  /// a new obstacle from then on).
  std::vector<std::string> teleported;
  /// SUMO ids of the vehicles taken out where the ego was inserted (within the protection
  /// margin of its footprint: the simulator had put them where the planning problem starts).
  std::vector<std::string> removed_at_start;
  std::size_t recorded = 0;        ///< the file's dynamic obstacles that stay recorded (pedestrians, ...)
  int ego_insertions = 0;          ///< more than one: the simulator dropped the ego at its route's end
  double traffic_ms_median = 0.0, traffic_ms_max = 0.0;  ///< per step: the ego moved, a step, every vehicle read [ms]
  double plan_ms_median = 0.0, plan_ms_max = 0.0;        ///< per step: prediction and planning [ms]
};

/// Outcome and figures of one run (the fields of summary.json).
struct SimResult {
  std::string scenario;           ///< file name without .xml (made unique in a batch where two files share it)
  std::string file;               ///< the scenario file as given on the command line
  /// A digest of what the run was made from (the configuration, the options, the file's
  /// bytes): `--resume` reuses a record only of the same.
  std::string inputs;
  std::string benchmark_id;
  int planning_problem = 0;
  /// This run's folder below the output folder: the scenario's name, and below it
  /// pp<id> when the file has several planning problems (set by run_closed_loop).
  std::string run_dir;
  RunOutcome outcome = RunOutcome::Error;  ///< how the run ended
  std::string message;            ///< what happened, for error and failures
  int steps = 0;
  std::optional<double> time_to_goal_s{};           ///< [s]; none when the goal was not reached
  std::optional<double> min_obstacle_distance_m{};  ///< [m]; none without an obstacle in reach
  double max_abs_lat_accel = 0.0;  ///< [m/s^2]
  double max_abs_jerk = 0.0;       ///< [m/s^3]
  double cycle_time_us_median = 0.0;
  double cycle_time_us_max = 0.0;
  int deadline_misses = 0;        ///< cycles whose plan did not arrive in time (exchange only)
  RuleCounts rules{};             ///< the traffic rules the drive broke, by the sim's own judge (sim/rules_judge.hpp)
  std::string exchange_summary;   ///< PlanExchange::summary() at the end of the run
  std::optional<RunConfig> campaign_config{};  ///< a campaign's configuration of this row, if any
  std::vector<AgentResult> agents;  ///< a multi-agent run's agents (empty: recorded traffic)
  std::optional<AgentThroughput> throughput{};  ///< a multi-agent run's work
  std::optional<TrafficReport> traffic{};       ///< a run among live traffic
  std::vector<EgoSample> ego;     ///< driven states, one per step
  std::vector<int> statuses;      ///< PlanStatus per cycle
  std::vector<CycleTrace> trace;  ///< one per cycle
  std::vector<Point2> reference;  ///< the route's reference path polyline
  std::vector<Point2> left, right;  ///< road boundaries
  std::vector<Trajectory> candidates;  ///< every candidate of the first cycle (for the snapshot)
  std::vector<double> candidate_costs;  ///< their total costs (+inf rejected)
  std::vector<std::vector<Trajectory>> plans;  ///< the selected trajectory of every cycle
  /// Per cycle: every candidate's (x, y) polyline and its total cost (+inf rejected), for the replay.
  std::vector<std::vector<std::vector<Point2>>> cycle_candidates;
  std::vector<std::vector<double>> cycle_costs;
  std::vector<std::vector<std::uint8_t>> cycle_reasons;  ///< per cycle each candidate's RejectReason (0: feasible)
  PlannerConfig config{};  ///< the configuration the planner ran with (after the reference retries)
  /// The planner inputs of the first SimOptions::record_cycles cycles (owning their obstacles).
  struct RecordedInput {
    PlannerInput input;  ///< its goal region is cleared (its slices belong to the run)
    std::vector<rtplan::Obstacle> obstacles;
    std::vector<SpeedLimit> limits;  ///< the cycle's rules (input.rules is cleared: its spans end with the cycle)
    std::vector<StopLine> lines;
    bool goal_in_horizon = false;  ///< the cycle had a goal region whose window met the horizon
    /// With goal_in_horizon: input.goal's slices (its span is cleared: the slices belong to
    /// the run); without, input.goal is cleared and the input carries what pursuit derived.
    std::vector<GoalSlice> goal_slices;
  };
  std::vector<RecordedInput> recorded;
  /// With SimOptions::record_every_cycle: the run and every cycle as frames of the cycle
  /// record (sim/cycle_record.hpp), written as the run's cycles.bin.
  std::string cycle_record;
};

/// Which dynamic obstacles a multi-agent run drives, and their goals' tolerances.
struct AgentSelection {
  enum class Kind { All, Nearest, Ids } kind = Kind::All;
  std::size_t count = 0;  ///< Nearest: how many, nearest to the ego's start first
  std::vector<int> ids;   ///< Ids: these obstacles
  double goal_length = 10.0;  ///< the goal area about the record's last pose, along its heading [m]
  double goal_width = 4.0;    ///< across it [m]
  double goal_time = 2.0;     ///< the goal's time window: the record's end +- this [s]
  std::size_t min_record_steps = 10;  ///< a shorter record stays recorded
  /// Where two vehicles' plans meet, the first to get there goes and predicts the other to
  /// hold its position (false: each sees every other's plan, and crossing routes can stall).
  bool right_of_way = true;
  /// Plans that meet at headings closer than this follow each other: no right of way [rad] (30 degrees).
  double same_direction = 0.5235987755982988;
};

/// Options of the closed loop.
struct SimOptions {
  PlannerConfig config{};
  int max_steps = 2000;  ///< hard bound on the cycles
  int record_cycles = 0;  ///< keep the inputs of this many first cycles in SimResult::recorded
  int record_from = 0;    ///< ... from the cycle of this scenario step on
  /// Record every cycle's inputs and plan in SimResult::cycle_record (`--record-every-cycle`;
  /// the ego planning in-process only).
  bool record_every_cycle = false;
  /// Write each run's snapshot.svg and replay.html (`--no-plots`: not; a campaign of
  /// thousands of runs, whose replays take 10-40 MB each).
  bool plots = true;
  /// Plans through this exchange instead of in-process (not owned; nullptr: in-process).
  /// A missed plan keeps the ego on the previous trajectory, one step further each time.
  PlanExchange* exchange = nullptr;
  /// How far the footprint may reach outside the map's lanelets before the run is off the
  /// road [m] (the judge's numeric slack; the planner plans with its own road_tolerance).
  double road_tolerance = 0.1;
  /// Relative slack on the friction circle when the judge measures a step between two
  /// states (speed and heading change over dt) [-]: a smooth plan sampled at dt measures a
  /// little above its points' own accelerations.
  double friction_slack = 0.05;
  /// Obey the map's traffic rules (speed limits, lights, stop signs: commonroad/route_rules);
  /// false drives as if the map had none (`rtplan sim --ignore-rules`, for comparison).
  bool traffic_rules = true;
  /// Checked before every step (not owned; nullptr: never): once set, the run ends as
  /// `interrupted` (SIGTERM during a long run is honoured within a step).
  const std::atomic<bool>* stop = nullptr;
  /// Drive these dynamic obstacles by their own planners (run_multi_agent); none: recorded.
  std::optional<AgentSelection> agents{};
  /// Threads a multi-agent step plans and judges its vehicles on (the result is the same for any).
  unsigned agent_threads = 1;
  /// The obstacles' future the planner gets: the record's, or the prediction model's from
  /// each present state (`--prediction model`; live traffic always has the model).
  PredictionSource prediction = PredictionSource::Recorded;
  PredictionSettings prediction_settings{};  ///< the model's
};

/// Initialises the planner on the route with the ladder of sim/init_ladder.hpp; `cfg` is left
/// as the configuration the planner runs with.
PlanStatus init_planner(Planner& planner, PlannerConfig& cfg, const commonroad::Route& route);

/// The folder of run `index` of `scenario` below the output folder (SimResult::run_dir).
std::string run_dir(const commonroad::Scenario& scenario, std::size_t index);

/// Runs problem `problem_index` of `scenario` to its end.
SimResult run_closed_loop(const commonroad::Scenario& scenario, std::size_t problem_index, const SimOptions& options);

}  // namespace rtplan::sim
