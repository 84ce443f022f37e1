/// The planner's step 8: which candidate is selected, and which are checked against the
/// traffic and the road on the way (lazily in cost order, in the order of cost bounds, or
/// every feasible one).
#include "rtplan/planner.hpp"

#include "rtplan/cost_bound.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {

bool Planner::pruning() const { return config_.collision.prune && !config_.collision.check_all; }

CostBoundContext Planner::bound_context(double v_des) const {
  return {v_des, kSpeedBoundSlack * config_.vehicle.v_max, static_cast<int>(config_.cost.velocity_exponent)};
}

void Planner::defer_one(Candidate& c, std::uint16_t index, std::size_t p, std::size_t q, PlannerOutput& out) {
  start_candidate(c, p, q);
  if (c.reason != RejectReason::None) {  // the longitudinal profile alone rejects it
    c.cost = {};
    c.cost.total = kInfinity;
    ++out.rejections[static_cast<std::size_t>(c.reason)];
    return;
  }
  // Pending: its cost.total holds the coarse bound until it is refined, evaluated or pruned
  // (the other terms are set then).
  const double bound = low_speed_ ? cost_lower_bound(lon_, p, config_.cost)
                                  : cost_lower_bound(lon_, p, lat_, q, speed_envelope_[p], config_.cost);
  c.reason = RejectReason::Pruned;
  c.cost.total = bound >= 0.0 ? bound : 0.0;  // a NaN bound bounds nothing: evaluated first
  pending_.add(index);
}

bool Planner::refine_bound(Candidate& c, std::uint16_t index, const CostBoundContext& ctx) {
  if (low_speed_ || pending_.refined(index)) return false;  // low speed: no finer bound
  const double fine =
      cost_lower_bound(lon_, c.lon, lat_, c.lat, pair_speed_bound(lon_, c.lon, lat_, c.lat, ctx), config_.cost);
  if (!(fine > c.cost.total)) return false;  // no tighter (rounding): evaluate it
  c.cost.total = fine;
  pending_.push_refined(index);
  return true;
}

