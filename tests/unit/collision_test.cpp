#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <limits>
#include <cmath>
#include <memory>
#include <cstring>
#include <random>

#include "rtplan/collision_checker.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

std::unique_ptr<ReferencePath> straight_reference(double length) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  EXPECT_EQ(path->init(test::straight_path(length), ReferenceConfig{}, e), PlanStatus::Ok);
  return path;
}

/// A straight constant-speed ego geometry along y = 0.
/// Validates and prepares obstacles with every one in reach.
PlanStatus prepare_all(ObstacleSet& set, std::span<const Obstacle> obs, std::size_t n, double dt, const ReferencePath& path,
                       ErrorDetail& e) {
  const PlanStatus st = set.validate(obs, e);
  if (st == PlanStatus::Ok) set.prepare(obs, n, dt, path, {0.0, 0.0}, 1e9);
  return st;
}

CandidateGeometry straight_geometry(double speed, std::size_t n, double dt) {
  CandidateGeometry g;
  g.points = n;
  for (std::size_t i = 0; i < n; ++i) {
    g.x[i] = 10.0 + speed * dt * static_cast<double>(i);
    g.y[i] = 0.0;
    g.hx[i] = 1.0;
    g.hy[i] = 0.0;
    g.kappa[i] = 0.0;
    g.s[i] = g.x[i];
  }
  return g;
}

TEST(Collision, ThinObstacleCrossingBetweenTwoSamplesIsDetected) {
  // At 30 m/s a 0.2 m wide obstacle crosses the ego's lane between steps 10 and 11: at
  // both samples it is clear of the footprint, in between it passes through it.
  auto path = straight_reference(300.0);
  const double dt = 0.1;
  const std::size_t n = 31;
  const CandidateGeometry ego = straight_geometry(30.0, n, dt);
  Obstacle o;
  o.shape.type = ShapeType::Rectangle;
  o.shape.length = 0.2;
  o.shape.width = 0.2;
  const double x_cross = ego.x[10] + 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = -2.0 + 3.0 * (static_cast<double>(i) - 10.0);  // 30 m/s across, y = -2 at step 10, +1 at 11
    o.prediction.push_back({x_cross + 30.0 * dt * (static_cast<double>(i) - 10.0) * 0.0 + 0.0 * y, y, pm::kHalfPi});
  }
  ObstacleSet set{};
  ErrorDetail e;
  ASSERT_EQ(prepare_all(set, std::span<const Obstacle>(&o, 1), n, dt, *path, e), PlanStatus::Ok);
  const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.1};
  // Control: no sample-time overlap, so only the swept check can see it.
  for (std::size_t i = 0; i < n; ++i) {
    Point2 ec[4], oc[4];
    footprint_corners(ego, i, spec, ec);
    box_corners({o.prediction[i].x, o.prediction[i].y, 0.0, 1.0, 0.1, 0.1}, oc);
    EXPECT_FALSE(polygons_intersect(ec, 4, oc, 4)) << "step " << i;
  }
  Road no_road;
  RoadStretches stretches;  // unused without a road
  const CollisionResult r = check_collisions(ego, set, no_road, *path, spec, stretches);
  EXPECT_EQ(r.reason, RejectReason::Collision);
  EXPECT_EQ(r.step, 11);
  EXPECT_EQ(r.obstacle, 0);
}

TEST(Collision, SeparatedObstacleIsFreeAndStaticObstacleIsHit) {
  auto path = straight_reference(300.0);
  const CandidateGeometry ego = straight_geometry(10.0, 31, 0.1);
  Obstacle side;  // a parked car 3 m to the left
  side.current = {25.0, 3.0, 0.0};
  Obstacle ahead;  // a parked car in lane 30 m ahead
  ahead.current = {40.0, 0.0, 0.0};
  const Obstacle both[2] = {side, ahead};
  ObstacleSet set{};
  ErrorDetail e;
  const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.1};
  Road no_road;
  RoadStretches stretches;  // unused without a road
  ASSERT_EQ(prepare_all(set, std::span<const Obstacle>(both, 1), 31, 0.1, *path, e), PlanStatus::Ok);
  EXPECT_EQ(check_collisions(ego, set, no_road, *path, spec, stretches).reason, RejectReason::None);
  ASSERT_EQ(prepare_all(set, std::span<const Obstacle>(both, 2), 31, 0.1, *path, e), PlanStatus::Ok);
  const CollisionResult r = check_collisions(ego, set, no_road, *path, spec, stretches);
  EXPECT_EQ(r.reason, RejectReason::Collision);
  EXPECT_EQ(r.obstacle, 1);
  // The ego front (x + 2.25) meets the obstacle rear (40 - 2.25) at x = 35.5: step 25 or 26.
  EXPECT_NEAR(r.step, 26, 1);
}

