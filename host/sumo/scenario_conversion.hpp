#pragma once
/// SUMO traffic on any CommonRoad file (issue 41 part 5): the map as a SUMO net
/// (sumo/plain_network.hpp, built by Eclipse SUMO's netconvert), the recorded vehicles as
/// SUMO vehicles on routes along their records (sumo/recorded_routes.hpp), and a SUMO
/// configuration that runs them from the planning problem's first step on.
#include <string>

#include "commonroad/scenario.hpp"
#include "sumo/interactive_scenario.hpp"

namespace rtplan::sumo {

/// Converts `sc` (read from `file`) for planning problem `pp` into folder `dir` (created;
/// net.nod.xml, net.edg.xml, net.con.xml, net.net.xml, routes.rou.xml, sumo.cfg and
/// netconvert.log): an InteractiveScenario that starts SUMO one step before the problem's
/// first step (the vehicles recorded there are inserted in it), with a seed from the file's
/// name. Throws InteractiveError naming the file when netconvert fails (its log's last
/// lines) or the map has no lanelet SUMO can drive.
InteractiveScenario convert_for_sumo(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp,
                                     const std::string& file, const std::string& dir);

}  // namespace rtplan::sumo
