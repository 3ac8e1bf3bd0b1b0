#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace invoc::report {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// A tick label: as short as the tick step allows.
std::string TickLabel(double v, double step) {
  if (std::abs(v) < step * 1e-9) v = 0.0;
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[32];
  if (std::abs(v) >= 1e5 || (v != 0.0 && std::abs(v) < 1e-4))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 8), v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  /// A non-degenerate range with a small margin.
  void Finish() {
    if (empty()) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
      const double pad = std::max(1e-3, std::abs(lo) * 0.05);
      lo -= pad;
      hi += pad;
    }
    const double m = 0.04 * (hi - lo);
    lo -= m;
    hi += m;
  }
};

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    step = f * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9; t += step) ticks.push_back(t);
  return ticks;
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

LinePlot::LinePlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void LinePlot::AddSeries(PlotSeries series) { series_.push_back(std::move(series)); }

void LinePlot::AddSeries(const std::string& name, std::vector<double> x, std::vector<double> y) {
  PlotSeries s;
  s.name = name;
  s.x = std::move(x);
  s.y = std::move(y);
  series_.push_back(std::move(s));
}

std::string LinePlot::Render(double left, double top, double width, double height) const {
  // Plot area inside the panel: room for the title, tick labels and axis labels.
  // The legend's entries in rows below the x-axis label (about 6 px per character).
  const double ml = 62, mr = 14, mt = 28;
  const double pw = std::max(10.0, width - ml - mr);
  struct LegendEntry {
    std::size_t series;
    double x;
    int row;
  };
  std::vector<LegendEntry> legend;
  {
    double x = 0.0;
    int row = 0;
    for (std::size_t k = 0; k < series_.size(); ++k) {
      if (series_[k].name.empty()) continue;
      const double w = 30.0 + 6.0 * static_cast<double>(series_[k].name.size());
      if (x > 0.0 && x + w > pw) x = 0.0, ++row;
      legend.push_back({k, x, row});
      x += w;
    }
  }
  const int legend_rows = legend.empty() ? 0 : legend.back().row + 1;
  const double mb = 44 + 14.0 * legend_rows;
  const double ph = std::max(10.0, height - mt - mb);
  const double x0 = left + ml, y0 = top + mt;

  Range rx, ry;
  for (const PlotSeries& s : series_) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      rx.Add(s.x[i]);
      ry.Add(s.y[i]);
    }
  }
  rx.Finish();
  ry.Finish();
  if (equal_aspect_) {
    // Same metres per pixel on both axes: widen the range that is too narrow.
    const double sx = (rx.hi - rx.lo) / pw, sy = (ry.hi - ry.lo) / ph;
    if (sx > sy) {
      const double c = 0.5 * (ry.lo + ry.hi), half = 0.5 * sx * ph;
      ry.lo = c - half, ry.hi = c + half;
    } else {
      const double c = 0.5 * (rx.lo + rx.hi), half = 0.5 * sy * pw;
      rx.lo = c - half, rx.hi = c + half;
    }
  }
  auto px = [&](double v) { return x0 + (v - rx.lo) / (rx.hi - rx.lo) * pw; };
  auto py = [&](double v) { return y0 + ph - (v - ry.lo) / (ry.hi - ry.lo) * ph; };

  std::ostringstream os;
  os << "<g class=\"panel\">\n";
  os << "<rect x=\"" << Num(x0) << "\" y=\"" << Num(y0) << "\" width=\"" << Num(pw)
     << "\" height=\"" << Num(ph) << "\" fill=\"white\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  // Ticks, grid lines and labels.
  const auto xt = NiceTicks(rx.lo, rx.hi, 5), yt = NiceTicks(ry.lo, ry.hi, 5);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    const double x = px(t);
    os << "<line x1=\"" << Num(x) << "\" y1=\"" << Num(y0) << "\" x2=\"" << Num(x) << "\" y2=\""
       << Num(y0 + ph) << "\" stroke=\"#ddd\" stroke-width=\"0.5\"/>\n";
    os << "<line x1=\"" << Num(x) << "\" y1=\"" << Num(y0 + ph) << "\" x2=\"" << Num(x)
       << "\" y2=\"" << Num(y0 + ph + 4) << "\" stroke=\"#333\"/>\n";
    os << "<text x=\"" << Num(x) << "\" y=\"" << Num(y0 + ph + 16)
       << "\" text-anchor=\"middle\" font-size=\"10\">" << TickLabel(t, xstep) << "</text>\n";
  }
  for (double t : yt) {
    const double y = py(t);
    os << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x0 + pw)
       << "\" y2=\"" << Num(y) << "\" stroke=\"#ddd\" stroke-width=\"0.5\"/>\n";
    os << "<line x1=\"" << Num(x0 - 4) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x0)
       << "\" y2=\"" << Num(y) << "\" stroke=\"#333\"/>\n";
    os << "<text x=\"" << Num(x0 - 6) << "\" y=\"" << Num(y + 3.5)
       << "\" text-anchor=\"end\" font-size=\"10\">" << TickLabel(t, ystep) << "</text>\n";
  }
  os << "<text x=\"" << Num(x0 + pw / 2) << "\" y=\"" << Num(top + 18)
     << "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" << XmlEscape(title_)
     << "</text>\n";
  os << "<text x=\"" << Num(x0 + pw / 2) << "\" y=\"" << Num(y0 + ph + 34)
     << "\" text-anchor=\"middle\" font-size=\"11\">" << XmlEscape(x_label_) << "</text>\n";
  const double ly = y0 + ph / 2, lx = left + 14;
  os << "<text x=\"" << Num(lx) << "\" y=\"" << Num(ly) << "\" text-anchor=\"middle\" "
     << "font-size=\"11\" transform=\"rotate(-90 " << Num(lx) << ' ' << Num(ly) << ")\">"
     << XmlEscape(y_label_) << "</text>\n";

  // Series, clipped to the plot area by construction of the ranges.
  std::vector<std::string> colors;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const PlotSeries& s = series_[k];
    colors.push_back(s.color.empty() ? kPalette[k % (sizeof kPalette / sizeof kPalette[0])]
                                     : s.color);
    const std::string& color = colors.back();
    std::ostringstream pts;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      pts << Num(px(s.x[i])) << ',' << Num(py(s.y[i])) << ' ';
    }
    if (s.line)
      os << "<polyline class=\"series\" fill=\"none\" stroke=\"" << color
         << "\" stroke-width=\"1.6\"" << (s.dashed ? " stroke-dasharray=\"5,3\"" : "")
         << " points=\"" << pts.str() << "\"/>\n";
    if (s.markers || !s.line) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        os << "<circle class=\"series\" cx=\"" << Num(px(s.x[i])) << "\" cy=\""
           << Num(py(s.y[i])) << "\" r=\"" << (s.line ? "1.8" : "4") << "\" fill=\"" << color
           << "\"/>\n";
      }
    }
  }
  for (const LegendEntry& e : legend) {
    const PlotSeries& s = series_[e.series];
    const std::string& color = colors[e.series];
    const double y = y0 + ph + 50 + 14 * e.row, x = x0 + e.x;
    if (s.line)
      os << "<line x1=\"" << Num(x) << "\" y1=\"" << Num(y - 3) << "\" x2=\"" << Num(x + 18)
         << "\" y2=\"" << Num(y - 3) << "\" stroke=\"" << color << "\" stroke-width=\"2\""
         << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << "/>\n";
    else
      os << "<circle cx=\"" << Num(x + 9) << "\" cy=\"" << Num(y - 3) << "\" r=\"4\" fill=\""
         << color << "\"/>\n";
    os << "<text x=\"" << Num(x + 22) << "\" y=\"" << Num(y) << "\" font-size=\"10\">"
       << XmlEscape(s.name) << "</text>\n";
  }
  os << "</g>\n";
  return os.str();
}

