#include "report/spy_plot.h"

#include <algorithm>
#include <cstdio>

#include "report/svg_plot.h"

namespace invoc::report {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// One panel at (left, top), the matrix drawn in a box of at most size × size pixels with the
/// matrix's aspect ratio.
std::string RenderPanel(const SpyPanel& p, double left, double top, double size) {
  const core::PatternCells& c = p.cells;
  const int rows = std::max(1, c.rows), cols = std::max(1, c.cols);
  const double scale = size / std::max(rows, cols);
  const double w = cols * scale, h = rows * scale;
  const double x0 = left + 70, y0 = top + 40;
  // Cells: each covers `span` rows and as many columns.
  const int span = c.span;
  std::string s = "<g>\n";
  s += "<text x=\"" + Num(x0 + w / 2) + "\" y=\"" + Num(top + 18) +
       "\" text-anchor=\"middle\" font-size=\"13\" font-family=\"sans-serif\">" +
       XmlEscape(p.title) + "</text>\n";
  char sub[128];
  std::snprintf(sub, sizeof sub, "%d × %d, %zu non-zeros%s", c.rows, c.cols, c.nnz,
                c.mirrored ? " (lower triangle, drawn mirrored)" : "");
  s += "<text x=\"" + Num(x0 + w / 2) + "\" y=\"" + Num(y0 + h + 18) +
       "\" text-anchor=\"middle\" font-size=\"11\" font-family=\"sans-serif\" fill=\"#444\">" +
       XmlEscape(sub) + "</text>\n";
  s += "<rect x=\"" + Num(x0) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(w) + "\" height=\"" +
       Num(h) + "\" fill=\"white\" stroke=\"#888\" stroke-width=\"0.8\"/>\n";
  const double cell = span * scale;
  const double full = static_cast<double>(span) * span;
  for (const core::PatternCells::Cell& e : c.cells) {
    const double frac = std::min(1.0, e.count / full);
    const double opacity = span == 1 ? 1.0 : 0.3 + 0.7 * frac;
    s += "<rect x=\"" + Num(x0 + e.col * cell) + "\" y=\"" + Num(y0 + e.row * cell) +
         "\" width=\"" + Num(std::max(cell, 0.6)) + "\" height=\"" + Num(std::max(cell, 0.6)) +
         "\" fill=\"#1f4e9c\" fill-opacity=\"" + Num(opacity) + "\"/>\n";
  }
  auto lines = [&](const std::vector<SpyGroup>& groups, bool horizontal) {
    for (const SpyGroup& g : groups) {
      if (g.begin > 0) {
        const double at = g.begin * scale;
        if (horizontal)
          s += "<line x1=\"" + Num(x0) + "\" y1=\"" + Num(y0 + at) + "\" x2=\"" + Num(x0 + w) +
               "\" y2=\"" + Num(y0 + at) + "\" stroke=\"#d62728\" stroke-width=\"0.7\"/>\n";
        else
          s += "<line x1=\"" + Num(x0 + at) + "\" y1=\"" + Num(y0) + "\" x2=\"" + Num(x0 + at) +
               "\" y2=\"" + Num(y0 + h) + "\" stroke=\"#d62728\" stroke-width=\"0.7\"/>\n";
      }
      const double mid = 0.5 * (g.begin + g.end) * scale;
      if (horizontal)
        s += "<text x=\"" + Num(x0 - 4) + "\" y=\"" + Num(y0 + mid + 4) +
             "\" text-anchor=\"end\" font-size=\"10\" font-family=\"sans-serif\" fill=\"#d62728\">" +
             XmlEscape(g.name) + "</text>\n";
      else
        s += "<text x=\"" + Num(x0 + mid) + "\" y=\"" + Num(y0 - 4) +
             "\" text-anchor=\"middle\" font-size=\"10\" font-family=\"sans-serif\" "
             "fill=\"#d62728\">" +
             XmlEscape(g.name) + "</text>\n";
    }
  };
  lines(p.row_groups, true);
  lines(p.col_groups, false);
  s += "</g>\n";
  return s;
}

}  // namespace

std::string SpyFigureSvg(const std::vector<SpyPanel>& panels, const std::string& title) {
  const double size = 360, panel_w = size + 100, panel_h = size + 80;
  const double width = std::max<double>(1, panels.size()) * panel_w + 20;
  const double height = panel_h + 40;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Num(width) + "\" height=\"" +
       Num(height) + "\" viewBox=\"0 0 " + Num(width) + " " + Num(height) + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + Num(width / 2) +
       "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-family=\"sans-serif\">" +
       XmlEscape(title) + "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
    s += RenderPanel(panels[i], 10 + i * panel_w, 30, size);
  s += "</svg>\n";
  return s;
}

}  // namespace invoc::report
