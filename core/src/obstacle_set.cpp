#include "rtplan/obstacle_set.hpp"

#include <cmath>

#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// Added to the broad phase's step circles [m]: rounding stays far below it, so a circle
/// surely holds its swept shape.
constexpr double kStepCircleSlack = 1e-6;

PlanStatus validate_obstacle(const Obstacle& o, ErrorDetail& detail, std::int32_t k) {
  auto fail = [&](const char* what) {
    detail = {what, k};
    return PlanStatus::InvalidInput;
  };
  const ObstacleShape& s = o.shape;
  if (s.type == ShapeType::Rectangle && !(s.length > 0.0 && s.width > 0.0 && s.length < 1e3 && s.width < 1e3))
    return fail("obstacle rectangle length and width must be in (0, 1000) m");
  if (s.type == ShapeType::Circle && !(s.radius > 0.0 && s.radius < 1e3)) return fail("obstacle radius must be in (0, 1000) m");
  if (s.type == ShapeType::Polygon) {
    const std::size_t n = s.vertices.size();
    if (n < 3) return fail("obstacle polygon needs at least 3 vertices");
    double sign = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 a = s.vertices[i], b = s.vertices[(i + 1) % n], c = s.vertices[(i + 2) % n];
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || std::fabs(a.x) > 1e3 || std::fabs(a.y) > 1e3)
        return fail("obstacle polygon vertex is not finite or beyond 1000 m");
      const double cr = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
      if (cr * sign < 0.0) return fail("obstacle polygon is not convex");
      if (cr != 0.0) sign = cr;
    }
    if (sign == 0.0) return fail("obstacle polygon is degenerate (no area)");
  }
  for (const Pose& p : o.prediction)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) || std::fabs(p.theta) > 1e6)
      return fail("obstacle prediction pose is not finite");
  if (o.first_step > o.last_step) return fail("obstacle first_step is after last_step");
  if (o.prediction.empty() && (!std::isfinite(o.current.x) || !std::isfinite(o.current.y) ||
                               !std::isfinite(o.current.theta) || std::fabs(o.current.theta) > 1e6 ||
                               !std::isfinite(o.speed) || std::fabs(o.speed) > 200.0))
    return fail("obstacle current state is not finite (or |speed| > 200 m/s)");
  return PlanStatus::Ok;
}

/// Pose of obstacle `o` at step i, with its heading as a unit vector.
struct StepPose {
  double x, y, c, s;
};

StepPose pose_at(const Obstacle& o, std::size_t i, double dt, double c0, double s0) {
  if (!o.prediction.empty()) {
    const Pose& p = o.prediction[i < o.prediction.size() ? i : o.prediction.size() - 1];
    return {p.x, p.y, pm::cos(p.theta), pm::sin(p.theta)};
  }
  const double t = static_cast<double>(i) * dt;
  return {o.current.x + o.speed * t * c0, o.current.y + o.speed * t * s0, c0, s0};
}

/// World vertices of the shape at pose p (a circle gives its centre).
std::size_t vertices_at(const ObstacleShape& shape, const StepPose& p, Point2* out) {
  auto place = [&](double lx, double ly) { return Point2{p.x + p.c * lx - p.s * ly, p.y + p.s * lx + p.c * ly}; };
  if (shape.type == ShapeType::Circle) {
    out[0] = {p.x, p.y};
    return 1;
  }
  if (shape.type == ShapeType::Rectangle) {
    const double l = 0.5 * shape.length, w = 0.5 * shape.width;
    out[0] = place(l, w);
    out[1] = place(-l, w);
    out[2] = place(-l, -w);
    out[3] = place(l, -w);
    return 4;
  }
  for (std::size_t j = 0; j < shape.vertices.size(); ++j) out[j] = place(shape.vertices[j].x, shape.vertices[j].y);
  return shape.vertices.size();
}

double shape_radius(const ObstacleShape& shape) {
  if (shape.type == ShapeType::Circle) return shape.radius;
  if (shape.type == ShapeType::Rectangle) return 0.5 * std::sqrt(shape.length * shape.length + shape.width * shape.width);
  double r = 0.0;
  for (const Point2& v : shape.vertices) r = std::fmax(r, std::sqrt(v.x * v.x + v.y * v.y));
  return r;
}

