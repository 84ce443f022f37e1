#pragma once
/// The files of `rtplan plan`: trajectory.json/.csv and candidates.json, numbers written
/// with 17 significant digits so that they read back bit-identical.
#include <nlohmann/json.hpp>
#include <string>

#include "rtplan/planner.hpp"

namespace rtplan::host {

/// The trajectory as CSV with the header t,x,y,v,a,theta,kappa, one row per state.
std::string trajectory_csv(const Trajectory& trajectory);
/// The output as JSON: status, selected, cost terms, rejections and the states.
nlohmann::json output_json(const PlannerOutput& output);
/// Every candidate: samples, cost terms, feasibility and rejection reason.
nlohmann::json candidates_json(const PlannerOutput& output);
/// The cost terms of one candidate as a JSON object.
nlohmann::json cost_json(const CostTerms& cost);

}  // namespace rtplan::host
