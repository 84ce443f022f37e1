#pragma once
/// The closed loop's exchange over DDS with a separate `rtplan node`: publishes the
/// reference path (transient-local, so a restarted node gets it), then per cycle the
/// acceleration, obstacles and goal, waits for their acknowledgement, publishes the ego
/// state and waits for the trajectory with that state's stamp until the deadline.
#include <chrono>
#include <memory>

#include "dds/dds_entities.hpp"
#include "dds/message_buffers.hpp"
#include "sim/transport/primary_stand_in.hpp"
#include "dds/supervisor_core.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "sim/plan_exchange.hpp"

namespace rtplan::dds {

/// Options of the DDS exchange.
struct DdsExchangeOptions {
  int domain = -1;               ///< -1: ROS_DOMAIN_ID, else 0
  double deadline_s = 0.5;       ///< a trajectory later than this after the state is missed [s]
  double node_wait_s = 20.0;     ///< how long start() waits for a node to appear and initialise [s]
  double pace_s = 0.0;           ///< cycles start at least this far apart in wall time (0: as fast as the node answers) [s]
  std::string trajectory_topic = "/planning/trajectory";
  /// Non-empty: a supervisor is in the loop, fed by a stand-in primary in this mode (see
  /// PrimaryStandIn); the ego follows the supervisor's /control/trajectory.
  std::string primary_mode;
  double fault_time_s = 3.0;  ///< simulated time the stand-in starts misbehaving [s]
  std::size_t primary_points = 0;  ///< points per stand-in trajectory, varying spacing; 0: its plan's own
  /// The route as Autoware's Path (on the node's path topic, every point at the sampled top
  /// speed) instead of rtplan_msgs/ReferencePath: the node then plans on its own settings.
  bool autoware_path = false;
};

/// The simulation's side of the DDS bridge.
class DdsExchange final : public sim::PlanExchange {
public:
  explicit DdsExchange(const DdsExchangeOptions& options);
  ~DdsExchange() override;
  std::string start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                    std::span<const Point2> right) override;
  sim::ExchangeResult plan(const PlannerInput& input, double t, Trajectory& trajectory) override;
  /// Round-trip times of the cycles so far (state written -> trajectory taken) [us].
  [[nodiscard]] const std::vector<double>& round_trips_us() const { return round_trips_us_; }
  /// With a supervisor: the fault, its detection latency and the states seen.
  [[nodiscard]] std::string summary() const override;

private:
  struct Endpoints;
  bool wait_initialised(const TimeMsg& stamp, std::string& error);
  void publish_primary(double t);
  void observe_state(int state, const std::string& message);
  DdsExchangeOptions opt_;
  std::unique_ptr<Endpoints> io_;
  ReferenceBuffer reference_;
  PathBuffer path_;  ///< the route as an Autoware Path (DdsExchangeOptions::autoware_path)
  /// The node's Diagnostics.reference_id for the path this simulation sent (0: not known).
  std::uint64_t sent_reference_id_ = 0;
  InputMessages inputs_;
  double wheelbase_ = 0.0, dt_ = 0.1;
  double epoch_ = 0.0;  ///< wall-clock origin of this run's stamps [s]
  std::vector<double> round_trips_us_;
  std::chrono::steady_clock::time_point next_cycle_{};
  std::unique_ptr<PrimaryStandIn> stand_in_;
  int cycle_ = 0, fault_cycle_ = -1, detect_cycle_ = -1, last_state_ = -1;
  std::chrono::steady_clock::time_point fault_wall_{};
  double detect_ms_ = 0.0;
  std::string transitions_, detect_reason_;
};

}  // namespace rtplan::dds
