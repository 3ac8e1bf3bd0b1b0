#include "report/html_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "report/result_files.h"
#include "report/svg_plot.h"

namespace invoc::report {
namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                               "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string Esc(const std::string& s) { return XmlEscape(s); }

/// Numbers for the animation's JSON: 5 significant digits are 0.01 mm on a metre-sized arm.
std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", std::isfinite(v) ? v : 0.0);
  return buf;
}

// The page's scripts. window.onerror first, so that an error of the others is recorded too.
constexpr const char* kErrorHook = R"JS(
window.invocErrors = [];
window.onerror = function (msg, src, line) { window.invocErrors.push(msg + ' (line ' + line + ')'); };
)JS";

// Stick figure: frames [k][point][2] per view, drawn as a polyline with joints as circles.
constexpr const char* kAnimationScript = R"JS(
document.querySelectorAll('div.animation').forEach(function (div) {
  var data = JSON.parse(div.querySelector('script').textContent);
  var svg = div.querySelector('svg'), slider = div.querySelector('input');
  var button = div.querySelector('button'), label = div.querySelector('span');
  var ns = 'http://www.w3.org/2000/svg', k = 0, playing = true, last = null;
  var views = data.views.map(function (v, i) {
    var g = document.createElementNS(ns, 'g');
    var line = document.createElementNS(ns, 'polyline');
    line.setAttribute('class', 'series');
    line.setAttribute('fill', 'none'); line.setAttribute('stroke', '#1f77b4');
    line.setAttribute('stroke-width', '4'); line.setAttribute('stroke-linejoin', 'round');
    g.appendChild(line);
    svg.appendChild(g);
    return {line: line, x0: i * data.size, view: v};
  });
  function px(view, p) {
    var v = view.view, s = (data.size - 40) / v.span;
    return [view.x0 + 20 + (p[0] - v.lo[0]) * s, data.size - 20 - (p[1] - v.lo[1]) * s];
  }
  function draw() {
    views.forEach(function (view, i) {
      var pts = data.frames[i][k].map(function (p) { return px(view, p).join(','); });
      view.line.setAttribute('points', pts.join(' '));
    });
    slider.value = k;
    label.textContent = 't = ' + data.t[k].toFixed(3) + ' s';
  }
  function tick(now) {
    if (playing && (last === null || now - last > 1000 * data.dt)) {
      k = (k + 1) % data.t.length; last = now; draw();
    }
    window.requestAnimationFrame(tick);
  }
  slider.max = data.t.length - 1;
  slider.oninput = function () { k = +slider.value; playing = false; button.textContent = 'play'; draw(); };
  button.onclick = function () { playing = !playing; button.textContent = playing ? 'pause' : 'play'; };
  draw();
  window.requestAnimationFrame(tick);
});
)JS";

// Self-check of every figure: panels drawn, labelled and with data.
constexpr const char* kSelfCheckScript = R"JS(
(function () {
  var problems = [];
  document.querySelectorAll('figure').forEach(function (fig, i) {
    var name = 'figure ' + (i + 1) + ' (' + (fig.querySelector('figcaption') || {}).textContent + ')';
    var svg = fig.querySelector('svg');
    if (!svg) { problems.push(name + ': no svg'); return; }
    var box = svg.getBoundingClientRect();
    if (!(box.width > 0 && box.height > 0)) problems.push(name + ': empty bounding box');
    var panels = svg.querySelectorAll('g.panel');
    // A figure drawn without svg_plot's panels (the ternary weights plot): labels and a shape.
    if (panels.length === 0 && !fig.classList.contains('animation-figure')) {
      if (svg.querySelectorAll('text').length < 3) problems.push(name + ': no labels');
      if (svg.querySelectorAll('polyline, polygon, circle, path').length === 0)
        problems.push(name + ': nothing drawn');
    }
    panels.forEach(function (g, j) {
      var b = g.getBBox();
      if (!(b.width > 0 && b.height > 0)) problems.push(name + ' panel ' + (j + 1) + ': empty');
      if (g.querySelectorAll('text').length < 3)
        problems.push(name + ' panel ' + (j + 1) + ': no axis labels');
      var data = 0;
      g.querySelectorAll('.series, rect.bar').forEach(function (s) {
        var p = s.getAttribute('points');
        if (s.tagName !== 'polyline' || (p && p.trim().split(' ').length >= 2)) data++;
      });
      if (data === 0) problems.push(name + ' panel ' + (j + 1) + ': no data');
    });
    if (fig.classList.contains('animation-figure')) {
      var line = svg.querySelector('polyline.series');
      if (!line || !line.getAttribute('points')) problems.push(name + ': the arm was not drawn');
    }
  });
  window.invocErrors.forEach(function (e) { problems.push('script error: ' + e); });
  var out = document.getElementById('invoc-selfcheck');
  out.textContent = problems.length ? problems.join('\n') : 'ok';
  out.setAttribute('data-figures', document.querySelectorAll('figure').length);
})();
)JS";