TEST(Collision, InvalidObstaclesAreRejectedWithTheirIndex) {
  auto path = straight_reference(100.0);
  ObstacleSet set{};
  ErrorDetail e;
  Obstacle o[2];
  o[1].shape.type = ShapeType::Polygon;
  o[1].shape.vertices.push_back({0, 0});
  o[1].shape.vertices.push_back({1, 0});
  EXPECT_EQ(prepare_all(set, std::span<const Obstacle>(o, 2), 31, 0.1, *path, e), PlanStatus::InvalidInput);
  EXPECT_EQ(e.index, 1);
  o[1].shape.vertices.push_back({0, 1});
  EXPECT_EQ(prepare_all(set, std::span<const Obstacle>(o, 2), 31, 0.1, *path, e), PlanStatus::Ok);
  o[1].shape.vertices.clear();
  for (Point2 v : {Point2{0, 0}, Point2{2, 0}, Point2{1, 0.2}, Point2{1, 2}}) o[1].shape.vertices.push_back(v);  // concave
  EXPECT_EQ(prepare_all(set, std::span<const Obstacle>(o, 2), 31, 0.1, *path, e), PlanStatus::InvalidInput);
  o[0].current.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(prepare_all(set, std::span<const Obstacle>(o, 1), 31, 0.1, *path, e), PlanStatus::InvalidInput);
  EXPECT_EQ(e.index, 0);
}

/// A circular road of radius r with boundaries `half` left and right of the centre line,
/// `narrow` instead of `half` from arc length `narrow_from` on [m].
struct RoundRoad {
  std::vector<Point2> centre, left, right;
  RoundRoad(double r, double half, double narrow = 0.0, double narrow_from = 1e9) {
    centre = test::circle_path(r, 2.0, 0.25);
    if (narrow_from > r * 2.0) {  // concentric circles
      for (const Point2& p : test::circle_path(r - half, 2.0, 0.25)) left.push_back({p.x, p.y + half});
      for (const Point2& p : test::circle_path(r + half, 2.0, 0.25)) right.push_back({p.x, p.y - half});
      return;
    }
    for (const Point2& p : centre) {
      const double phi = std::atan2(p.x, r - p.y);  // the circle's centre is (0, r)
      const double h = phi * r >= narrow_from ? narrow : half;
      const double nx = -std::sin(phi), ny = std::cos(phi);  // towards the centre: left
      left.push_back({p.x + h * nx, p.y + h * ny});
      right.push_back({p.x - h * nx, p.y - h * ny});
    }
  }
};

PlanStatus plan_on_round_road(double half_width, PlannerOutput& out, double narrow = 0.0, double narrow_from = 1e9) {
  static Planner planner;
  PlannerConfig config;
  config.sampling = {2.0, 3.0, 2, 0.0, 0.0, 1, 5.0, 6.0, 2};  // stay on the centre line
  const RoundRoad road(15.0, half_width, narrow, narrow_from);
  EXPECT_EQ(planner.init(config, road.centre, road.left, road.right), PlanStatus::Ok) << planner.last_error().what;
  PlannerInput in;
  const RefPoint r = planner.reference_path().eval(5.0);
  in.ego = {r.x, r.y, std::atan2(r.sin_theta, r.cos_theta), 5.0, 0.0, 1.0 / 15.0};
  return planner.plan(in, out);
}

