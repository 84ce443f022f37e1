#include "sim/transport/dds_exchange.hpp"

#include "dds/input_readers.hpp"

#include <cmath>
#include <cstdio>
#include <thread>

namespace rtplan::dds {
namespace {

using Clock = std::chrono::steady_clock;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// The status that comes with a trajectory: the node's Diagnostics or the supervisor's status.
struct Reply {
  PlanStatus status = PlanStatus::NotInitialized;
  std::string message;
  int state = -1;  ///< supervisor state, -1 for the node
  std::uint64_t reference_id = 0;  ///< the path the node plans on (the node's Diagnostics; 0: not said)
};

bool take_diagnostics(dds_entity_t reader, const TimeMsg& stamp, Reply& r) {
  const Loan<DiagnosticsMsg> d(reader, true);
  if (d.get() == nullptr || !same_stamp(d.get()->header.stamp, stamp)) return false;
  r = {static_cast<PlanStatus>(d.get()->status), d.get()->message, -1, d.get()->reference_id};
  return true;
}

/// The supervisor publishes a trajectory in every state unless the inputs were rejected.
bool take_supervisor_status(dds_entity_t reader, const TimeMsg& stamp, Reply& r) {
  const Loan<SupervisorStatusMsg> s(reader, true);
  if (s.get() == nullptr || !same_stamp(s.get()->header.stamp, stamp)) return false;
  // Whether a trajectory comes is the supervisor's choice (a brake when rtplan's own plan
  // failed); only rejected inputs mean none will.
  const bool rejected = std::string(s.get()->reason).rfind("rejected input", 0) == 0;
  r.status = rejected ? PlanStatus::InvalidInput : PlanStatus::Ok;
  r.message = std::string(s.get()->state_name) + ": " + s.get()->reason;
  r.state = s.get()->state;
  return true;
}

}  // namespace

struct DdsExchange::Endpoints {
  explicit Endpoints(const DdsExchangeOptions& opt) : participant(resolve_domain(opt.domain)), supervised(!opt.primary_mode.empty()) {
    const TopicNames names;
    const QosSpec latest{1, false}, latched{1, true}, queue{16, false};
    state = participant.writer(participant.topic(nav_msgs_msg_dds__Odometry__desc, names.state), latest);
    acceleration = participant.writer(participant.topic(geometry_msgs_msg_dds__AccelWithCovarianceStamped__desc, names.acceleration), latest);
    objects = participant.writer(participant.topic(autoware_perception_msgs_msg_dds__PredictedObjects__desc, names.objects), latest);
    goal = participant.writer(participant.topic(rtplan_msgs_msg_dds__Goal__desc, names.goal), latest);
    reference = opt.autoware_path ? participant.writer(participant.topic(autoware_planning_msgs_msg_dds__Path__desc, names.path), latched)
                                  : participant.writer(participant.topic(rtplan_msgs_msg_dds__ReferencePath__desc, names.reference), latched);
    const dds_topic_descriptor_t& traj = autoware_planning_msgs_msg_dds__Trajectory__desc;
    if (supervised) {
      primary = participant.writer(participant.topic(traj, names.primary), latest);
      trajectory = participant.reader(participant.topic(traj, names.control), queue);
      status = participant.reader(participant.topic(rtplan_msgs_msg_dds__SupervisorStatus__desc, names.supervisor), queue);
    } else {
      trajectory = participant.reader(participant.topic(traj, opt.trajectory_topic), queue);
      status = participant.reader(participant.topic(rtplan_msgs_msg_dds__Diagnostics__desc, names.diagnostics), queue);
    }
    take_reply = supervised ? take_supervisor_status : take_diagnostics;
    waitset = dds_create_waitset(participant.id());
    dds_waitset_attach(waitset, dds_create_readcondition(trajectory, DDS_ANY_STATE), trajectory);
    dds_waitset_attach(waitset, dds_create_readcondition(status, DDS_ANY_STATE), status);
  }
  Participant participant;
  bool supervised;
  dds_entity_t state, acceleration, objects, goal, reference, primary = 0, trajectory, status, waitset;
  bool (*take_reply)(dds_entity_t, const TimeMsg&, Reply&);
};

DdsExchange::DdsExchange(const DdsExchangeOptions& options) : opt_(options), io_(std::make_unique<Endpoints>(options)) {}

DdsExchange::~DdsExchange() = default;

std::string DdsExchange::start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                               std::span<const Point2> right) {
  wheelbase_ = config.vehicle.wheelbase;
  dt_ = config.horizon.dt;
  epoch_ = std::floor(wall_seconds());
  // A node must listen before the path is published (it is latched, but a node that
  // joins later should not be confused with one that is not there), and its status must
  // reach us: the confirmation of the path is written once, volatile, and was lost when
  // the status writer matched after it (CI: "the node did not confirm the reference path").
  const auto until = Clock::now() + std::chrono::duration<double>(opt_.node_wait_s);
  while (matched_writers(io_->trajectory) == 0 || matched_writers(io_->status) == 0 || matched_readers(io_->reference) == 0 ||
         matched_readers(io_->state) == 0) {
    if (Clock::now() > until) return std::string("no rtplan ") + (io_->supervised ? "supervisor" : "node") + " answered on this DDS domain within " + std::to_string(opt_.node_wait_s) + " s";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const TimeMsg stamp = to_time(epoch_ - 1.0);
  reference_.fill(reference, left, right, config, stamp);
  if (io_->supervised) {
    stand_in_ = std::make_unique<PrimaryStandIn>(opt_.primary_mode, opt_.fault_time_s, PlannerConfig{}, opt_.primary_points);
    if (!stand_in_->start(reference_.msg())) return "the stand-in primary rejected the reference path";
  }
  // The id the node will report for this path: its digest as the node decodes it.
  auto sent = std::make_unique<ReferenceInput>();
  DecodeError err;
  if (opt_.autoware_path) {
    path_.fill(reference, left, right, config.sampling.v_max, stamp);
    if (decode_autoware_path(path_.msg(), config, *sent, err)) sent_reference_id_ = reference_digest(*sent);
    dds_write(io_->reference, &path_.msg());
  } else {
    if (decode_reference(reference_.msg(), config, *sent, err)) sent_reference_id_ = reference_digest(*sent);
    dds_write(io_->reference, &reference_.msg());
  }
  std::string error;
  return wait_initialised(stamp, error) ? "" : error;
}

/// Waits for the node's (or supervisor's) status on the reference path with `stamp`.
bool DdsExchange::wait_initialised(const TimeMsg& stamp, std::string& error) {
  const auto until = Clock::now() + std::chrono::duration<double>(opt_.node_wait_s);
  while (Clock::now() < until) {
    dds_attach_t triggered[2];
    dds_waitset_wait(io_->waitset, triggered, 2, DDS_MSECS(50));
    Reply r;
    if (!io_->take_reply(io_->status, stamp, r)) continue;
    if (r.status == PlanStatus::Ok || r.state >= 0) {
      if (r.message.find("initialised") != std::string::npos || r.state < 0) return true;
      error = "the supervisor rejected the reference path: " + r.message;
      return false;
    }
    error = "the node rejected the reference path: " + std::string(to_string(r.status)) + ": " + r.message;
    return false;
  }
  error = "the node did not confirm the reference path within " + std::to_string(opt_.node_wait_s) + " s";
  return false;
}

sim::ExchangeResult DdsExchange::plan(const PlannerInput& input, double t, Trajectory& trajectory) {
  std::this_thread::sleep_until(next_cycle_);
  next_cycle_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.pace_s));
  inputs_.fill(input, epoch_ + t, dt_);
  const TimeMsg stamp = inputs_.odometry.header.stamp;
  // The other inputs first (a node in lockstep, --sync-wait-ms, waits for their stamp),
  // and the stand-in primary's trajectory when a supervisor is in the loop.
  dds_write(io_->acceleration, &inputs_.acceleration);
  dds_write(io_->objects, &inputs_.objects.msg());
  dds_write(io_->goal, &inputs_.goal);
  if (stand_in_ != nullptr) publish_primary(t);
  const auto t0 = Clock::now();
  // Before its first plan the car has nothing to follow: that one is waited for as long as
  // the node's confirmation of the path (node_wait_s), and counted late past the deadline.
  const double wait_s = cycle_ == 0 ? std::max(opt_.deadline_s, opt_.node_wait_s) : opt_.deadline_s;
  const auto deadline = t0 + std::chrono::duration<double>(wait_s);
  dds_write(io_->state, &inputs_.odometry);
  sim::ExchangeResult r;
  Reply reply;
  bool have_trajectory = false, have_reply = false;
  while (Clock::now() < deadline && !(have_trajectory && have_reply)) {
    dds_attach_t triggered[2];
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
    dds_waitset_wait(io_->waitset, triggered, 2, DDS_USECS(std::max<std::int64_t>(left, 0)));
    // The cycle's status says whether a trajectory comes at all.
    if (!have_reply && io_->take_reply(io_->status, stamp, reply)) {
      have_reply = true;
      r.status = reply.status;
      r.message = reply.message;
      if (reply.state >= 0) observe_state(reply.state, reply.message);
      // A node that plans on a path this simulation did not send (another publisher on the
      // reference topic) drives something else: the run ends, named, also when its plan on
      // that path failed (the car is far from a foreign line: OutsideProjectionDomain).
      if (reply.reference_id != 0 && sent_reference_id_ != 0 && reply.reference_id != sent_reference_id_) {
        char what[320];
        std::snprintf(what, sizeof what,
                      "the node plans on a reference path this simulation did not send (id %016llx, sent %016llx; node: %s)",
                      static_cast<unsigned long long>(reply.reference_id), static_cast<unsigned long long>(sent_reference_id_),
                      reply.message.c_str());
        r.status = PlanStatus::InvalidInput;
        r.message = what;
        return r;
      }
      if (!is_outcome(r.status)) return r;
    }
    if (have_trajectory) continue;
    const Loan<TrajectoryMsg> msg(io_->trajectory, true);
    if (msg.get() == nullptr || !same_stamp(msg.get()->header.stamp, stamp)) continue;
    round_trips_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    r.late = Clock::now() - t0 > std::chrono::duration<double>(opt_.deadline_s);
    have_trajectory = true;
    DecodeError err;
    if (!decode_trajectory(*msg.get(), wheelbase_, trajectory, err)) {
      r.status = PlanStatus::InvalidInput;
      r.message = std::string("trajectory from the node: ") + err.what;
      return r;
    }
  }
  if (have_trajectory && !have_reply) {
    r.status = PlanStatus::Ok;
    r.message = "the cycle's status did not arrive";
  }
  r.missed = !have_trajectory;
  if (r.missed) r.message = "no trajectory within the deadline";
  ++cycle_;
  return r;
}

