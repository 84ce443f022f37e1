#pragma once
/// The closed loop's exchange through rtplan's messages without DDS: every input is encoded
/// as the simulation would publish it, handed to the node's NodeCore, and the trajectory
/// decoded as the simulation would receive it. `rtplan sim --dds` must equal this bit for
/// bit; the difference to the plain in-process run is what the messages round (float32
/// speeds, headings as quaternions, curvature through the wheel angle).
#include <memory>
#include <vector>

#include "dds/message_buffers.hpp"
#include "dds/node_core.hpp"
#include "sim/plan_exchange.hpp"

namespace rtplan::dds {

/// Encodes the cycle's inputs into messages (the simulation's side).
class InputMessages {
public:
  void fill(const PlannerInput& input, double t, double dt);
  OdometryMsg odometry{};
  AccelMsg acceleration{};
  GoalMsg goal{};
  std::vector<GoalSliceMsg> goal_slices = std::vector<GoalSliceMsg>(kMaxGoalSlices);  ///< what `goal` refers to
  std::vector<SpeedLimitMsg> speed_limits = std::vector<SpeedLimitMsg>(kMaxSpeedLimits);  ///< likewise
  std::vector<StopLineMsg> stop_lines = std::vector<StopLineMsg>(kMaxStopLines);          ///< likewise
  ObjectsBuffer objects;
};

/// In-process exchange through NodeCore.
class WireExchange final : public sim::PlanExchange {
public:
  explicit WireExchange(const PlannerConfig& node_config) : node_config_(node_config) {}
  std::string start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                    std::span<const Point2> right) override;
  sim::ExchangeResult plan(const PlannerInput& input, double t, Trajectory& trajectory) override;

private:
  PlannerConfig node_config_;
  std::unique_ptr<NodeCore> node_;
  ReferenceBuffer reference_;
  InputMessages inputs_;
  double wheelbase_ = 0.0;
  double dt_ = 0.1;
};

}  // namespace rtplan::dds
