#pragma once
/// Prediction of one's own (issue 41): where a vehicle will be over the horizon from its
/// state now and the lanelet it is on, for traffic whose future nobody hands the planner
/// (`rtplan sim --traffic sumo`, and recorded runs with `--prediction model`).
///
/// The model: along the lanelet's centre line at the vehicle's lateral offset, at its speed,
/// braking on at its deceleration to a standstill when it brakes; one that speeds up (above
/// PredictionSettings::speeding_accel) gets a second future that keeps speeding up (a
/// follower closing in is a threat as fast as it may come); at the first fork ahead one
/// hypothesis per successor (up to max_hypotheses), at later forks the straightest. A vehicle on no
/// lanelet in its direction keeps its speed and heading (a straight line).
#include <cstddef>
#include <vector>

#include "commonroad/scenario.hpp"
#include "rtplan/obstacle.hpp"

namespace rtplan::sim {

/// How a vehicle is matched to a lanelet, and how many futures it may have.
struct PredictionSettings {
  double match_distance = 2.5;  ///< farthest from a centre line a vehicle is on that lanelet [m]
  double match_heading = 0.6;   ///< most its heading may differ from the lane's [rad] (34 degrees)
  std::size_t max_hypotheses = 3;  ///< futures at the first fork ahead
  double standing_speed = 0.1;  ///< below it a vehicle is predicted to stand [m/s]
  /// Above this acceleration a vehicle also gets a future that keeps accelerating [m/s^2].
  double speeding_accel = 0.5;
};

/// Which recorded-run prediction the planner gets (`rtplan sim --prediction`).
enum class PredictionSource {
  Recorded,  ///< the file's recorded future (the default: the record is the truth)
  Model,     ///< LanePredictor from each present state
};

/// The lanelets of a scenario, prepared once, and the prediction of vehicles on them.
class LanePredictor {
public:
  explicit LanePredictor(const commonroad::Scenario& sc, PredictionSettings settings = {});

  /// The futures of a vehicle at `now`: one or more hypotheses of `points` poses each at
  /// 0, dt, 2 dt, ... [s] (the first is `now`'s pose).
  [[nodiscard]] std::vector<std::vector<Pose>> predict(const commonroad::State& now, std::size_t points, double dt) const;

private:
  struct Lane {
    commonroad::LaneletId id = 0;
    std::vector<Point2> points;  ///< the centre line
    std::vector<double> s;       ///< arc length at each point [m]
    std::vector<std::size_t> successors;  ///< indices into lanes_
    Point2 lo{}, hi{};           ///< bounding box of the centre line [m]
  };
  struct Match {
    std::size_t lane = 0;
    double s = 0.0, d = 0.0;  ///< where the vehicle is along it and beside it [m]
  };
  bool match(const commonroad::State& now, Match& out) const;
  std::vector<std::vector<std::size_t>> branches(const Match& m, double length) const;
  std::size_t straightest(std::size_t from) const;

  std::vector<Lane> lanes_;
  PredictionSettings settings_;
};

/// The distance [m] a vehicle at speed v [m/s] and acceleration a [m/s^2] drives in t [s]
/// under the model: v t, or braking at a to a standstill when a < 0.
double predicted_distance(double v, double a, double t);

}  // namespace rtplan::sim
