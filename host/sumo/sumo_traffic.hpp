#pragma once
/// SUMO's traffic in process (libsumo, Eclipse SUMO 1.15): started from an interactive
/// scenario's configuration, presimulated, with the ego as a vehicle the others react to
/// (placed where the planner drove it, SUMO's own speed and lane-change control off), and
/// every other vehicle read back at each step. libsumo holds one simulation per process: a
/// second SumoTraffic while one lives is refused (parallel runs are processes).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "sumo/interactive_scenario.hpp"

namespace rtplan::sumo {

/// SUMO refused something (a file, an option, a vehicle); what() carries SUMO's message.
class SumoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// One SUMO vehicle at the current step, in CommonRoad's frame (the nets of the benchmark
/// have no offset): its centre, heading and size.
struct SumoVehicle {
  std::string id;
  std::string vehicle_class;  ///< SUMO's vClass: passenger, truck, bus, motorcycle, bicycle, ...
  double x = 0.0, y = 0.0;    ///< centre [m]
  double theta = 0.0;         ///< heading, counter-clockwise from +x [rad]
  double v = 0.0;             ///< speed [m/s]
  double a = 0.0;             ///< acceleration [m/s^2]
  double length = 0.0, width = 0.0;  ///< [m]
};

/// The ego's pose as SUMO places it.
struct EgoPose {
  double x = 0.0, y = 0.0, theta = 0.0;  ///< centre [m], heading [rad]
  double v = 0.0;                        ///< [m/s]
};

/// What SUMO did to its vehicles in the last step.
struct StepEvents {
  std::vector<std::string> teleported;  ///< began a teleport (SUMO moved them: a jam it resolved)
  std::vector<std::string> arrived;     ///< left the network at their routes' end
};

/// A SUMO simulation of one interactive scenario.
class SumoTraffic {
public:
  /// Loads SUMO with the folder's configuration, step length, seed and lateral resolution,
  /// and runs its presimulation steps.
  explicit SumoTraffic(const InteractiveScenario& sc);
  ~SumoTraffic();
  SumoTraffic(const SumoTraffic&) = delete;
  SumoTraffic& operator=(const SumoTraffic&) = delete;

  /// Inserts the ego (a vehicle of length x width [m]) at `pose`; it appears at the next step.
  void add_ego(const EgoPose& pose, double length, double width);
  /// Places the ego at `pose` for the next step (SUMO's front-bumper frame and compass angle
  /// are converted here); an ego SUMO dropped (its route ended) is inserted again.
  void move_ego(const EgoPose& pose);
  /// Inserts a vehicle on its route and places it at its pose: it is there after the next
  /// step, at that pose, and SUMO drives it on from then (SumoError when SUMO refuses it).
  void insert(const Insertion& v);
  /// Takes vehicle `id` out of the simulation.
  void remove(const std::string& id);
  /// One SUMO step; what happened to the vehicles in it.
  StepEvents step();
  /// Every vehicle in the network but the ego, in SUMO's order (by id).
  [[nodiscard]] std::vector<SumoVehicle> vehicles() const;
  /// SUMO's time [s].
  [[nodiscard]] double time() const;
  /// How often the ego was inserted (more than once: SUMO dropped it at its route's end).
  [[nodiscard]] int ego_insertions() const { return insertions_; }

private:
  void insert_ego(const EgoPose& pose);
  void place_ego(const EgoPose& pose);

  std::string ego_id_ = "rtplan_ego";
  double ego_length_ = 0.0, ego_width_ = 0.0;
  int insertions_ = 0;
  bool ego_gone_ = false;
};

/// The heading [rad, counter-clockwise from +x] of SUMO's angle [degrees clockwise from north].
double heading_of_sumo_angle(double degrees);
/// SUMO's angle [degrees clockwise from north] of a heading [rad].
double sumo_angle_of_heading(double theta);

}  // namespace rtplan::sumo