constexpr const char* kStyle = R"CSS(
body { font-family: Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1300px; color: #222; }
h1 { margin-bottom: 0.1em; } .sub { color: #666; margin-top: 0; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.6em 0; } caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
td, th { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; font-variant-numeric: tabular-nums; }
th { background: #f3f3f3; }
figure { margin: 1em 0; overflow-x: auto; } figcaption { color: #555; font-size: 0.9em; }
.status-solved, .status-ok { color: #2a7d2a; font-weight: bold; } .status-other { color: #b22; font-weight: bold; }
#invoc-selfcheck { display: none; }
)CSS";

std::string JsonCell(const nlohmann::json& v) {
  if (v.is_number_float()) return Cell(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "–";
  return v.dump();
}

}  // namespace

std::string Cell(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string ProblemTitle(const std::string& description, const std::string& file) {
  if (!description.empty()) return description;
  return std::filesystem::path(file).stem().string();
}

JointLimits ModelJointLimits(const models::ArmModel& model) {
  JointLimits l;
  l.lower = model.LowerLimits();
  l.upper = model.UpperLimits();
  for (int j : model.ActiveJoints()) {
    l.velocity.push_back(model.joints[j].velocity_limit);
    l.torque.push_back(model.joints[j].torque_limit);
  }
  return l;
}

std::string JointFiguresSvg(const formulation::Motion& motion,
                            const std::vector<std::string>& joints, const JointLimits& limits,
                            const std::string& title) {
  SvgFigure fig(2, 520, 340);
  fig.set_title(title);
  // One panel of a [k][joint] quantity; `lo`/`hi` the limits to draw (dashed, the joint's colour).
  auto panel = [&](const std::string& heading, const std::string& unit,
                   const std::vector<std::vector<double>>& values,
                   const std::vector<std::string>& names, const std::vector<double>& lo,
                   const std::vector<double>& hi) {
    if (values.size() != motion.t.size() || values.empty()) return;
    LinePlot plot(heading, "t (s)", unit);
    // The limits are drawn only where they are within 3× the data's range of it, so that a far
    // limit does not squash the curves into a line; the table says all of them.
    double dlo = values[0][0], dhi = values[0][0];
    for (const auto& row : values)
      for (double v : row) dlo = std::min(dlo, v), dhi = std::max(dhi, v);
    const double span = std::max(dhi - dlo, 1e-9);
    for (std::size_t j = 0; j < names.size(); ++j) {
      PlotSeries s;
      s.name = names[j];
      s.color = kColors[j % 8];
      s.x = motion.t;
      for (const auto& row : values) s.y.push_back(j < row.size() ? row[j] : NAN);
      plot.AddSeries(std::move(s));
      for (const auto* bound : {&lo, &hi}) {
        if (j >= bound->size() || !std::isfinite((*bound)[j])) continue;
        const double b = (*bound)[j];
        if (b < dlo - 3 * span || b > dhi + 3 * span) continue;
        PlotSeries l;
        l.color = kColors[j % 8];
        l.dashed = true;
        l.x = {motion.t.front(), motion.t.back()};
        l.y = {b, b};
        plot.AddSeries(std::move(l));
      }
    }
    fig.Add(std::move(plot));
  };
  std::vector<double> neg_v, neg_tau;
  for (double v : limits.velocity) neg_v.push_back(-v);
  for (double v : limits.torque) neg_tau.push_back(-v);
  panel("joint angles (limits dashed)", "q (rad)", motion.q, joints, limits.lower, limits.upper);
  panel("joint velocities (limits dashed)", "q̇ (rad/s)", motion.qd, joints, neg_v,
        limits.velocity);
  panel("joint torques ID(q, q̇, q̈)", "τ (N m)", motion.tau, joints, neg_tau, limits.torque);
  panel("muscle pairs' net forces", "F (N)", motion.forces, motion.muscle_names, {}, {});
  return fig.Render();
}

std::string ConvergenceSvg(const std::vector<solvers::IterationInfo>& history,
                           const std::string& title) {
  if (history.empty()) return "";
  SvgFigure fig(2, 420, 320);
  fig.set_title(title);
  LinePlot objective("objective", "iteration", "f");
  LinePlot residuals("infeasibilities and barrier parameter", "iteration", "log10");
  PlotSeries f, pr, du, mu, restoration;
  f.name = "objective";
  pr.name = "primal infeasibility";
  du.name = "dual infeasibility";
  mu.name = "barrier parameter mu";
  mu.dashed = true;
  restoration.name = "restoration phase";
  restoration.line = false;
  // log10 of 0 (an exactly feasible iterate) has no point: non-finite points are skipped.
  auto lg = [](double v) { return v > 0 ? std::log10(v) : NAN; };
  for (const solvers::IterationInfo& it : history) {
    const double k = it.iteration;
    f.x.push_back(k), f.y.push_back(it.objective);
    pr.x.push_back(k), pr.y.push_back(lg(it.inf_pr));
    du.x.push_back(k), du.y.push_back(lg(it.inf_du));
    mu.x.push_back(k), mu.y.push_back(lg(it.mu));
    if (it.restoration) restoration.x.push_back(k), restoration.y.push_back(lg(it.inf_pr));
  }
  objective.AddSeries(std::move(f));
  residuals.AddSeries(std::move(pr));
  residuals.AddSeries(std::move(du));
  residuals.AddSeries(std::move(mu));
  if (!restoration.x.empty()) residuals.AddSeries(std::move(restoration));
  fig.Add(std::move(objective));
  fig.Add(std::move(residuals));
  return fig.Render();
}

std::string WeightsSvg(const std::vector<std::string>& terms, const std::vector<double>& weights,
                       const std::string& title) {
  BarChart chart("weights", "w (sum 1)");
  for (std::size_t i = 0; i < terms.size() && i < weights.size(); ++i)
    chart.AddBar(terms[i], weights[i], kColors[i % 8]);
  const double width = std::max(360.0, 90.0 * terms.size() + 120.0);
  SvgFigure fig(1, width, 320);
  if (7.5 * title.size() < width) fig.set_title(title);  // a longer one would be cut off
  fig.Add(std::move(chart));
  return fig.Render();
}

HtmlReport::HtmlReport(std::string title, std::string command, std::string subtitle)
    : title_(std::move(title)), command_(std::move(command)), subtitle_(std::move(subtitle)) {}

void HtmlReport::Section(const std::string& heading) {
  body_ += "<h2>" + Esc(heading) + "</h2>\n";
}

void HtmlReport::Paragraph(const std::string& text) { body_ += "<p>" + Esc(text) + "</p>\n"; }

void HtmlReport::Summary(const nlohmann::json& r) {
  std::vector<std::pair<std::string, std::string>> rows;
  std::string status;
  if (r.contains("status") && r["status"].is_string()) status = r["status"].get<std::string>();
  for (const char* key : {"message", "objective", "iterations", "constraint_violation", "point",
                          "rmsd_mm", "model", "scheme", "intervals", "duration"})
    if (r.contains(key) && !(r[key].is_string() && r[key].get<std::string>().empty()))
      rows.push_back({key, JsonCell(r[key])});
  if (r.contains("timing") && r["timing"].is_object())
    for (const auto& [key, value] : r["timing"].items())
      rows.push_back({"time: " + key, JsonCell(value) + (value.is_number() ? " s" : "")});
  body_ += "<p>status: <span class=\"" +
           std::string(status == "solved" || status == "ok" ? "status-solved" : "status-other") +
           "\">" + Esc(status.empty() ? "–" : status) + "</span></p>\n";
  KeyValues("summary", rows);
}

void HtmlReport::KeyValues(const std::string& caption,
                           const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& [k, v] : rows) cells.push_back({k, v});
  Table(caption, {}, cells);
}

void HtmlReport::Table(const std::string& caption, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string t = "<table>\n";
  if (!caption.empty()) t += "<caption>" + Esc(caption) + "</caption>\n";
  if (!header.empty()) {
    t += "<tr>";
    for (const auto& h : header) t += "<th>" + Esc(h) + "</th>";
    t += "</tr>\n";
  }
  for (const auto& row : rows) {
    t += "<tr>";
    for (const auto& c : row) t += "<td>" + Esc(c) + "</td>";
    t += "</tr>\n";
  }
  body_ += t + "</table>\n";
}

void HtmlReport::Figure(const std::string& caption, const std::string& svg) {
  std::string s = svg;
  if (s.compare(0, 5, "<?xml") == 0) s.erase(0, s.find('\n') + 1);
  body_ += "<figure>\n" + s + "<figcaption>" + Esc(caption) + "</figcaption>\n</figure>\n";
}

void HtmlReport::Animation(const std::string& caption, const formulation::Motion& motion) {
  std::vector<std::vector<std::array<double, 3>>> chain;  // [point][k]
  for (const char* name : {"shoulder", "elbow", "wrist", "hand"}) {
    const auto it = motion.points.find(name);
    if (it == motion.points.end() || it->second.size() != motion.t.size()) continue;
    std::vector<std::array<double, 3>> p;
    for (const auto& r : it->second) p.push_back({r[0], r[1], r[2]});
    chain.push_back(std::move(p));
  }
  if (chain.size() < 2 || motion.t.size() < 2) return;
  auto planes = PathPlanes(chain);
  if (planes.size() > 2) planes.resize(2);  // x–y and x–z of a spatial arm
  const double size = 360;
  std::ostringstream js;
  js << "{\"size\":" << size << ",\"dt\":" << Short((motion.t.back() - motion.t.front()) /
                                                    (motion.t.size() - 1))
     << ",\"t\":[";
  for (std::size_t k = 0; k < motion.t.size(); ++k) js << (k ? "," : "") << Short(motion.t[k]);
  js << "],\"views\":[";
  for (std::size_t v = 0; v < planes.size(); ++v) {
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const auto& p : chain)
      for (const auto& x : p)
        for (int c = 0; c < 2; ++c)
          lo[c] = std::min(lo[c], x[planes[v][c]]), hi[c] = std::max(hi[c], x[planes[v][c]]);
    const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-6});
    js << (v ? "," : "") << "{\"lo\":[" << Short(lo[0]) << "," << Short(lo[1])
       << "],\"span\":" << Short(span) << "}";
  }
  js << "],\"frames\":[";
  for (std::size_t v = 0; v < planes.size(); ++v) {
    js << (v ? "," : "") << "[";
    for (std::size_t k = 0; k < motion.t.size(); ++k) {
      js << (k ? "," : "") << "[";
      for (std::size_t i = 0; i < chain.size(); ++i)
        js << (i ? "," : "") << "[" << Short(chain[i][k][planes[v][0]]) << ","
           << Short(chain[i][k][planes[v][1]]) << "]";
      js << "]";
    }
    js << "]";
  }
  js << "]}";
  static const char* const kAxis[] = {"x", "y", "z"};
  std::string views;
  for (std::size_t v = 0; v < planes.size(); ++v)
    views += std::string(v ? ", " : "") + kAxis[planes[v][0]] + "–" + kAxis[planes[v][1]];
  const double width = size * planes.size();
  ++animations_;
  body_ += "<figure class=\"animation-figure\"><div class=\"animation\">\n"
           "<script type=\"application/json\">" + js.str() + "</script>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Cell(width) + "\" height=\"" +
           Cell(size) + "\" style=\"background:#fafafa;border:1px solid #ddd\"></svg><br>\n"
           "<button type=\"button\">pause</button> <input type=\"range\" min=\"0\" value=\"0\" "
           "style=\"width:300px\"> <span></span>\n</div><figcaption>" +
           Esc(caption + " (" + views + ", equal scales)") + "</figcaption></figure>\n";
}

std::string HtmlReport::Render() const {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<title>" + Esc(title_) + " — invoc " + Esc(command_) + "</title>\n";
  page += "<style>" + std::string(kStyle) + "</style>\n";
  page += "<script>" + std::string(kErrorHook) + "</script>\n</head>\n<body>\n";
  page += "<h1>" + Esc(title_) + "</h1>\n<p class=\"sub\">invoc " + Esc(command_) +
          (subtitle_.empty() ? "" : " · " + Esc(subtitle_)) + "</p>\n";
  page += body_;
  page += "<pre id=\"invoc-selfcheck\">not run</pre>\n";
  if (animations_ > 0) page += "<script>" + std::string(kAnimationScript) + "</script>\n";
  page += "<script>" + std::string(kSelfCheckScript) + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace invoc::report