TEST(Road, CarThatFitsATightTurnPasses) {
  // Radius 15 m: the BMW's outer front corner lies 0.965 m outside the centre line
  // (sqrt(15.805^2 + 2.254^2) - 15), more than its half width 0.805 m.
  auto out = std::make_unique<PlannerOutput>();
  EXPECT_EQ(plan_on_round_road(1.0, *out), PlanStatus::Ok) << out->error.what;
  EXPECT_EQ(out->rejections[static_cast<std::size_t>(RejectReason::OffRoad)], 0u);
  EXPECT_GT(out->collision_checks, 0u);
}

TEST(Road, CarThatDoesNotFitAheadIsRejected) {
  auto out = std::make_unique<PlannerOutput>();
  // From 12 m on the road is 0.84 m each side: the outer corners (0.965 m) do not fit;
  // every candidate reaches it, so the car brakes before it.
  EXPECT_EQ(plan_on_round_road(1.0, *out, 0.84, 12.0), PlanStatus::Fallback);
  EXPECT_GT(out->rejections[static_cast<std::size_t>(RejectReason::OffRoad)], 0u);
}

TEST(Road, AStartBeyondTheRoadIsAllowedNoFurther) {
  auto out = std::make_unique<PlannerOutput>();
  // 0.84 m everywhere: the start itself reaches 0.125 m beyond, which no plan can undo;
  // the cycle allows that much, so a plan along the same curve passes...
  EXPECT_EQ(plan_on_round_road(0.84, *out), PlanStatus::Ok) << out->error.what;
  // ...but not one that narrows further (0.7 m from 12 m on).
  EXPECT_EQ(plan_on_round_road(0.84, *out, 0.7, 12.0), PlanStatus::Fallback);
  EXPECT_GT(out->rejections[static_cast<std::size_t>(RejectReason::OffRoad)], 0u);
}

TEST(Road, AStandingFootprintIsProjectedOnceAndJudgedAtEveryStep) {
  // 2.3 m after the path's start (its quick look-ups reach beyond the start: they do not
  // settle), on a road 0.806 m either side: the corners are projected onto the path. A
  // standing car's steps are one pose: projected once (31 times before, measured 165 M
  // against 63 M instructions in a standing DEU_Muc-11_1 cycle), judged the same.
  auto path = straight_reference(100.0);
  ErrorDetail e;
  for (const double edge : {0.806, 0.8}) {
    Road road;
    ASSERT_EQ(road.init(*path, std::vector<Point2>{{0, edge}, {100, edge}}, std::vector<Point2>{{0, -edge}, {100, -edge}}, e),
              PlanStatus::Ok);
    ObstacleSet none{};
    ASSERT_EQ(prepare_all(none, std::span<const Obstacle>{}, 31, 0.1, *path, e), PlanStatus::Ok);
    const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.0};
    for (const double speed : {0.0, 0.1}) {  // standing, creeping
      CandidateGeometry g = straight_geometry(speed, 31, 0.1);
      for (std::size_t i = 0; i < g.points; ++i) {
        g.rel_cos[i] = 1.0;
        g.x[i] -= 7.7;  // the rear corners 5 cm after the start
        g.s[i] = g.x[i];
      }
      RoadStretches stretches;
      const double d_max[kMaxPoints] = {};
      stretches.reset(d_max, g.points);
      const CollisionResult r = check_collisions(g, none, road, *path, spec, stretches);
      if (edge < 0.805) {  // beyond the edges from the start, standing or not
        EXPECT_EQ(r.reason, RejectReason::OffRoad);
        EXPECT_EQ(r.step, 0);
        EXPECT_EQ(r.road_projections, 1u);
      } else {
        EXPECT_EQ(r.reason, RejectReason::None) << "speed " << speed;
        // Creeping: each pose is its own (until the look-ups settle them, 9 cm on).
        if (speed == 0.0) EXPECT_EQ(r.road_projections, 1u);
        else EXPECT_GT(r.road_projections, 3u);
      }
    }
  }
}

