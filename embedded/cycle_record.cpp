#include "cycle_record.hpp"

#include <cstring>
#include <type_traits>

namespace rtplan::embedded {
namespace {

/// Reads a frame's words in order; a read past its end sets `failed` and yields 0.
class Words {
public:
  Words(const double* w, std::size_t n) : w_(w), n_(n) {}
  double real() {
    if (i_ >= n_) {
      failed = true;
      return 0.0;
    }
    return w_[i_++];
  }
  /// A count, id or step: an integral value in [lo, hi], else `failed`.
  std::int64_t integer(double lo, double hi) {
    const double v = real();
    if (!(v >= lo && v <= hi) || static_cast<double>(static_cast<std::int64_t>(v)) != v) {
      failed = true;
      return 0;
    }
    return static_cast<std::int64_t>(v);
  }
  /// The next `count` words, in place (nullptr, and `failed`, if the frame is shorter).
  const double* span(std::size_t count) {
    if (count > n_ - i_) {
      failed = true;
      return nullptr;
    }
    const double* p = w_ + i_;
    i_ += count;
    return p;
  }
  [[nodiscard]] bool at_end() const { return i_ == n_; }
  bool failed = false;

private:
  const double* w_;
  std::size_t n_;
  std::size_t i_ = 0;
};

constexpr double kMaxCount = 1e9;

/// A polyline: its count, then x y per point, copied into the pool.
bool points(Words& w, Point2*& pool, std::size_t& room, const Point2*& out, std::size_t& count) {
  count = static_cast<std::size_t>(w.integer(0, kMaxCount));
  if (w.failed || count > room) return false;
  const double* xy = w.span(2 * count);
  if (xy == nullptr) return false;
  for (std::size_t i = 0; i < count; ++i) pool[i] = {xy[2 * i], xy[2 * i + 1]};
  out = pool;
  pool += count;
  room -= count;
  return true;
}

bool obstacle(Words& w, RecordedObstacle& o) {
  o.id = static_cast<std::int32_t>(w.integer(-2147483648.0, 2147483647.0));
  o.shape = static_cast<std::uint8_t>(w.integer(0, 2));
  o.length = w.real();
  o.width = w.real();
  o.radius = w.real();
  o.vertex_count = static_cast<std::uint8_t>(w.integer(0, kMaxPolygonVertices));
  const double* v = w.span(2 * o.vertex_count);
  if (v != nullptr) std::memcpy(o.vertices, v, 2 * o.vertex_count * sizeof(double));
  o.prediction_count = static_cast<std::uint16_t>(w.integer(0, kMaxPoints));
  o.prediction = w.span(3 * o.prediction_count);
  for (double& c : o.current) c = w.real();
  o.speed = w.real();
  o.first_step = static_cast<std::uint8_t>(w.integer(0, 255));
  o.last_step = static_cast<std::uint8_t>(w.integer(0, 255));
  return !w.failed;
}

/// A count of triples (or pairs) of `width` words and a pointer to them.
const double* tuples(Words& w, std::size_t width, std::size_t capacity, std::uint16_t& count) {
  count = static_cast<std::uint16_t>(w.integer(0, static_cast<double>(capacity)));
  return w.failed ? nullptr : w.span(width * count);
}

}  // namespace

const char* decode_run(const double* words, std::size_t n, RecordedRun& run, Point2* pool, std::size_t pool_size) {
  Words w(words, n);
  std::uint64_t magic = 0;
  const double m = w.real();
  std::memcpy(&magic, &m, sizeof magic);
  if (w.failed || magic != kCycleRecordMagic) return "not a cycle record (its first word is not RTPCYC01)";
  if (w.real() != kCycleRecordVersion) return "a cycle record of another version";
  run.name_length = static_cast<std::size_t>(w.integer(0, 4096));
  run.name = reinterpret_cast<const char*>(w.span((run.name_length + 7) / 8));
  const std::size_t config_size = static_cast<std::size_t>(w.integer(0, 65536));
  if (w.failed) return "the run frame ends early";
  if (config_size != sizeof(PlannerConfig)) return "the record's PlannerConfig has another size than this build's";
  const double* config = w.span((config_size + 7) / 8);
  if (config == nullptr) return "the run frame ends early";
  static_assert(std::is_trivially_copyable_v<PlannerConfig>, "the record holds the configuration's bytes");
  std::memcpy(static_cast<void*>(&run.config), config, sizeof(PlannerConfig));
  std::size_t room = pool_size;
  if (!points(w, pool, room, run.path, run.path_count) || !points(w, pool, room, run.left, run.left_count) ||
      !points(w, pool, room, run.right, run.right_count))
    return w.failed ? "the run frame ends early" : "the run's path and bounds have more points than the replay holds";
  return w.at_end() ? nullptr : "the run frame is longer than its content";
}

const char* decode_cycle(const double* words, std::size_t n, RecordedCycle& c, RecordedCycleStorage& storage,
                         std::int32_t& step, RecordedOutcome& outcome) {
  Words w(words, n);
  c = RecordedCycle{};
  step = static_cast<std::int32_t>(w.integer(-2147483648.0, 2147483647.0));
  for (double& e : c.ego) e = w.real();
  c.has_desired_speed = w.integer(0, 1) != 0;
  c.desired_speed = w.real();
  c.lateral_target = w.real();
  c.has_target = w.integer(0, 1) != 0;
  for (double& t : c.target) t = w.real();
  c.obstacle_count = static_cast<std::uint16_t>(w.integer(0, kMaxObstacles));
  for (std::size_t i = 0; i < c.obstacle_count && !w.failed; ++i) obstacle(w, storage.obstacles[i]);
  c.obstacles = storage.obstacles;
  c.limits = tuples(w, kLimitWords, kMaxSpeedLimits, c.limit_count);
  c.lines = tuples(w, 3, kMaxStopLines, c.line_count);
  c.has_goal = w.integer(0, 1) != 0;
  for (double& g : c.goal) g = w.real();
  c.goal_slices = tuples(w, 2, kMaxGoalSlices, c.goal_slice_count);
  outcome.status = static_cast<std::int32_t>(w.integer(-128, 127));
  outcome.selected = static_cast<std::int32_t>(w.integer(-1, kMaxCandidates));
  const double cost = w.real();
  std::memcpy(&outcome.cost_bits, &cost, sizeof cost);
  outcome.points = static_cast<std::uint32_t>(w.integer(0, kMaxPoints));
  for (double& l : outcome.last) l = w.real();
  outcome.cycle_us = w.real();
  if (w.failed) return "a cycle frame ends early or holds a count beyond this build's capacity";
  return w.at_end() ? nullptr : "a cycle frame is longer than its content";
}

}  // namespace rtplan::embedded