std::int32_t Planner::cheapest_unchecked() const {
  std::int32_t best = -1;
  double best_cost = kInfinity;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& c = candidates_[i];
    // Strict < keeps the lowest index on ties: deterministic.
    if (c.reason == RejectReason::None && !c.collision_checked && c.cost.total < best_cost) {
      best_cost = c.cost.total;
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

bool Planner::may_evaluate(const PlannerOutput& out) const {
  return !config_.budget.enabled || out.evaluations < config_.budget.evaluations;
}

bool Planner::may_check() const { return !config_.budget.enabled || candidate_checks_ < config_.budget.checks; }

void Planner::mark_over_budget(Candidate& c, PlannerOutput& out) {
  c.reason = RejectReason::OverBudget;
  c.cost = {};
  c.cost.total = kInfinity;
  ++out.rejections[static_cast<std::size_t>(RejectReason::OverBudget)];
  out.budget_exhausted = true;
}

void Planner::leave_unchecked(PlannerOutput& out) {
  for (Candidate& c : candidates_) {
    if (c.reason != RejectReason::None || c.collision_checked) continue;
    mark_over_budget(c, out);
    --out.feasible_count;
  }
}

bool Planner::check_and_mark(Candidate& c, PlannerOutput& out) {
  ++candidate_checks_;
  CollisionResult r = check_candidate(c, out);
  c.collision_checked = true;
  // Free: its points are within the friction circle, and the steps between them must be
  // too, as the simulation's judge and the supervisor measure them (a curve at the limit
  // while speeding up needed 12.3 m/s^2 over a step whose points needed less than 11.5).
  // out.trajectory is scratch until the selected candidate is written into it.
  if (r.reason == RejectReason::None) {
    write_candidate(c, arc_lat_, out.trajectory);
    if (steps_within_friction(out.trajectory)) return true;
    r.reason = RejectReason::Curvature;
  }
  c.reason = r.reason;
  c.fail_step = r.step;
  c.obstacle = static_cast<std::int16_t>(r.obstacle);
  c.cost.total = kInfinity;
  ++out.rejections[static_cast<std::size_t>(r.reason)];
  --out.feasible_count;
  return false;
}

std::int32_t Planner::select_collision_free(double v_des, PlannerOutput& out) {
  if (pruning()) return select_in_bound_order(cost_context(v_des), bound_context(v_des), out);
  if (!config_.collision.check_all) {
    // Lazily in cost order: each candidate at most once, so at most candidate_count checks
    // of at most (N + 1) x obstacles shape tests.
    for (std::int32_t i = cheapest_unchecked(); i >= 0 && may_check(); i = cheapest_unchecked())
      if (check_and_mark(candidates_[static_cast<std::size_t>(i)], out)) return i;
    leave_unchecked(out);
    return -1;
  }
  // Every feasible candidate, in index order (the candidates of one longitudinal profile
  // follow each other and share its path points); the cheapest free one is selected, ties
  // to the lower index: what the lazy order would select.
  std::int32_t selected = -1;
  double best = kInfinity;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    Candidate& c = candidates_[i];
    if (c.reason != RejectReason::None || c.collision_checked) continue;
    if (!may_check()) break;
    if (check_and_mark(c, out) && c.cost.total < best) {
      best = c.cost.total;
      selected = static_cast<std::int32_t>(i);
    }
  }
  leave_unchecked(out);  // those the checks did not reach (none within budget)
  return selected;
}

std::int32_t Planner::select_in_bound_order(const CostContext& ctx, const CostBoundContext& bound_ctx,
                                            PlannerOutput& out) {
  // The lazy selection's result, evaluating only what it needs: `best` is the cheapest
  // evaluated, feasible and unchecked candidate (ties to the lower index). Once it costs
  // less than the least bound still pending, no pending candidate can cost as little, so
  // it is the one the lazy order checks next. With the work budget's evaluations spent, a
  // candidate is still popped (its bound refined) but not evaluated; with its checks spent,
  // nothing more is checked.
  std::int32_t best = -1;
  bool checks_spent = false;
  for (;;) {
    const double next = pending_.empty() ? kInfinity : pending_.least_bound();
    if (best >= 0 && candidates_[static_cast<std::size_t>(best)].cost.total < next) {
      if (!may_check()) {
        checks_spent = true;
        best = -1;
        break;
      }
      if (check_and_mark(candidates_[static_cast<std::size_t>(best)], out)) break;
      best = cheapest_unchecked();  // pending candidates have reason Pruned: not among them
      continue;
    }
    if (pending_.empty()) break;  // every candidate reached, none feasible and free
    const std::uint16_t i = pending_.pop();
    Candidate& c = candidates_[i];
    if (refine_bound(c, i, bound_ctx)) continue;  // back in the order with its own bound
    if (!may_evaluate(out)) {
      mark_over_budget(c, out);
      continue;
    }
    evaluate_one(c, c.lon, c.lat, ctx, out);
    if (c.reason != RejectReason::None) continue;
    const double limit = best >= 0 ? candidates_[static_cast<std::size_t>(best)].cost.total : kInfinity;
    if (c.cost.total < limit || (c.cost.total == limit && best >= 0 && i < best)) best = i;
  }
  // The rest are pruned (their bounds exceed the selected candidate's cost) or, the checks
  // spent before they were reached, over the budget.
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    Candidate& c = candidates_[pending_.left()[k]];
    if (checks_spent) {
      mark_over_budget(c, out);
      continue;
    }
    c.cost = {};
    c.cost.total = kInfinity;
    ++out.rejections[static_cast<std::size_t>(RejectReason::Pruned)];
  }
  if (checks_spent) leave_unchecked(out);
  return best;
}

}  // namespace rtplan