TEST(Road, StartAllowanceIsTheStartsExcessNeverUnlimited) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ReferenceConfig rc;
  rc.projection_width = 3.0;
  ASSERT_EQ(path->init(std::vector<Point2>{{0, 0}, {50, 0}}, rc, e), PlanStatus::Ok);
  auto road = std::make_unique<Road>();
  ASSERT_EQ(road->init(*path, std::vector<Point2>{{0, 1}, {50, 1}}, std::vector<Point2>{{0, -1}, {50, -1}}, e), PlanStatus::Ok);
  // Inside: the configured tolerance.
  const Point2 inside[4] = {{27.25, 0.8}, {22.75, 0.8}, {22.75, -0.8}, {27.25, -0.8}};
  EXPECT_EQ(road->start_allowance(*path, inside, 4, 25.0, 0.0), 0.0);
  // 0.3 m beyond the left limit: that much, plus the slack.
  const Point2 beyond[4] = {{27.25, 1.3}, {22.75, 1.3}, {22.75, -0.3}, {27.25, -0.3}};
  EXPECT_NEAR(road->start_allowance(*path, beyond, 4, 25.0, 0.0), 0.3 + kStartExcessSlack, 1e-9);
  // A corner beyond the projection tube (3 m) has no excess to measure: the tolerance, not
  // an allowance that would switch the road check off.
  const Point2 far[4] = {{27.25, 3.5}, {22.75, 3.5}, {22.75, 1.9}, {27.25, 1.9}};
  EXPECT_EQ(road->start_allowance(*path, far, 4, 25.0, 0.0), 0.0);
}

TEST(Road, SidesAreCheckedNotOnlyCorners) {
  // A straight path whose right boundary has a spike pointing in between two corners:
  // the corners stay inside, the side does not.
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  const std::vector<Point2> centre{{0, 0}, {50, 0}};
  ASSERT_EQ(path->init(centre, ReferenceConfig{}, e), PlanStatus::Ok);
  const std::vector<Point2> left{{0, 3}, {50, 3}};
  const std::vector<Point2> right{{0, -3}, {24, -3}, {25, -0.6}, {26, -3}, {50, -3}};
  auto road = std::make_unique<Road>();
  ASSERT_EQ(road->init(*path, left, right, e), PlanStatus::Ok);
  // A 4.5 m x 1.6 m box centred at x = 25: its right side at y = -0.8 meets the spike.
  const Point2 box[4] = {{27.25, 0.8}, {22.75, 0.8}, {22.75, -0.8}, {27.25, -0.8}};
  EXPECT_FALSE(road->contains(*path, box, 4, 25.0, 0.0));
  EXPECT_GT(road->excess(*path, box, 4, 25.0), 0.1);
  // Moved 10 m on, clear of the spike.
  const Point2 moved[4] = {{37.25, 0.8}, {32.75, 0.8}, {32.75, -0.8}, {37.25, -0.8}};
  EXPECT_TRUE(road->contains(*path, moved, 4, 35.0, 0.0));
  EXPECT_LT(road->excess(*path, moved, 4, 35.0), 0.0);
}

TEST(Road, LimitsAreSampledAlongTheCurve) {
  const RoundRoad road(20.0, 1.75);
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ASSERT_EQ(path->init(road.centre, ReferenceConfig{}, e), PlanStatus::Ok);
  auto r = std::make_unique<Road>();
  ASSERT_EQ(r->init(*path, road.left, road.right, e), PlanStatus::Ok);
  // Within one smoothing window (2 m) of the ends the path continues straight, so those
  // metres stay out of this check.
  for (double s = 4.0; s < path->length() - 4.0; s += 3.0) {
    double left = 0, right = 0;
    r->limits(s, left, right);
    // The boundaries are polygons of 5 m chords (sagitta 0.16 m); the smoothed path stays
    // within a few millimetres of the circle through their vertices (the limits are held
    // to the vertices, so those millimetres show).
    EXPECT_NEAR(left, 1.75, 6e-3) << s;
    EXPECT_NEAR(right, -1.75, 6e-3) << s;
  }
}

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;

BPolygon box_polygon(double x, double y, double theta, double l, double w) {
  BPolygon p;
  const double c = std::cos(theta), s = std::sin(theta);
  for (auto [a, b] : {std::pair{l, w}, std::pair{-l, w}, std::pair{-l, -w}, std::pair{l, -w}, std::pair{l, w}})
    bg::append(p.outer(), BPoint(x + c * a - s * b, y + s * a + c * b));
  bg::correct(p);
  return p;
}

