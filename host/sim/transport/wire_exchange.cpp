#include "sim/transport/wire_exchange.hpp"

#include <string>

namespace rtplan::dds {
namespace {

/// Simulated time t is stamped kEpoch + t [s]: a stamp of zero means "never set" on the wire.
constexpr double kEpoch = 1.0;

}  // namespace

void InputMessages::fill(const PlannerInput& input, double t, double dt) {
  const TimeMsg stamp = to_time(t);
  encode_state(input.ego, stamp, odometry, acceleration);
  encode_goal(input, stamp, goal_slices, goal);
  encode_rules(input.rules, speed_limits, stop_lines, goal);
  objects.fill(input.obstacles, dt, stamp);
}

std::string WireExchange::start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                                std::span<const Point2> right) {
  node_ = std::make_unique<NodeCore>(node_config_);
  reference_.fill(reference, left, right, config, to_time(0.0));
  wheelbase_ = config.vehicle.wheelbase;
  dt_ = config.horizon.dt;
  if (!node_->on_reference(reference_.msg())) return std::string("node rejected the reference path: ") + node_->diagnostics().message;
  return "";
}

sim::ExchangeResult WireExchange::plan(const PlannerInput& input, double t, Trajectory& trajectory) {
  inputs_.fill(input, kEpoch + t, dt_);
  const NodeInputs in{&inputs_.odometry, &inputs_.acceleration, &inputs_.objects.msg(), &inputs_.goal};
  sim::ExchangeResult r;
  const bool planned = node_->cycle(in);
  r.status = static_cast<PlanStatus>(node_->diagnostics().status);
  r.message = node_->diagnostics().message;
  if (!planned) return r;
  DecodeError err;
  if (!decode_trajectory(node_->trajectory(), wheelbase_, trajectory, err)) {
    r.status = PlanStatus::InvalidInput;
    r.message = std::string("trajectory: ") + err.what;
  }
  return r;
}

}  // namespace rtplan::dds
