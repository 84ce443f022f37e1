#pragma once
/// How the simulation judges "on the road", independently of the planner's road model:
/// the whole footprint (its corners and points along its sides) must lie within the map's
/// lanelets (commonroad::LaneletUnion, open lane ends continued) or within the judge's
/// tolerance of them.
#include "commonroad/lanelet_union.hpp"

namespace rtplan::sim {

/// The footprint test against a scenario's lanelets.
class RoadJudge {
public:
  /// Takes every lanelet of `sc`; `tolerance` [m] is how far a point may lie outside.
  RoadJudge(const commonroad::Scenario& sc, double tolerance) : road_(sc), tolerance_(tolerance) {}
  /// How far the footprint of a `length` x `width` box at (x, y, theta) reaches outside
  /// the lanelets, at the worst of its checked points [m]; 0 when it lies inside.
  [[nodiscard]] double outside(double x, double y, double theta, double length, double width) const;

private:
  commonroad::LaneletUnion road_;
  double tolerance_ = 0.0;
};

}  // namespace rtplan::sim