TEST(CollisionProperty, SelectedTrajectoryNeverHitsAnObstacle) {
  // Random blocking and passing obstacles on a straight road; whenever the status is Ok the
  // selected trajectory is checked by Boost.Geometry at every step and every half step.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.sampling.d_count = 5;
  ASSERT_EQ(planner->init(config, test::straight_path(400.0)), PlanStatus::Ok);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int ok = 0, fallback = 0, swerve = 0;
  std::uint32_t max_checks = 0;
  for (int c = 0; c < 300; ++c) {
    Obstacle obs[3];
    for (Obstacle& o : obs) {
      o.current = {40.0 + 40.0 * u(rng), -3.0 + 6.0 * u(rng), -0.3 + 0.6 * u(rng)};
      o.speed = u(rng) < 0.5 ? 0.0 : 8.0 * u(rng);
      o.shape.length = 1.0 + 4.0 * u(rng);
      o.shape.width = 0.5 + 1.5 * u(rng);
    }
    PlannerInput in;
    in.ego = {20.0, 0.0, 0.0, 12.0, 0.0, 0.0};
    in.obstacles = obs;
    if (c % 2 == 1) in.target = LongitudinalTarget{80.0, 2.0, 3.0, 6.0};  // every other case with the target profiles too
    const PlanStatus st = planner->plan(in, *out);
    ASSERT_TRUE(is_outcome(st)) << "case " << c << " " << to_string(st);
    // The worst-case bounds of the work hold in every cycle (issue: bounded worst case).
    ASSERT_LE(out->candidate_count, planner->max_candidates()) << "case " << c;
    ASSERT_LE(out->collision_checks, planner->max_collision_checks()) << "case " << c;
    ASSERT_LE(out->collision_checks, out->candidate_count + config.fallback.levels + 1) << "case " << c;
    max_checks = std::max(max_checks, out->collision_checks);
    if (st != PlanStatus::Ok) {
      ++fallback;
      continue;
    }
    ++ok;
    swerve += std::fabs(out->trajectory.back().d) > 0.5 ? 1 : 0;
    const Trajectory& t = out->trajectory;
    for (std::size_t i = 0; i < t.size(); ++i)
      for (int half = 0; half < 2; ++half) {
        if (half == 1 && i + 1 == t.size()) continue;
        const double f = half * 0.5;
        const std::size_t j = half == 1 ? i + 1 : i;
        const double x = t[i].x + f * (t[j].x - t[i].x), y = t[i].y + f * (t[j].y - t[i].y);
        const double th = t[i].theta + f * pm::wrap_angle(t[j].theta - t[i].theta);
        const double time = (static_cast<double>(i) + f) * 0.1;
        const BPolygon ego = box_polygon(x, y, th, 4.508 / 2, 1.610 / 2);
        for (const Obstacle& o : obs) {
          const double ox = o.current.x + o.speed * time * std::cos(o.current.theta);
          const double oy = o.current.y + o.speed * time * std::sin(o.current.theta);
          ASSERT_FALSE(bg::intersects(ego, box_polygon(ox, oy, o.current.theta, o.shape.length / 2, o.shape.width / 2)))
              << "case " << c << " step " << i << (half ? ".5" : "");
        }
      }
  }
  std::printf("collision property: %d ok (%d swerved), %d fallback/emergency; most collision checks in a cycle %u (bound %u)\n", ok,
              swerve, fallback, static_cast<unsigned>(max_checks), static_cast<unsigned>(planner->max_collision_checks()));
  EXPECT_GT(ok, 100);
  EXPECT_GT(swerve, 10);
}