/// Half extents of the shape along and across its heading [m]: for J_prox, which takes
/// obstacles as boxes aligned with the path.
void half_extents(const ObstacleShape& shape, double& along, double& across) {
  if (shape.type == ShapeType::Circle) {
    along = across = shape.radius;
  } else if (shape.type == ShapeType::Rectangle) {
    along = 0.5 * shape.length;
    across = 0.5 * shape.width;
  } else {
    along = across = 0.0;
    for (const Point2& v : shape.vertices) {
      along = std::fmax(along, std::fabs(v.x));
      across = std::fmax(across, std::fabs(v.y));
    }
  }
}

SweptShape sweep(const Obstacle& o, const StepPose& a, const StepPose& b, double radius) {
  SweptShape sw;
  if (o.shape.type == ShapeType::Circle) {
    sw.capsule = true;
    sw.box = {a.x, a.y, b.x, b.y, 0.0, o.shape.radius};
    return sw;
  }
  Point2 pts[2 * kMaxPolygonVertices];
  const std::size_t n = vertices_at(o.shape, a, pts);
  const std::size_t m = vertices_at(o.shape, b, pts + n);
  sw.box = enclosing_box(pts, n + m, b.c, b.s);
  // A vertex at distance <= radius from the centre bulges out of the hull of its end
  // positions by at most radius (1 - cos(dtheta / 2)) while the heading turns by dtheta.
  const double cos_dth = a.c * b.c + a.s * b.s;
  const double bulge = radius * (1.0 - std::sqrt(std::fmax(0.0, 0.5 * (1.0 + cos_dth))));
  sw.box.half_length += bulge;
  sw.box.half_width += bulge;
  return sw;
}

}  // namespace

PlanStatus ObstacleSet::validate(std::span<const Obstacle> obstacles, ErrorDetail& detail) const {
  if (obstacles.size() > kMaxObstacles) {
    detail = {"more obstacles than kMaxObstacles", static_cast<std::int32_t>(obstacles.size())};
    return PlanStatus::Capacity;
  }
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const PlanStatus st = validate_obstacle(obstacles[k], detail, static_cast<std::int32_t>(k));
    if (st != PlanStatus::Ok) return st;
  }
  return PlanStatus::Ok;
}

