#pragma once
/// The posted limits of a path as the planner takes them: stretches of arc length, each
/// split across the path into bands of one limit. Samples along the path (one per
/// `spacing`), each a row of columns across it, are merged into one stretch while their
/// bands keep the same limits in the same order; where a band's edge moves between the
/// samples of a stretch, the lower limit gets the wider band (a limit may start early
/// across, never late).
#include <cstddef>
#include <optional>
#include <vector>

#include "rtplan/traffic_rules.hpp"

namespace rtplan::commonroad {

class BandStretches {
public:
  /// Columns `d_step` [m] apart, `bands` on each side of the path (2 bands + 1 per row).
  BandStretches(double d_step, int bands) : d_step_(d_step), bands_(bands) {}
  /// Sample k's columns, right to left (none: no limit there); samples come in order.
  void add(std::size_t k, const std::vector<std::optional<double>>& columns);
  /// The limits, sorted by s_lo, samples `spacing` [m] apart on a path `length` [m] long:
  /// sample k covers k spacing +- spacing / 2. The outermost bands reach across the whole
  /// width.
  std::vector<SpeedLimit> finish(double spacing, double length);

private:
  /// One stretch being merged: its samples, its bands' limits and the edges between them.
  struct Stretch {
    std::size_t first = 0, last = 0;
    std::vector<std::optional<double>> values;  ///< per band, right to left
    std::vector<double> edges;                  ///< between band i and i + 1 [m]
  };
  void close();

  double d_step_;
  int bands_;
  std::optional<Stretch> open_;
  std::vector<Stretch> done_;
};

}  // namespace rtplan::commonroad