TEST(CollisionPlanner, FallbackThatCollidesIsEmergency) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, test::straight_path(300.0)), PlanStatus::Ok);
  Obstacle wall;  // a wall across the whole road 8 m ahead: nothing can avoid it at 15 m/s
  wall.current = {28.0 + 2.25, 0.0, 0.0};
  wall.shape.length = 0.5;
  wall.shape.width = 20.0;
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 15.0, 0.0, 0.0};
  in.obstacles = std::span<const Obstacle>(&wall, 1);
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Emergency);
  EXPECT_EQ(out->collision_obstacle, 0);
  EXPECT_GE(out->collision_step, 1);
  EXPECT_EQ(out->selected, -1);  // braking meets the wall no earlier than any candidate
  EXPECT_EQ(out->trajectory.size(), 31u);
  EXPECT_GT(out->rejections[static_cast<std::size_t>(RejectReason::Collision)], 0u);
  // Far enough away, braking suffices: Fallback, and no collision.
  wall.current.x = 60.0;
  in.desired_speed = 15.0;
  const PlanStatus st = planner->plan(in, *out);
  EXPECT_TRUE(st == PlanStatus::Ok || st == PlanStatus::Fallback) << to_string(st);
}

TEST(CollisionPlanner, EmergencyTakesTheCandidateThatCollidesLatest) {
  // A 10 m wide wall closing from behind at 12 m/s (gap 5 m) and a wall across the road
  // 25 m ahead: every option collides. Braking is hit from behind within a second; a
  // candidate that keeps its speed meets the wall ahead much later, so plan() returns it.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig grid4;  // the case is worked out on the paper's 4 x 4 x 4 grid
  grid4.sampling.t_count = grid4.sampling.d_count = grid4.sampling.v_count = 4;
  ASSERT_EQ(planner->init(grid4, test::straight_path(300.0)), PlanStatus::Ok);
  Obstacle walls[2];
  walls[0].current = {20.0 - 9.5, 0.0, 0.0};
  walls[0].speed = 12.0;
  walls[0].shape.length = 4.5;
  walls[0].shape.width = 10.0;
  walls[1].current = {45.0, 0.0, 0.0};
  walls[1].shape.length = 0.5;
  walls[1].shape.width = 20.0;
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 10.0, 0.0, 0.0};
  in.obstacles = walls;
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Emergency);
  ASSERT_GE(out->selected, 0);
  const Candidate& c = out->candidates[static_cast<std::size_t>(out->selected)];
  EXPECT_EQ(c.reason, RejectReason::Collision);
  EXPECT_EQ(out->collision_step, c.fail_step);
  EXPECT_EQ(out->collision_obstacle, 1);  // the wall ahead, not the one from behind
  EXPECT_GT(out->collision_step, 10);
  EXPECT_GE(out->trajectory[10].v, in.ego.v);  // not braking towards the wall behind
  EXPECT_EQ(out->fallback_decel, 0.0);
  // Every collision-checked candidate meets an obstacle no later than the one returned.
  for (const Candidate& k : out->candidates)
    if (k.reason == RejectReason::Collision) {
      EXPECT_LE(k.fail_step, c.fail_step);
    }
  // Only the wall from behind: speeding up escapes it, an ordinary plan.
  in.obstacles = std::span<const Obstacle>(walls, 1);
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->collision_step, -1);
}

TEST(CollisionPlanner, LazyChecksStopAtTheFirstFreeCandidateAndCheckAllChecksAll) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  ASSERT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  Obstacle far;
  far.current = {200.0, 0.0, 0.0};
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 12.0, 0.0, 0.0};
  in.obstacles = std::span<const Obstacle>(&far, 1);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->collision_checks, 1u);
  config.collision.check_all = true;
  ASSERT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->collision_checks, out->feasible_count);
  std::uint32_t checked = 0;
  for (const Candidate& c : out->candidates) checked += c.collision_checked ? 1 : 0;
  EXPECT_EQ(checked, out->collision_checks);
}