void ObstacleSet::prepare(std::span<const Obstacle> obstacles, std::size_t n, double dt, const ReferencePath& path,
                          Point2 ego, double reach) {
  input_ = obstacles;
  dt_ = dt;
  count = obstacles.size();
  points = n;
  relevant_count = 0;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    radius[k] = shape_radius(o.shape);
    half_extents(o.shape, half_length[k], half_width[k]);
    // Centres only (no trigonometry): the current heading is needed for a
    // constant-velocity prediction alone.
    const double c0 = o.prediction.empty() ? pm::cos(o.current.theta) : 1.0;
    const double s0 = o.prediction.empty() ? pm::sin(o.current.theta) : 0.0;
    heading_cos_[k] = c0;
    heading_sin_[k] = s0;
    const double limit = reach + radius[k];
    relevant[k] = false;
    for (std::size_t i = 0; i < n; ++i) {
      double x = 0.0, y = 0.0;
      if (!o.prediction.empty()) {
        const Pose& p = o.prediction[i < o.prediction.size() ? i : o.prediction.size() - 1];
        x = p.x;
        y = p.y;
      } else {
        const double t = static_cast<double>(i) * dt;
        x = o.current.x + o.speed * t * c0;
        y = o.current.y + o.speed * t * s0;
      }
      cx[k][i] = x;
      cy[k][i] = y;
      const bool present = i >= o.first_step && i <= o.last_step;
      relevant[k] |= present && (x - ego.x) * (x - ego.x) + (y - ego.y) * (y - ego.y) <= limit * limit;
    }
    s_lo[k] = kInfinity;
    s_hi[k] = -kInfinity;
    if (!relevant[k]) {
      for (std::size_t i = 0; i < n; ++i) s[k][i] = d[k][i] = kFarAway;
      for (std::size_t c = 0; c < kMaxChunks; ++c) {
        chunk_s_lo[k][c] = chunk_d_lo[k][c] = kInfinity;
        chunk_s_hi[k][c] = chunk_d_hi[k][c] = -kInfinity;
      }
      continue;
    }
    relevant_index[relevant_count++] = static_cast<std::uint16_t>(k);
    double s_hint = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i == 0 || i == o.first_step ? i : i - 1;  // no sweep from before it exists
      const double hx = 0.5 * (cx[k][i] - cx[k][j]), hy = 0.5 * (cy[k][i] - cy[k][j]);
      step_x[k][i] = cx[k][j] + hx;
      step_y[k][i] = cy[k][j] + hy;
      step_r[k][i] = step_circle_radius(o, k, i, j, std::sqrt(hx * hx + hy * hy));
      swept_ready[k][i] = false;
      if (i < o.first_step || i > o.last_step) {  // absent: never met, no cost
        step_r[k][i] = -1.0;
        s[k][i] = d[k][i] = kFarAway;
        continue;
      }
      // A standing obstacle keeps its projection (the walk from it would end where it
      // started); after one outside the frame the search starts afresh, as before.
      // (s_hint >= 0: step i - 1 is present and inside, its projection s_hint.)
      Projection pr;
      bool inside = true;
      if (s_hint >= 0.0 && cx[k][i] == cx[k][i - 1] && cy[k][i] == cy[k][i - 1])
        pr = {s_hint, d[k][i - 1]};
      else
        inside = path.project_chord(cx[k][i], cy[k][i], s_hint, pr) == PlanStatus::Ok;
      s_hint = inside ? pr.s : -1.0;
      s[k][i] = inside ? pr.s : kFarAway;
      d[k][i] = inside ? pr.d : kFarAway;
      if (inside) {  // finite: no fmin / fmax (library calls)
        s_lo[k] = pr.s < s_lo[k] ? pr.s : s_lo[k];
        s_hi[k] = pr.s > s_hi[k] ? pr.s : s_hi[k];
      }
    }
    prepare_chunks(k, relevant_count - 1);
  }
}

inline double ObstacleSet::step_circle_radius(const Obstacle& o, std::size_t k, std::size_t i, std::size_t j,
                                       double half_move) const {
  // A capsule reaches its radius beyond the segment between the centres.
  if (o.shape.type == ShapeType::Circle) return half_move + radius[k] + kStepCircleSlack;
  // The swept box is aligned with the heading at t_i; in its frame the footprint at t_j has
  // its centre within 2 half_move of that at t_i and its vertices within
  // hl |cos dth| + hw |sin dth| along and hl |sin dth| + hw |cos dth| across it, so from the
  // midpoint of the centres the box reaches at most half_move + hl + hw sigma along and
  // half_move + hw + hl sigma across (sigma = min(1, |dth|) >= |sin dth|); the rotation
  // bulge radius (1 - cos(dth / 2)) <= radius dth^2 / 8 grows both. No trigonometry.
  double dth = 0.0;
  if (!o.prediction.empty() && i != j) {
    const std::size_t last = o.prediction.size() - 1;
    // wrap_angle returns an angle in (-pi, pi] unchanged: that, the usual case, inline.
    const double raw = o.prediction[i < last ? i : last].theta - o.prediction[j < last ? j : last].theta;
    dth = raw > -pm::kPi && raw <= pm::kPi ? raw : pm::wrap_angle(raw);
  }
  const double sigma = std::fabs(dth) < 1.0 ? std::fabs(dth) : 1.0;
  const double bulge = radius[k] * dth * dth * 0.125;
  const double along = half_move + half_length[k] + half_width[k] * sigma + bulge;
  const double across = half_move + half_width[k] + half_length[k] * sigma + bulge;
  return std::sqrt(along * along + across * across) + kStepCircleSlack;
}

