#include "dds/supervisor_runner.hpp"

#include <cstdio>
#include <memory>

#include "dds/input_readers.hpp"
#include "dds/lockstep.hpp"

namespace rtplan::dds {
namespace {

/// The supervisor's DDS entities.
struct SupervisorEndpoints {
  explicit SupervisorEndpoints(const SupervisorOptions& opt)
      : participant(resolve_domain(opt.domain)), in(participant, opt.path_topic.c_str()) {
    const TopicNames names;
    primary = participant.reader(participant.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, opt.primary_topic), {1, false});
    control = participant.writer(participant.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, opt.control_topic), {4, false});
    status = participant.writer(participant.topic(rtplan_msgs_msg_dds__SupervisorStatus__desc, names.supervisor), {4, false});
  }
  Participant participant;
  InputReaders in;
  dds_entity_t primary, control, status;
};

class Supervisor {
public:
  explicit Supervisor(const SupervisorOptions& opt)
      : opt_(opt), io_(opt), core_(std::make_unique<SupervisorCore>(opt.config, opt.supervisor)) {}

  SupervisorStats run(const std::atomic<bool>& stop) {
    while (!stop.load()) {
      io_.in.wait(DDS_MSECS(20));
      if (const Loan<ReferencePathMsg> ref(io_.in.reference, true); ref.get() != nullptr) report(core_->on_reference(*ref.get()));
      if (const Loan<PathMsg> path(io_.in.path, true); path.get() != nullptr) report(core_->on_path(*path.get()));
      take_state();
    }
    return stats_;
  }

private:
  void report(bool reference_ok) {
    dds_write(io_.status, &core_->status());
    if (opt_.verbose || !reference_ok)
      std::fprintf(stderr, "rtplan supervisor: reference path: %s\n", core_->node().diagnostics().message);
  }

  void take_state() {
    const Loan<OdometryMsg> state(io_.in.state, true);
    if (state.get() == nullptr) return;
    const TimeMsg stamp = state.get()->header.stamp;
    // Lockstep: wait for the primary too while it kept pace with the states.
    if (lockstep_.enabled()) {
      lockstep_.found(io_.in.wait_for_stamp(stamp, lockstep_.wait_s(), primary_in_step_ ? io_.primary : 0));
      primary_in_step_ = lockstep_.in_step() && primary_in_step_;
    }
    const Loan<AccelMsg> accel(io_.in.acceleration, false);
    const Loan<ObjectsMsg> objects(io_.in.objects, false);
    const Loan<GoalMsg> goal(io_.in.goal, false);
    const Loan<TrajectoryMsg> primary(io_.primary, false);
    double age = 0.0;
    if (primary.get() != nullptr) {
      age = from_time(stamp) - from_time(primary.get()->header.stamp);
      primary_in_step_ = primary_in_step_ || age == 0.0;
    }
    ++stats_.cycles;
    const SupervisorState before = core_->state();
    if (core_->cycle({state.get(), accel.get(), objects.get(), goal.get()}, primary.get(), age < 0.0 ? 0.0 : age)) {
      dds_write(io_.control, &core_->active());
      ++stats_.published;
    }
    dds_write(io_.status, &core_->status());
    stats_.switches = core_->status().switches;
    stats_.primary_failures = core_->status().primary_failures;
    if (opt_.verbose && core_->state() != before)
      std::fprintf(stderr, "rtplan supervisor: %s -> %s: %s\n", to_string(before), core_->status().state_name, core_->status().reason);
  }

  const SupervisorOptions& opt_;
  SupervisorEndpoints io_;
  std::unique_ptr<SupervisorCore> core_;
  SupervisorStats stats_;
  bool primary_in_step_ = true;
  Lockstep lockstep_{opt_.sync_wait_s};
};

}  // namespace

SupervisorStats run_supervisor(const SupervisorOptions& options, const std::atomic<bool>& stop) {
  return Supervisor(options).run(stop);
}

}  // namespace rtplan::dds