TEST(CollisionPlanner, CheckAllSelectsWhatTheLazyOrderSelects) {
  // check_all checks in index order (the candidates of a longitudinal profile share its path
  // points); the selection must be the lazy order's, the cheapest free one, for any traffic.
  auto lazy = std::make_unique<Planner>();
  auto all = std::make_unique<Planner>();
  auto a = std::make_unique<PlannerOutput>();
  auto b = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  ASSERT_EQ(lazy->init(config, default_reference_path(), default_left_boundary(), default_right_boundary()), PlanStatus::Ok);
  config.collision.check_all = true;
  ASSERT_EQ(all->init(config, default_reference_path(), default_left_boundary(), default_right_boundary()), PlanStatus::Ok);
  std::vector<Obstacle> obstacles(kMaxObstacles);
  int differing_counts = 0;
  for (std::size_t k = 0; k <= 20 && k <= kMaxObstacles; k += 4) {
    PlannerInput in = default_planner_input();
    in.obstacles = {obstacles.data(), spread_obstacles(k, config.horizon.steps, config.horizon.dt, obstacles)};
    const PlanStatus sa = lazy->plan(in, *a), sb = all->plan(in, *b);
    ASSERT_EQ(sa, sb) << k;
    EXPECT_EQ(a->selected, b->selected) << k << " obstacles";
    ASSERT_EQ(a->trajectory.size(), b->trajectory.size());
    for (std::size_t i = 0; i < a->trajectory.size(); ++i) EXPECT_EQ(a->trajectory[i].x, b->trajectory[i].x) << k << " " << i;
    differing_counts += b->collision_checks > a->collision_checks ? 1 : 0;
  }
  EXPECT_GT(differing_counts, 0);  // check_all did check more than the lazy order somewhere
}

TEST(CollisionPlanner, TooManyObstaclesIsCapacity) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, test::straight_path(300.0)), PlanStatus::Ok);
  std::vector<Obstacle> many(kMaxObstacles + 1);
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 12.0, 0.0, 0.0};
  in.obstacles = many;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Capacity);
}

}  // namespace
}  // namespace rtplan

namespace rtplan {
namespace {

TEST(CollisionPlanner, ObstaclesOutOfReachAreSkippedWithoutChangingTheResult) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  auto out2 = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, test::straight_path(400.0)), PlanStatus::Ok);
  Obstacle near_car, far_car;
  near_car.current = {45.0, 0.5, 0.0};
  far_car.current = {380.0, 0.0, 0.0};  // 360 m ahead: no 3 s candidate gets there
  const Obstacle both[2] = {near_car, far_car};
  PlannerInput in;
  in.ego = {20.0, 0.0, 0.0, 12.0, 0.0, 0.0};
  in.obstacles = std::span<const Obstacle>(both, 2);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  const Trajectory with_far = out->trajectory;
  in.obstacles = std::span<const Obstacle>(both, 1);
  ASSERT_EQ(planner->plan(in, *out2), PlanStatus::Ok);
  EXPECT_EQ(std::memcmp(with_far.data(), out2->trajectory.data(), with_far.size() * sizeof(TrajectoryPoint)), 0);
  EXPECT_EQ(out->cost.total, out2->cost.total);
}

}  // namespace
}  // namespace rtplan

namespace rtplan {
namespace {

TEST(CollisionPlanner, ObstacleExistsOnlyInItsStepWindow) {
  // A box in the lane 20 m ahead that exists only at steps 25..30: the straight candidate
  // reaches it around step 20-25 (12 m/s); at steps 0..5 only it is harmless.
  auto path = straight_reference(300.0);
  const CandidateGeometry ego = straight_geometry(12.0, 31, 0.1);
  Obstacle box;
  box.current = {40.0, 0.0, 0.0};
  ObstacleSet set{};
  ErrorDetail e;
  const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.1};
  Road no_road;
  RoadStretches stretches;  // unused without a road
  box.first_step = 0;
  box.last_step = 5;
  ASSERT_EQ(prepare_all(set, std::span<const Obstacle>(&box, 1), 31, 0.1, *path, e), PlanStatus::Ok);
  EXPECT_EQ(check_collisions(ego, set, no_road, *path, spec, stretches).reason, RejectReason::None);
  box.first_step = 12;
  box.last_step = 30;
  ASSERT_EQ(prepare_all(set, std::span<const Obstacle>(&box, 1), 31, 0.1, *path, e), PlanStatus::Ok);
  const CollisionResult r = check_collisions(ego, set, no_road, *path, spec, stretches);
  EXPECT_EQ(r.reason, RejectReason::Collision);
  EXPECT_GE(r.step, 12);
  box.first_step = 9;
  box.last_step = 3;
  EXPECT_EQ(prepare_all(set, std::span<const Obstacle>(&box, 1), 31, 0.1, *path, e), PlanStatus::InvalidInput);
}

}  // namespace
}  // namespace rtplan
