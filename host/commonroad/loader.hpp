#pragma once
/// CommonRoad XML loader (pugixml). Lenient where the meaning is clear (elements out of
/// order, ids reused across element types, trajectory states at time 0, missing goals);
/// otherwise a LoadError naming the file, the element and its id.
#include <stdexcept>
#include <string>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// The largest time step a file may name (CommonRoad's times are unbounded integers): 10^8
/// steps, 115 days at 0.1 s, far below where a step plus a run's length overflows an int.
inline constexpr int kMaxTimeStep = 100000000;

/// A scenario file could not be read; what() says "FILE: <element id=..>: problem".
class LoadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Reads a CommonRoad scenario file.
Scenario load_scenario(const std::string& path);
/// Parses CommonRoad XML text (`name` appears in messages).
Scenario parse_scenario(const std::string& xml, const std::string& name);

}  // namespace rtplan::commonroad
