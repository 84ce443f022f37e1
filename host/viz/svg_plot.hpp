#pragma once
/// A small SVG plot: data bounds mapped onto a fixed canvas, axes with ticks and labels,
/// polylines and a legend. Equal axis scales are optional (for x-y maps).
#include <string>
#include <vector>

namespace rtplan::host {

/// One line of the plot in data coordinates.
struct SvgLine {
  std::vector<double> x;
  std::vector<double> y;
  std::string color = "#000";  ///< CSS colour
  double width = 1.0;          ///< stroke width [px]
  bool dashed = false;
  std::string fill;            ///< non-empty: a closed, filled polygon in this colour
};

/// A plot with axes, lines and a legend, rendered to an SVG document.
class SvgPlot {
public:
  SvgPlot(std::string title, std::string x_label, std::string y_label, bool equal_axes);
  void add_line(SvgLine line);
  /// Adds a closed polygon filled with `fill` and outlined in `stroke`.
  void add_polygon(std::vector<double> x, std::vector<double> y, const std::string& fill, const std::string& stroke);
  /// Adds a legend entry drawn as a short line in `color`.
  void add_legend(const std::string& label, const std::string& color, double width);
  /// The complete SVG document.
  [[nodiscard]] std::string render() const;

private:
  std::string title_, x_label_, y_label_;
  bool equal_axes_;
  std::vector<SvgLine> lines_;
  std::vector<SvgLine> legend_;  // x/y unused; label in legend_labels_
  std::vector<std::string> legend_labels_;
};

/// Green (t = 0) to red (t = 1) as an "rgb(...)" colour.
std::string green_to_red(double t);

}  // namespace rtplan::host
