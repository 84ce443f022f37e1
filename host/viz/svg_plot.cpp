#include "viz/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/output_text.hpp"

namespace rtplan::host {
namespace {

constexpr double kWidth = 900, kHeight = 600, kLeft = 70, kRight = 180, kTop = 40, kBottom = 55;

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
};

double nice_step(double range) {
  const double raw = range / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

std::string num(double v) {
  if (std::fabs(v) < 5e-3) v = 0.0;  // no "-0.00"
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string escape(const std::string& s) { return xml_escape(s); }

}  // namespace

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label, bool equal_axes)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)), equal_axes_(equal_axes) {}

void SvgPlot::add_line(SvgLine line) { lines_.push_back(std::move(line)); }

void SvgPlot::add_polygon(std::vector<double> x, std::vector<double> y, const std::string& fill,
                          const std::string& stroke) {
  SvgLine l;
  l.x = std::move(x);
  l.y = std::move(y);
  l.fill = fill;
  l.color = stroke;
  lines_.push_back(std::move(l));
}

void SvgPlot::add_legend(const std::string& label, const std::string& color, double width) {
  SvgLine l;
  l.color = color;
  l.width = width;
  legend_.push_back(l);
  legend_labels_.push_back(label);
}

std::string SvgPlot::render() const {
  Bounds b;
  for (const SvgLine& l : lines_)
    for (std::size_t i = 0; i < l.x.size(); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) continue;
      b.x0 = std::min(b.x0, l.x[i]); b.x1 = std::max(b.x1, l.x[i]);
      b.y0 = std::min(b.y0, l.y[i]); b.y1 = std::max(b.y1, l.y[i]);
    }
  if (!(b.x0 <= b.x1)) b = {0, 1, 0, 1};
  // Padding relative to the data's span, so that millisecond plots are as readable as
  // maps in metres; a flat range gets a span of its own size (or 1).
  auto pad = [](double lo, double hi, double share) {
    return hi > lo ? share * (hi - lo) : std::max(0.5, 0.5 * std::fabs(lo));
  };
  const double pad_x = pad(b.x0, b.x1, 0.05), pad_y = pad(b.y0, b.y1, 0.08);
  b.x0 -= pad_x; b.x1 += pad_x; b.y0 -= pad_y; b.y1 += pad_y;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  double sx = pw / (b.x1 - b.x0), sy = ph / (b.y1 - b.y0);
  if (equal_axes_) {  // same scale on both axes; widen the tighter range
    const double s = std::min(sx, sy);
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    b.x0 = cx - 0.5 * pw / s; b.x1 = cx + 0.5 * pw / s; b.y0 = cy - 0.5 * ph / s; b.y1 = cy + 0.5 * ph / s;
    sx = sy = s;
  }
  auto px = [&](double x) { return kLeft + (x - b.x0) * sx; };
  auto py = [&](double y) { return kTop + ph - (y - b.y0) * sy; };
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
                  "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o += "<text x=\"" + num(kLeft) + "\" y=\"24\" font-size=\"16\">" + escape(title_) + "</text>\n";
  // Axes, ticks and grid.
  o += "<g stroke=\"#ccc\" stroke-width=\"0.5\">\n";
  std::string labels;
  const double stx = nice_step(b.x1 - b.x0), sty = nice_step(b.y1 - b.y0);
  for (double t = std::ceil(b.x0 / stx) * stx; t <= b.x1; t += stx) {
    o += "<line x1=\"" + num(px(t)) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(px(t)) + "\" y2=\"" + num(kTop + ph) + "\"/>\n";
    labels += "<text x=\"" + num(px(t)) + "\" y=\"" + num(kTop + ph + 16) + "\" text-anchor=\"middle\">" + num(t) + "</text>\n";
  }
  for (double t = std::ceil(b.y0 / sty) * sty; t <= b.y1; t += sty) {
    o += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(py(t)) + "\" x2=\"" + num(kLeft + pw) + "\" y2=\"" + num(py(t)) + "\"/>\n";
    labels += "<text x=\"" + num(kLeft - 6) + "\" y=\"" + num(py(t) + 4) + "\" text-anchor=\"end\">" + num(t) + "</text>\n";
  }
  o += "</g>\n" + labels;
  o += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  o += "<text x=\"" + num(kLeft + pw / 2) + "\" y=\"" + num(kHeight - 14) + "\" text-anchor=\"middle\">" + escape(x_label_) + "</text>\n";
  o += "<text transform=\"translate(18 " + num(kTop + ph / 2) + ") rotate(-90)\" text-anchor=\"middle\">" + escape(y_label_) + "</text>\n";
  o += "<defs><clipPath id=\"plot\"><rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(pw) +
       "\" height=\"" + num(ph) + "\"/></clipPath></defs>\n<g clip-path=\"url(#plot)\" fill=\"none\">\n";
  for (const SvgLine& l : lines_) {
    o += std::string(l.fill.empty() ? "<polyline" : "<polygon fill=\"" + l.fill + "\"") + " stroke=\"" + l.color +
         "\" stroke-width=\"" + num(l.width) + "\"" + (l.dashed ? " stroke-dasharray=\"6 4\"" : "") + " points=\"";
    for (std::size_t i = 0; i < l.x.size(); ++i)
      if (std::isfinite(l.x[i]) && std::isfinite(l.y[i])) o += num(px(l.x[i])) + "," + num(py(l.y[i])) + " ";
    o += "\"/>\n";
  }
  o += "</g>\n";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const double y = kTop + 14 + 20.0 * static_cast<double>(i), x = kWidth - kRight + 12;
    o += "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 24) + "\" y2=\"" + num(y) + "\" stroke=\"" +
         legend_[i].color + "\" stroke-width=\"" + num(std::max(2.0, legend_[i].width)) + "\"/>\n";
    o += "<text x=\"" + num(x + 30) + "\" y=\"" + num(y + 4) + "\">" + escape(legend_labels_[i]) + "</text>\n";
  }
  return o + "</svg>\n";
}

std::string green_to_red(double t) {
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
  char b[40];
  std::snprintf(b, sizeof b, "rgb(%d,%d,40)", static_cast<int>(40 + 200 * t), static_cast<int>(190 - 150 * t));
  return b;
}

}  // namespace rtplan::host
