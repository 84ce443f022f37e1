// The limits of a path as stretches split into bands (band_stretches.hpp).
#include "commonroad/band_stretches.hpp"

#include <algorithm>
#include <limits>

namespace rtplan::commonroad {
namespace {

/// Whether limit a binds harder than b (none binds least).
bool lower(const std::optional<double>& a, const std::optional<double>& b) { return a && (!b || *a < *b); }

}  // namespace

void BandStretches::add(std::size_t k, const std::vector<std::optional<double>>& columns) {
  Stretch row{k, k, {}, {}};
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (j > 0 && columns[j] == columns[j - 1]) continue;
    if (j > 0) row.edges.push_back((static_cast<double>(j) - 0.5 - bands_) * d_step_);
    row.values.push_back(columns[j]);
  }
  if (open_ && open_->values == row.values && open_->last + 1 == k) {
    // The same bands: merged, each edge moved towards the higher limit's side.
    std::vector<double> edges = open_->edges;
    for (std::size_t i = 0; i < edges.size(); ++i)
      edges[i] = lower(row.values[i], row.values[i + 1]) ? std::max(edges[i], row.edges[i]) : std::min(edges[i], row.edges[i]);
    if (std::is_sorted(edges.begin(), edges.end()) && std::adjacent_find(edges.begin(), edges.end()) == edges.end()) {
      open_->edges = std::move(edges);
      open_->last = k;
      return;
    }
  }
  close();
  open_ = std::move(row);
}

void BandStretches::close() {
  if (open_) done_.push_back(std::move(*open_));
  open_.reset();
}

std::vector<SpeedLimit> BandStretches::finish(double spacing, double length) {
  close();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<SpeedLimit> out;
  for (const Stretch& st : done_) {
    const double lo = std::max(0.0, (static_cast<double>(st.first) - 0.5) * spacing);
    const double hi = std::min(length, (static_cast<double>(st.last) + 0.5) * spacing);
    if (!(lo < hi)) continue;
    for (std::size_t i = 0; i < st.values.size(); ++i)
      if (st.values[i])
        out.push_back({lo, hi, *st.values[i], i == 0 ? -kInf : st.edges[i - 1], i + 1 == st.values.size() ? kInf : st.edges[i]});
  }
  done_.clear();
  return out;
}

}  // namespace rtplan::commonroad
