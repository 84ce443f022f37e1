#pragma once
/// A CommonRoad interactive scenario folder (issue 41): the CommonRoad file (map, planning
/// problem), SUMO's configuration (net and routes) and the benchmark's run settings
/// (simulation_config.json). Read without SUMO: what is wrong with a folder is said before
/// any simulation starts.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtplan::sumo {

/// A folder is not an interactive scenario, or one of its files is unusable; what() names
/// the folder or file and what is wrong.
class InteractiveError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A vehicle SUMO takes over at its first recorded state (a converted file's): inserted on
/// its route and placed at that pose before the step that makes it step `step`.
struct Insertion {
  int step = 0;           ///< the scenario step it first has
  std::string id;         ///< SUMO's vehicle id (the obstacle's id)
  std::string route, type;  ///< ids in the routes file
  double x = 0.0, y = 0.0, theta = 0.0, v = 0.0;  ///< centre [m], heading [rad], speed [m/s]
  double length = 0.0;    ///< [m] (SUMO places the front)
  /// It stands through its whole record (a parked car): SUMO holds it at speed 0, so that
  /// its vehicles queue behind it instead of driving it off.
  bool hold = false;
};

/// The run settings of the benchmark (simulation_config.json), with the files they go with.
struct InteractiveScenario {
  std::string dir;          ///< the folder as given
  std::string name;         ///< the folder's name (the scenario's)
  std::string commonroad;   ///< <dir>/<x>.cr.xml: map and planning problem
  std::string sumo_config;  ///< <dir>/<x>.sumo.cfg: net and routes
  double dt = 0.1;                 ///< step length [s]
  int presimulation_steps = 0;     ///< SUMO runs these before the ego starts
  int simulation_steps = 0;        ///< the ego's steps the benchmark runs
  int seed = 0;                    ///< SUMO's random seed
  /// SUMO's sublane resolution [m]; none where the configuration sets lanechange.duration
  /// (SUMO takes one of the two lane-change models, not both) or the settings give none.
  std::optional<double> lateral_resolution{};
  /// SUMO's vehicles nearer than this to the ego's footprint when it is inserted are taken
  /// out of the simulation (the benchmark's protection_margin; 2 m without one) [m].
  double protection_margin = 2.0;
  /// The file's dynamic obstacles that stay recorded among SUMO's vehicles (a converted
  /// file's pedestrians, ...: sumo/scenario_conversion.hpp); an interactive scenario's are
  /// all SUMO's.
  std::vector<int> recorded;
  /// The vehicles SUMO takes over at their first state, by step (a converted file's; an
  /// interactive scenario's come from its routes file).
  std::vector<Insertion> insertions;
};

/// Whether `path` is a folder (an interactive scenario is one; a CommonRoad file is not).
bool is_scenario_folder(const std::string& path);

/// Reads the folder: exactly one *.cr.xml and one *.sumo.cfg in it, simulation_config.json
/// with dt > 0, presimulation_steps >= 0, simulation_steps > 0 and random_seed (integers in
/// range); throws InteractiveError naming what is missing or wrong.
InteractiveScenario read_interactive(const std::string& dir);

}  // namespace rtplan::sumo
