// A small line-plot builder that writes plain SVG (no dependency): axes with "nice" 1-2-5 ticks,
// axis labels, a title, several named series and a legend. Panels are laid out in a grid by
// SvgFigure. Used by `invoc solve` (hand path projections, speed profile) and meant for the
// identify, cluster and transfer commands' plots as well.
//
//   LinePlot path("hand path, x-y", "x (m)", "y (m)");
//   path.set_equal_aspect(true);
//   path.AddSeries("computed", xs, ys);
//   SvgFigure fig(2);                 // two panels per row
//   fig.Add(path);
//   std::string svg = fig.Render();
#ifndef INVOC_REPORT_SVG_PLOT_H_
#define INVOC_REPORT_SVG_PLOT_H_

#include <string>
#include <variant>
#include <vector>

namespace invoc::report {

/// One data series of a plot.
struct PlotSeries {
  std::string name;   ///< legend entry ("" for none)
  std::vector<double> x, y;
  std::string color;  ///< CSS colour; "" picks the next colour of the palette
  bool dashed = false;
  bool markers = false;  ///< a small circle at each point
  bool line = true;      ///< false: markers only (start and goal points), larger circles
};

/// A single panel: title, axis labels, series. Non-finite points are skipped. The legend sits in
/// rows below the x-axis label, outside the plot area, so that it never covers data.
class LinePlot {
 public:
  LinePlot(std::string title, std::string x_label, std::string y_label);

  /// Same scale on both axes (for paths in space); the data ranges are widened to fit the panel.
  void set_equal_aspect(bool on) { equal_aspect_ = on; }
  void AddSeries(PlotSeries series);
  void AddSeries(const std::string& name, std::vector<double> x, std::vector<double> y);

  const std::string& title() const { return title_; }
  const std::vector<PlotSeries>& series() const { return series_; }

  /// The panel as an SVG group of size width × height at (left, top) in the figure.
  std::string Render(double left, double top, double width, double height) const;

 private:
  std::string title_, x_label_, y_label_;
  std::vector<PlotSeries> series_;
  bool equal_aspect_ = false;
};

/// A bar chart panel: one bar per category from 0 to its value, the value printed above the
/// bar (so that a bar too small to see still reads), the category below it. For `invoc
/// identify`'s single-term RMSD figure (Fig. 7 of the paper).
class BarChart {
 public:
  BarChart(std::string title, std::string y_label);

  /// `color` "" picks the palette's first colour; non-finite values draw no bar ("n/a").
  void AddBar(std::string label, double value, std::string color = "");

  const std::string& title() const { return title_; }
  int num_bars() const { return static_cast<int>(bars_.size()); }

  /// The panel as an SVG group of size width × height at (left, top) in the figure.
  std::string Render(double left, double top, double width, double height) const;

 private:
  struct Bar {
    std::string label;
    double value;
    std::string color;
  };
  std::string title_, y_label_;
  std::vector<Bar> bars_;
};

/// Panels in a grid, `columns` per row, each panel_width × panel_height pixels.
class SvgFigure {
 public:
  explicit SvgFigure(int columns = 2, double panel_width = 420, double panel_height = 320)
      : columns_(columns), panel_width_(panel_width), panel_height_(panel_height) {}

  void set_title(std::string title) { title_ = std::move(title); }
  void Add(LinePlot plot) { panels_.emplace_back(std::move(plot)); }
  void Add(BarChart chart) { panels_.emplace_back(std::move(chart)); }

  /// A complete SVG document.
  std::string Render() const;

 private:
  int columns_;
  double panel_width_, panel_height_;
  std::string title_;
  std::vector<std::variant<LinePlot, BarChart>> panels_;
};

/// Tick positions covering [lo, hi] with a step of 1, 2 or 5 × 10ᵏ, about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

/// Escapes &, <, >, " for SVG text.
std::string XmlEscape(const std::string& s);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SVG_PLOT_H_