BarChart::BarChart(std::string title, std::string y_label)
    : title_(std::move(title)), y_label_(std::move(y_label)) {}

void BarChart::AddBar(std::string label, double value, std::string color) {
  bars_.push_back({std::move(label), value, std::move(color)});
}

std::string BarChart::Render(double left, double top, double width, double height) const {
  const double ml = 62, mr = 14, mt = 28, mb = 58;
  const double pw = std::max(10.0, width - ml - mr), ph = std::max(10.0, height - mt - mb);
  const double x0 = left + ml, y0 = top + mt;
  double vmax = 0.0;
  for (const Bar& b : bars_)
    if (std::isfinite(b.value)) vmax = std::max(vmax, b.value);
  if (!(vmax > 0.0)) vmax = 1.0;
  const auto yt = NiceTicks(0.0, vmax * 1.12, 5);
  const double ytop = yt.empty() ? vmax * 1.12 : std::max(vmax * 1.12, yt.back());
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : ytop;
  auto py = [&](double v) { return y0 + ph - v / ytop * ph; };

  std::ostringstream os;
  os << "<g class=\"panel bar-chart\">\n";
  os << "<rect x=\"" << Num(x0) << "\" y=\"" << Num(y0) << "\" width=\"" << Num(pw)
     << "\" height=\"" << Num(ph) << "\" fill=\"white\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  for (double t : yt) {
    const double y = py(t);
    os << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x0 + pw)
       << "\" y2=\"" << Num(y) << "\" stroke=\"#ddd\" stroke-width=\"0.5\"/>\n";
    os << "<text x=\"" << Num(x0 - 6) << "\" y=\"" << Num(y + 3.5)
       << "\" text-anchor=\"end\" font-size=\"10\">" << TickLabel(t, ystep) << "</text>\n";
  }
  os << "<text x=\"" << Num(x0 + pw / 2) << "\" y=\"" << Num(top + 18)
     << "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" << XmlEscape(title_)
     << "</text>\n";
  const double ly = y0 + ph / 2, lx = left + 14;
  os << "<text x=\"" << Num(lx) << "\" y=\"" << Num(ly) << "\" text-anchor=\"middle\" "
     << "font-size=\"11\" transform=\"rotate(-90 " << Num(lx) << ' ' << Num(ly) << ")\">"
     << XmlEscape(y_label_) << "</text>\n";
  const double slot = bars_.empty() ? pw : pw / bars_.size();
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    const Bar& b = bars_[i];
    const double cx = x0 + slot * (i + 0.5), bw = 0.6 * slot;
    char value[32];
    if (std::isfinite(b.value)) {
      std::snprintf(value, sizeof value, "%.3g", b.value);
      const double yv = py(b.value);
      os << "<rect class=\"bar\" x=\"" << Num(cx - bw / 2) << "\" y=\"" << Num(yv)
         << "\" width=\"" << Num(bw)
         << "\" height=\"" << Num(y0 + ph - yv) << "\" fill=\""
         << (b.color.empty() ? kPalette[0] : b.color) << "\"/>\n";
      os << "<text x=\"" << Num(cx) << "\" y=\"" << Num(yv - 4)
         << "\" text-anchor=\"middle\" font-size=\"10\">" << value << "</text>\n";
    } else {
      os << "<text x=\"" << Num(cx) << "\" y=\"" << Num(y0 + ph - 4)
         << "\" text-anchor=\"middle\" font-size=\"10\">n/a</text>\n";
    }
    // Category labels slanted, so that long term names fit under narrow bars.
    const double tx = cx, ty = y0 + ph + 14;
    os << "<text x=\"" << Num(tx) << "\" y=\"" << Num(ty) << "\" text-anchor=\"end\" "
       << "font-size=\"10\" transform=\"rotate(-25 " << Num(tx) << ' ' << Num(ty) << ")\">"
       << XmlEscape(b.label) << "</text>\n";
  }
  os << "</g>\n";
  return os.str();
}

std::string SvgFigure::Render() const {
  const int cols = std::max(1, columns_);
  const int rows = static_cast<int>((panels_.size() + cols - 1) / cols);
  const double title_h = title_.empty() ? 0.0 : 28.0;
  const double w = cols * panel_width_, h = title_h + std::max(1, rows) * panel_height_;
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(w) << "\" height=\"" << Num(h)
     << "\" viewBox=\"0 0 " << Num(w) << ' ' << Num(h)
     << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title_.empty())
    os << "<text x=\"" << Num(w / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">"
       << XmlEscape(title_) << "</text>\n";
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const double left = (i % cols) * panel_width_;
    const double top = title_h + (i / cols) * panel_height_;
    os << std::visit(
        [&](const auto& panel) { return panel.Render(left, top, panel_width_, panel_height_); },
        panels_[i]);
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace invoc::report
