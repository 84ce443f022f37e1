#pragma once
/// CommonRoad scenario data (2020a, and the 2018b files of the set), as the loader reads it.
/// Times are integer steps; seconds = step * dt. Positions of states are the shape centre.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rtplan/reference_path.hpp"

namespace rtplan::commonroad {

/// A closed interval [lo, hi]; an exact value has lo == hi.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  [[nodiscard]] bool contains(double v) const { return v >= lo && v <= hi; }
};

/// An orientation interval [rad] moved by a whole number of turns so that lo lies in
/// (-pi, pi]: CommonRoad does not normalise them, a file may give one any number of 2 pi
/// away. One of 2 pi or more is the full turn from lo.
Interval normalised_orientation(const Interval& iv);

/// One shape: rectangle (length, width), circle (radius) or polygon, placed at `center`
/// rotated by `orientation` in the frame it belongs to (obstacle frame or world).
struct Shape {
  enum class Kind { Rectangle, Circle, Polygon } kind = Kind::Rectangle;
  double length = 0.0, width = 0.0, radius = 0.0;
  std::vector<Point2> vertices;  ///< polygon
  Point2 center{};               ///< offset of the shape's centre
  double orientation = 0.0;      ///< rotation of the shape [rad]
};

/// The world polygon(s) of a set of shapes at a pose (circles as 16-gons).
std::vector<std::vector<Point2>> place_shapes(const std::vector<Shape>& shapes, double x, double y, double theta);

/// A lanelet's stop line: two points (none: the lanelet's end), and what it names.
struct StopLineDef {
  std::vector<Point2> points;  ///< the line's ends, or empty
  std::vector<int> signs;      ///< trafficSignRef
  std::vector<int> lights;     ///< trafficLightRef
};

/// A lanelet's id: CommonRoad's ids are integers, and maps drawn from OpenStreetMap number
/// their lanelets beyond 32 bits (3041600000): 64-bit.
using LaneletId = std::int64_t;

/// A lanelet: bounds in driving direction, centre line = mean of the bounds.
struct Lanelet {
  LaneletId id = 0;
  std::vector<Point2> left, right, center;
  std::vector<LaneletId> successors, predecessors;
  LaneletId adjacent_left = 0, adjacent_right = 0;  ///< 0: none
  bool left_same_direction = true, right_same_direction = true;
  std::vector<std::string> types;
  std::vector<int> signs;   ///< trafficSignRef
  std::vector<int> lights;  ///< trafficLightRef
  std::optional<StopLineDef> stop_line;
  std::optional<double> speed_limit;  ///< the 2018b <speedLimit> [m/s]
  [[nodiscard]] std::vector<Point2> polygon() const;  ///< left bound, then right bound reversed
};

/// One element of a traffic sign: its id as the file gives it ("274", "R2-1", "206") and
/// its additional values (a limit in m/s, ...). Unknown ids are kept as they are.
struct TrafficSignElement {
  std::string id;
  std::vector<std::string> values;
};

/// The right of way a sign gives the lanelet it stands on at the junction ahead.
enum class SignPriority {
  Yield,            ///< give way: 205, R1-2, and the stop signs 206, R1-1
  RightBeforeLeft,  ///< 102: the vehicle from the right goes first
  Priority,         ///< a priority road or the right of way at the next junction: 306, 301
};

/// A traffic sign: its elements (a post may carry several).
struct TrafficSign {
  int id = 0;
  std::vector<TrafficSignElement> elements;
  /// The smallest maximum speed among its elements (274 and the 274.x of every country,
  /// R2-1) [m/s], if it has one.
  [[nodiscard]] std::optional<double> max_speed() const;
  /// Whether an element is a stop sign (206, R1-1).
  [[nodiscard]] bool is_stop() const;
  /// What it says about the right of way at the junction ahead, if anything.
  [[nodiscard]] std::optional<SignPriority> priority() const;
};

/// A traffic light's colour.
enum class LightColor { Red, RedYellow, Green, Yellow, Inactive };

/// A phase of a light's cycle: its colour for `duration` steps.
struct LightPhase {
  LightColor color = LightColor::Red;
  int duration = 0;  ///< [steps], > 0
};

/// A traffic light: its cycle repeats from step `offset`; `direction` the turns it governs.
struct TrafficLight {
  int id = 0;
  std::vector<LightPhase> cycle;  ///< not empty
  int offset = 0;                 ///< [steps]
  bool active = true;
  std::string direction = "all";  ///< left, straight, right, leftStraight, straightRight, leftRight, all
  /// The colour at scenario step k (Inactive for an inactive light).
  [[nodiscard]] LightColor color_at(long long k) const;
  /// Whether the light governs a turn ("left", "straight", "right"; empty: unknown, so yes).
  [[nodiscard]] bool governs(const std::string& turn) const;
};

/// An intersection's incoming: its lanelets and the successors by turn.
struct Incoming {
  std::vector<LaneletId> lanelets;
  std::vector<LaneletId> left, straight, right;
};

/// An obstacle state at an integer time step.
struct State {
  int step = 0;
  double x = 0.0, y = 0.0, theta = 0.0, v = 0.0, a = 0.0;
  std::optional<double> yaw_rate;  ///< [rad/s], where the file gives one
};

/// A set-based prediction entry: world-frame shapes occupied during a time interval.
struct Occupancy {
  Interval time;              ///< steps
  std::vector<Shape> shapes;  ///< world frame
};

/// A static or dynamic obstacle.
struct Obstacle {
  int id = 0;
  bool dynamic = false;
  std::string type;
  std::vector<Shape> shapes;     ///< one, or a shape group
  State initial;
  std::vector<State> trajectory;  ///< recorded states after the initial one (may be empty)
  std::vector<Occupancy> occupancies;  ///< set-based prediction, where the file has one
  /// The obstacle's state at `step`, or nothing outside its recorded time span.
  [[nodiscard]] std::optional<State> at(int step) const;
  /// The world polygons the obstacle occupies at `step`: its shape at its state, else the
  /// occupancies whose time interval contains the step (empty: not there).
  [[nodiscard]] std::vector<std::vector<Point2>> occupied_at(int step) const;
};

/// One goal state: every given field must hold.
struct GoalState {
  std::optional<Interval> time;         ///< steps
  std::vector<LaneletId> lanelets;      ///< position as lanelets (any of them)
  std::vector<Shape> shapes;            ///< position as world shapes (any of them)
  std::optional<Interval> velocity;     ///< [m/s]
  std::optional<Interval> orientation;  ///< [rad], not normalised
};

/// A planning problem: initial state and goal states (reached if any matches).
struct PlanningProblem {
  int id = 0;
  State initial;
  std::vector<GoalState> goals;
};

/// A whole scenario file.
struct Scenario {
  std::string file;            ///< path it was read from
  std::string name;            ///< file name without .xml (names the results)
  std::string benchmark_id;
  std::string version;
  double dt = 0.1;             ///< time step size [s]
  std::map<LaneletId, Lanelet> lanelets;
  std::map<int, TrafficSign> signs;
  std::map<int, TrafficLight> lights;
  std::vector<Incoming> incomings;
  std::vector<Obstacle> obstacles;
  std::vector<PlanningProblem> problems;
};

}  // namespace rtplan::commonroad