void ObstacleSet::prepare_chunks(std::size_t k, std::size_t j) {
  for (std::size_t c = 0; c < kMaxChunks; ++c) {
    const std::size_t first = c * kBroadChunk, last = first + kBroadChunk < points ? first + kBroadChunk : points;
    double lo_x = kInfinity, hi_x = -kInfinity, lo_y = kInfinity, hi_y = -kInfinity;
    for (std::size_t i = first; i < last; ++i) {
      if (step_r[k][i] < 0.0) continue;
      lo_x = step_x[k][i] < lo_x ? step_x[k][i] : lo_x;
      hi_x = step_x[k][i] > hi_x ? step_x[k][i] : hi_x;
      lo_y = step_y[k][i] < lo_y ? step_y[k][i] : lo_y;
      hi_y = step_y[k][i] > hi_y ? step_y[k][i] : hi_y;
    }
    double s_lo_c = kInfinity, s_hi_c = -kInfinity, d_lo_c = kInfinity, d_hi_c = -kInfinity;
    for (std::size_t i = first; i < last; ++i) {
      if (!(s[k][i] < kFarAway)) continue;  // outside the frame (or absent): no proximity cost
      s_lo_c = s[k][i] < s_lo_c ? s[k][i] : s_lo_c;
      s_hi_c = s[k][i] > s_hi_c ? s[k][i] : s_hi_c;
      d_lo_c = d[k][i] < d_lo_c ? d[k][i] : d_lo_c;
      d_hi_c = d[k][i] > d_hi_c ? d[k][i] : d_hi_c;
    }
    chunk_s_lo[k][c] = s_lo_c;
    chunk_s_hi[k][c] = s_hi_c;
    chunk_d_lo[k][c] = d_lo_c;
    chunk_d_hi[k][c] = d_hi_c;
    chunk_r[c][j] = -1.0;
    if (!(lo_x <= hi_x)) continue;  // absent throughout (or beyond the horizon)
    const double x = 0.5 * (lo_x + hi_x), y = 0.5 * (lo_y + hi_y);
    double r = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      if (step_r[k][i] < 0.0) continue;
      const double ex = step_x[k][i] - x, ey = step_y[k][i] - y;
      const double e = std::sqrt(ex * ex + ey * ey) + step_r[k][i];
      r = e > r ? e : r;
    }
    chunk_x[c][j] = x;
    chunk_y[c][j] = y;
    chunk_r[c][j] = r;
  }
}

const SweptShape& ObstacleSet::swept_shape(std::size_t k, std::size_t i) {
  SweptShape& sw = swept[k][i];
  if (swept_ready[k][i]) return sw;
  const Obstacle& o = input_[k];
  const double c0 = heading_cos_[k], s0 = heading_sin_[k];  // used without a prediction alone
  const StepPose b = pose_at(o, i, dt_, c0, s0);
  const StepPose a = i == 0 || i == o.first_step ? b : pose_at(o, i - 1, dt_, c0, s0);
  sw = sweep(o, a, b, radius[k]);
  swept_ready[k][i] = true;
  return sw;
}

bool ObstacleSet::rectangle_at(std::size_t k, std::size_t i, OrientedBox& out) const {
  const Obstacle& o = input_[k];
  if (o.shape.type != ShapeType::Rectangle || !swept_ready[k][i]) return false;
  const OrientedBox& b = swept[k][i].box;
  out = {cx[k][i], cy[k][i], b.ux, b.uy, 0.5 * o.shape.length, 0.5 * o.shape.width};
  return true;
}

SweptShape ObstacleSet::relative_swept_shape(std::size_t k, std::size_t i, double dx, double dy) const {
  const Obstacle& o = input_[k];
  const double c0 = heading_cos_[k], s0 = heading_sin_[k];
  // The poses as prepare and swept_shape computed them: the centres, and the heading that
  // a built swept box carries as its axis (a circle needs none), the same bits.
  const auto pose = [&](std::size_t j) {
    if (o.shape.type == ShapeType::Circle) return StepPose{cx[k][j], cy[k][j], 1.0, 0.0};
    if (swept_ready[k][j]) return StepPose{cx[k][j], cy[k][j], swept[k][j].box.ux, swept[k][j].box.uy};
    return pose_at(o, j, dt_, c0, s0);
  };
  const StepPose b = pose(i);
  if (i == 0 || i == o.first_step) return sweep(o, b, b, radius[k]);
  StepPose a = pose(i - 1);
  a.x += dx;
  a.y += dy;
  return sweep(o, a, b, radius[k]);
}

}  // namespace rtplan
