#pragma once
/// A stand-in primary planner for `rtplan sim --dds --primary MODE`: rtplan's own plan
/// (NodeCore on the cycle's messages) that misbehaves on purpose from `fault_time` on:
///   ok          never (replays rtplan's plan)
///   stale       stops publishing
///   infeasible  accelerations of twice the vehicle's a_max
///   collide     positions bent into the obstacle where plan and prediction come closest
///   garbage     NaN positions and empty messages, alternately
///   alternate   good and NaN, alternately (the supervisor must not flap)
/// With `points` > 0 it sends each trajectory as a real primary does (Autoware: 100 to 200
/// points at varying spacing): that many points over the plan's time span, spaced more
/// widely as time goes on, interpolated from the (faulted) plan.
#include <memory>
#include <string>
#include <vector>

#include "dds/node_core.hpp"
#include "sim/transport/wire_exchange.hpp"

namespace rtplan::dds {

/// The misbehaving primary.
class PrimaryStandIn {
public:
  /// Throws std::invalid_argument for an unknown mode.
  PrimaryStandIn(const std::string& mode, double fault_time, const PlannerConfig& node_config, std::size_t points = 0);
  bool start(const ReferencePathMsg& reference) { return node_->on_reference(reference); }
  /// The primary of the cycle at simulation time `t`, or nullptr (nothing published).
  const TrajectoryMsg* make(const InputMessages& in, double t);
  /// True once the fault has been applied to some published cycle (or withheld one).
  [[nodiscard]] bool faulty() const { return faulty_; }
  [[nodiscard]] const std::string& mode() const { return mode_; }

private:
  void collide(const InputMessages& in);
  void densify();
  std::string mode_;
  double fault_time_;
  std::unique_ptr<NodeCore> node_;
  std::vector<TrajectoryPointMsg> points_;
  std::size_t dense_count_ = 0;  ///< points sent per trajectory; 0: the plan's own
  std::vector<TrajectoryPoint> grid_;   ///< the plan's points, decoded for densify()
  std::vector<TrajectoryPoint> dense_points_;
  std::vector<TrajectoryPointMsg> dense_;
  TrajectoryMsg msg_{};
  int faults_ = 0;
  bool faulty_ = false;
};

}  // namespace rtplan::dds
