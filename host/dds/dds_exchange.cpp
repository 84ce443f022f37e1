#include "dds/dds_exchange.hpp"

#include "dds/input_readers.hpp"

#include <cmath>
#include <thread>

namespace rtplan::dds {
namespace {

using Clock = std::chrono::steady_clock;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

struct DdsExchange::Endpoints {
  explicit Endpoints(const DdsExchangeOptions& opt) : participant(resolve_domain(opt.domain)) {
    const TopicNames names;
    const QosSpec latest{1, false}, latched{1, true}, queue{16, false};
    state = participant.writer(participant.topic(nav_msgs_msg_dds__Odometry__desc, names.state), latest);
    acceleration = participant.writer(participant.topic(geometry_msgs_msg_dds__AccelWithCovarianceStamped__desc, names.acceleration), latest);
    objects = participant.writer(participant.topic(autoware_perception_msgs_msg_dds__PredictedObjects__desc, names.objects), latest);
    goal = participant.writer(participant.topic(rtplan_msgs_msg_dds__Goal__desc, names.goal), latest);
    reference = participant.writer(participant.topic(rtplan_msgs_msg_dds__ReferencePath__desc, names.reference), latched);
    trajectory = participant.reader(participant.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, opt.trajectory_topic), queue);
    diagnostics = participant.reader(participant.topic(rtplan_msgs_msg_dds__Diagnostics__desc, names.diagnostics), queue);
    waitset = dds_create_waitset(participant.id());
    dds_waitset_attach(waitset, dds_create_readcondition(trajectory, DDS_ANY_STATE), trajectory);
    dds_waitset_attach(waitset, dds_create_readcondition(diagnostics, DDS_ANY_STATE), diagnostics);
  }
  Participant participant;
  dds_entity_t state, acceleration, objects, goal, reference, trajectory, diagnostics, waitset;
};

DdsExchange::DdsExchange(const DdsExchangeOptions& options) : opt_(options), io_(std::make_unique<Endpoints>(options)) {}

DdsExchange::~DdsExchange() = default;

std::string DdsExchange::start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                               std::span<const Point2> right) {
  wheelbase_ = config.vehicle.wheelbase;
  dt_ = config.horizon.dt;
  epoch_ = std::floor(wall_seconds());
  // A node must listen before the path is published (it is latched, but a node that
  // joins later should not be confused with one that is not there).
  const auto until = Clock::now() + std::chrono::duration<double>(opt_.node_wait_s);
  while (matched_writers(io_->trajectory) == 0 || matched_readers(io_->reference) == 0 || matched_readers(io_->state) == 0) {
    if (Clock::now() > until) return "no rtplan node answered on this DDS domain within " + std::to_string(opt_.node_wait_s) + " s";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const TimeMsg stamp = to_time(epoch_ - 1.0);
  reference_.fill(reference, left, right, config, stamp);
  dds_write(io_->reference, &reference_.msg());
  std::string error;
  return wait_initialised(stamp, error) ? "" : error;
}

/// Waits for the node's diagnostics on the reference path with `stamp`.
bool DdsExchange::wait_initialised(const TimeMsg& stamp, std::string& error) {
  const auto until = Clock::now() + std::chrono::duration<double>(opt_.node_wait_s);
  while (Clock::now() < until) {
    dds_attach_t triggered[2];
    dds_waitset_wait(io_->waitset, triggered, 2, DDS_MSECS(50));
    const Loan<DiagnosticsMsg> d(io_->diagnostics, true);
    if (d.get() == nullptr || !same_stamp(d.get()->header.stamp, stamp)) continue;
    if (d.get()->status == 0) return true;
    error = std::string("the node rejected the reference path: ") + d.get()->status_name + ": " + d.get()->message;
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
  // The other inputs first; a node in lockstep (--sync-wait-ms) waits for their stamp.
  dds_write(io_->acceleration, &inputs_.acceleration);
  dds_write(io_->objects, &inputs_.objects.msg());
  dds_write(io_->goal, &inputs_.goal);
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration<double>(opt_.deadline_s);
  dds_write(io_->state, &inputs_.odometry);
  sim::ExchangeResult r;
  bool have_trajectory = false, have_diagnostics = false;
  while (Clock::now() < deadline && !(have_trajectory && have_diagnostics)) {
    dds_attach_t triggered[2];
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
    dds_waitset_wait(io_->waitset, triggered, 2, DDS_USECS(std::max<std::int64_t>(left, 0)));
    // The cycle's diagnostics carry the status, and say whether a trajectory comes at all.
    if (const Loan<DiagnosticsMsg> d(io_->diagnostics, true); d.get() != nullptr && same_stamp(d.get()->header.stamp, stamp)) {
      r.status = static_cast<PlanStatus>(d.get()->status);
      r.message = d.get()->message;
      have_diagnostics = true;
      if (!is_outcome(r.status)) return r;
    }
    if (have_trajectory) continue;
    const Loan<TrajectoryMsg> msg(io_->trajectory, true);
    if (msg.get() == nullptr || !same_stamp(msg.get()->header.stamp, stamp)) continue;
    round_trips_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    have_trajectory = true;
    DecodeError err;
    if (!decode_trajectory(*msg.get(), wheelbase_, trajectory, err)) {
      r.status = PlanStatus::InvalidInput;
      r.message = std::string("trajectory from the node: ") + err.what;
      return r;
    }
  }
  if (have_trajectory && !have_diagnostics) {
    r.status = PlanStatus::Ok;
    r.message = "the cycle's diagnostics did not arrive";
  }
  r.missed = !have_trajectory;
  if (r.missed) r.message = "no trajectory within the deadline";
  return r;
}

}  // namespace rtplan::dds