void DdsExchange::publish_primary(double t) {
  const bool was_faulty = stand_in_->faulty();
  const TrajectoryMsg* p = stand_in_->make(inputs_, t);
  if (p != nullptr) dds_write(io_->primary, p);
  if (!was_faulty && stand_in_->faulty()) {
    fault_cycle_ = cycle_;
    fault_wall_ = Clock::now();
  }
}

/// Records the supervisor's state of this cycle and the first detection after the fault.
void DdsExchange::observe_state(int state, const std::string& message) {
  if (state != last_state_) {
    if (!transitions_.empty()) transitions_ += ' ';
    transitions_ += std::to_string(cycle_);
    transitions_ += ':';
    transitions_ += to_string(static_cast<SupervisorState>(state));
    last_state_ = state;
  }
  if (fault_cycle_ >= 0 && detect_cycle_ < 0 && state != 0) {
    detect_cycle_ = cycle_;
    detect_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - fault_wall_).count();
    detect_reason_ = message;
  }
}

std::string DdsExchange::summary() const {
  if (stand_in_ == nullptr) return "";
  char buf[768];
  if (fault_cycle_ < 0) {
    std::snprintf(buf, sizeof buf, "primary %s: no fault injected; supervisor states: %s", stand_in_->mode().c_str(), transitions_.c_str());
  } else if (detect_cycle_ < 0) {
    std::snprintf(buf, sizeof buf, "primary %s: fault from cycle %d, never detected; supervisor states: %s",
                  stand_in_->mode().c_str(), fault_cycle_, transitions_.c_str());
  } else {
    std::snprintf(buf, sizeof buf,
                  "primary %s: fault from cycle %d, detected at cycle %d (latency %d cycles = %.1f s simulated, %.2f ms wall; %s); "
                  "supervisor states: %s",
                  stand_in_->mode().c_str(), fault_cycle_, detect_cycle_, detect_cycle_ - fault_cycle_,
                  (detect_cycle_ - fault_cycle_) * dt_, detect_ms_, detect_reason_.c_str(), transitions_.c_str());
  }
  return buf;
}

}  // namespace rtplan::dds
