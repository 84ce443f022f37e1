#pragma once
/// Initialising the planner on a reference that comes without planner settings (a CommonRoad
/// route, an Autoware Path): the reference preparation relaxed step by step while the centre
/// line needs it. The simulation and `rtplan node` (for an Autoware Path) use the same ladder.
#include <span>

#include "rtplan/planner.hpp"

namespace rtplan::sim {

/// Initialises `planner` on the reference, relaxing the reference preparation step by step
/// when the centre line needs it: more smoothing for kinks (up to 16 m), then a higher
/// curvature bound with a narrower projection tube (0.19 1/m and 5 m, 0.3 1/m and 3 m, then
/// 0.4 1/m and 2 m), and only then a filter that cuts corners; a narrower tube for a
/// reference that comes back near itself, a coarser step for a long one. A tight turn is
/// followed, not cut: a reference smoothed beyond the configured length on which a car
/// centred (after the road fit) leaves the road, and which runs more than 0.25 m from the
/// centre line (before the fit), sends the ladder to the next curvature bound with a tube of
/// 3 m or more; of those that prepare a reference the one closest to the centre line is
/// kept. Where the road has room for the cut, the smoother, faster line stays. `cfg` is left
/// as the configuration the planner runs with (or the last one tried). The tube narrows in
/// 1 m steps while it is wider than `min_tube` [m].
PlanStatus init_with_ladder(Planner& planner, PlannerConfig& cfg, std::span<const Point2> reference,
                            std::span<const Point2> left, std::span<const Point2> right, double min_tube = 1.5);

}  // namespace rtplan::sim
