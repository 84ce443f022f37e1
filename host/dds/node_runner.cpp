#include "dds/node_runner.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "dds/dds_entities.hpp"
#include "dds/diagnostic_array.hpp"
#include "dds/input_readers.hpp"
#include "dds/lockstep.hpp"
#include "dds/node_core.hpp"

namespace rtplan::dds {
namespace {

using Clock = std::chrono::steady_clock;

/// The node's DDS entities.
struct NodeEndpoints {
  explicit NodeEndpoints(const NodeOptions& opt)
      : participant(resolve_domain(opt.domain)), in(participant, opt.path_topic.c_str()) {
    const TopicNames names;
    trajectory = participant.writer(participant.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, opt.trajectory_topic), {4, false});
    // Diagnostics are events (a rejected input, a stale state): kept until acknowledged, 32
    // deep, so that a burst on a loaded machine does not overwrite one a reader has not got.
    diagnostics = participant.writer(participant.topic(rtplan_msgs_msg_dds__Diagnostics__desc, names.diagnostics), {32, false});
    // The same, as ROS's diagnostic_msgs/DiagnosticArray for the monitoring tools.
    ros_diagnostics = participant.writer(participant.topic(diagnostic_msgs_msg_dds__DiagnosticArray__desc, names.ros_diagnostics), {32, false});
  }
  Participant participant;
  InputReaders in;
  dds_entity_t trajectory, diagnostics, ros_diagnostics;
};

/// One node: endpoints, the decoding and planning core, and the stale-state timer.
class Node {
public:
  explicit Node(const NodeOptions& opt) : opt_(opt), io_(opt), core_(std::make_unique<NodeCore>(opt.config, opt.stamps)) {}

  NodeStats run(const std::atomic<bool>& stop) {
    last_state_ = last_brake_ = Clock::now();
    while (!stop.load()) {
      io_.in.wait(DDS_MSECS(20));
      take_reference();
      take_state();
      check_stale();  // also under a stream of states that are all rejected
    }
    return stats_;
  }

private:
  /// A new reference from either source: rtplan's ReferencePath or an Autoware Path.
  void take_reference() {
    if (const Loan<ReferencePathMsg> ref(io_.in.reference, true); ref.get() != nullptr) {
      stats_.reference_inits += core_->on_reference(*ref.get()) ? 1 : 0;
      report_reference();
    }
    if (const Loan<PathMsg> path(io_.in.path, true); path.get() != nullptr) {
      stats_.reference_inits += core_->on_path(*path.get()) ? 1 : 0;
      report_reference();
    }
  }
  void report_reference() {
    publish_diagnostics();
    if (opt_.verbose) std::fprintf(stderr, "rtplan node: reference path: %s\n", core_->diagnostics().message);
  }

  /// Whether the companions of `state`'s stamp arrived within the lockstep's wait. Out of
  /// step the wait is one look, but not for a state whose companions at hand are too old
  /// for it (the cycle would be rejected as stale): the simulation writes the state's own
  /// just before the state, and they may be in flight (dds.node_faults failed so once).
  bool wait_for_companions(const OdometryMsg& state) {
    if (io_.in.wait_for_stamp(state.header.stamp, lockstep_.wait_s())) return true;
    if (lockstep_.in_step()) return false;
    const Loan<AccelMsg> accel(io_.in.acceleration, false);
    const Loan<ObjectsMsg> objects(io_.in.objects, false);
    const Loan<GoalMsg> goal(io_.in.goal, false);
    return companion_too_old(stamps_of({&state, accel.get(), objects.get(), goal.get()}), opt_.stamps) &&
           io_.in.wait_for_stamp(state.header.stamp, lockstep_.step_wait_s());
  }

  /// A cycle when a state arrived; false when none did.
  bool take_state() {
    const Loan<OdometryMsg> state(io_.in.state, true);
    if (state.get() == nullptr) return false;
    if (lockstep_.enabled()) lockstep_.found(wait_for_companions(*state.get()));
    const Loan<AccelMsg> accel(io_.in.acceleration, false);
    const Loan<ObjectsMsg> objects(io_.in.objects, false);
    const Loan<GoalMsg> goal(io_.in.goal, false);
    ++stats_.cycles;
    const bool planned = core_->cycle({state.get(), accel.get(), objects.get(), goal.get()});
    // Staleness by arrival counts valid states only: a stream of rejected (malformed, stale by
    // stamp) states must not keep the braking fallback away.
    if (core_->inputs_valid()) last_state_ = last_brake_ = Clock::now();
    if (planned) {
      ++stats_.plans;
      dds_write(io_.trajectory, &core_->trajectory());
    }
    stats_.rejected = core_->diagnostics().rejected_inputs;
    publish_diagnostics();
    if (opt_.verbose && !planned) std::fprintf(stderr, "rtplan node: no plan: %s\n", core_->diagnostics().message);
    return true;
  }

  /// No state for stale_timeout_s: the braking fallback, once per timeout.
  void check_stale() {
    const auto now = Clock::now();
    const auto timeout = std::chrono::duration<double>(opt_.stale_timeout_s);
    if (!core_->has_state() || now - last_state_ < timeout || now - last_brake_ < timeout) return;
    last_brake_ = now;
    const double since_epoch = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    ++stats_.stale_fallbacks;
    if (core_->brake(to_time(since_epoch))) dds_write(io_.trajectory, &core_->trajectory());
    publish_diagnostics();
    if (opt_.verbose) std::fprintf(stderr, "rtplan node: %s\n", core_->diagnostics().message);
  }

  void publish_diagnostics() {
    dds_write(io_.diagnostics, &core_->diagnostics());
    ros_diagnostics_.fill(core_->diagnostics());
    dds_write(io_.ros_diagnostics, &ros_diagnostics_.msg());
  }

  const NodeOptions& opt_;
  NodeEndpoints io_;
  std::unique_ptr<NodeCore> core_;
  NodeStats stats_;
  DiagnosticArrayBuffer ros_diagnostics_{"rtplan: planner"};
  Clock::time_point last_state_, last_brake_;
  Lockstep lockstep_{opt_.sync_wait_s};
};

}  // namespace

NodeStats run_node(const NodeOptions& options, const std::atomic<bool>& stop) { return Node(options).run(stop); }

}  // namespace rtplan::dds
