#pragma once
/// The closed loop's exchange over DDS with a separate `rtplan node`: publishes the
/// reference path (transient-local, so a restarted node gets it), then per cycle the
/// acceleration, obstacles and goal, waits for their acknowledgement, publishes the ego
/// state and waits for the trajectory with that state's stamp until the deadline.
#include <chrono>
#include <memory>

#include "dds/dds_entities.hpp"
#include "dds/message_buffers.hpp"
#include "dds/wire_exchange.hpp"
#include "sim/plan_exchange.hpp"

namespace rtplan::dds {

/// Options of the DDS exchange.
struct DdsExchangeOptions {
  int domain = -1;               ///< -1: ROS_DOMAIN_ID, else 0
  double deadline_s = 0.5;       ///< a trajectory later than this after the state is missed [s]
  double node_wait_s = 20.0;     ///< how long start() waits for a node to appear and initialise [s]
  double pace_s = 0.0;           ///< cycles start at least this far apart in wall time (0: as fast as the node answers) [s]
  std::string trajectory_topic = "/planning/trajectory";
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

private:
  struct Endpoints;
  bool wait_initialised(const TimeMsg& stamp, std::string& error);
  DdsExchangeOptions opt_;
  std::unique_ptr<Endpoints> io_;
  ReferenceBuffer reference_;
  InputMessages inputs_;
  double wheelbase_ = 0.0, dt_ = 0.1;
  double epoch_ = 0.0;  ///< wall-clock origin of this run's stamps [s]
  std::vector<double> round_trips_us_;
  std::chrono::steady_clock::time_point next_cycle_{};
};

}  // namespace rtplan::dds
