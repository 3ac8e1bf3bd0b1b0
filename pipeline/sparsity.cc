#include "pipeline/sparsity.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <stdexcept>

#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "pipeline/method_registry.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

void SparsityObserver::OnSparsityCase(const SparsityCaseResult&) {}
void SparsityObserver::OnSolverSetting(const SparsityCase&, const SolverSettingResult&) {}

GrowthFit FitGrowth(const std::vector<double>& n, const std::vector<double>& y) {
  if (n.size() != y.size()) throw std::invalid_argument("growth fit: n and y differ in length");
  // log y = a + p log n: the normal equations of the straight line through (log n, log y).
  std::vector<double> u, v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!(n[i] > 0) || !(y[i] > 0))
      throw std::invalid_argument("growth fit: a non-positive N or figure");
    u.push_back(std::log(n[i]));
    v.push_back(std::log(y[i]));
  }
  const double k = static_cast<double>(u.size());
  double mu = 0, mv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) mu += u[i] / k, mv += v[i] / k;
  double suu = 0, suv = 0, svv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    suu += (u[i] - mu) * (u[i] - mu);
    suv += (u[i] - mu) * (v[i] - mv);
    svv += (v[i] - mv) * (v[i] - mv);
  }
  if (!(suu > 1e-12)) throw std::invalid_argument("growth fit: fewer than two distinct N");
  GrowthFit g;
  g.n = n;
  g.y = y;
  g.exponent = suv / suu;
  g.coefficient = std::exp(mv - g.exponent * mu);
  // R² = 1 − SS_res / SS_tot; a constant figure is fitted exactly (R² = 1).
  const double ss_res = svv - g.exponent * suv;
  g.r2 = svv > 0 ? std::max(0.0, 1.0 - ss_res / svv) : 1.0;
  return g;
}

std::vector<std::map<std::string, std::string>> SolverSettings(
    const std::map<std::string, std::string>& file_ipopt) {
  const auto& defaults = solvers::IpoptSolver::Defaults();
  auto file_value = [&](const std::string& name) {
    const auto f = file_ipopt.find(name);
    return f != file_ipopt.end() ? f->second : defaults.at(name);
  };
  std::vector<std::map<std::string, std::string>> out = {{}};
  for (const char* order : {"0", "2", "3", "4", "5", "6", "7"})
    if (file_value("mumps_pivot_order") != order) out.push_back({{"mumps_pivot_order", order}});
  for (const char* scaling : {"0", "1", "3", "4", "7", "8", "77"})
    if (file_value("mumps_scaling") != scaling) out.push_back({{"mumps_scaling", scaling}});
  for (const std::string& solver : solvers::IpoptLinearSolvers())
    if ((solver == "ma27" || solver == "ma57") && file_value("linear_solver") != solver)
      out.push_back({{"linear_solver", solver}});
  return out;
}

SparsityInput LoadSparsityInput(const std::string& file) {
  SparsityInput s;
  dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
  s.identify_file = spec.source.has_value();
  if (s.identify_file) {
    s.input = LoadIdentifyInput(file);
    return s;
  }
  IdentifyInput& input = s.input;
  input.spec = spec;
  input.model = dsl::LoadProblemModel(spec);
  dsl::CheckAgainstModel(spec, input.model);
  input.identify = spec.identify ? *spec.identify : dsl::IdentifySpec{};
  input.problem.llp = dsl::MakeReachingSpec(spec, input.model);
  input.problem.distance = formulation::ParseDistance(input.identify.distance);
  input.problem.fit_degree = input.identify.path_fit_degree;
  return s;
}

namespace {

/// The identify problem of one case: the input's, or for a solve file the KKT problem of
/// identifying its own reference motion. Throws dsl::InputError at the file's root.
std::unique_ptr<formulation::IdentifyProblem> CaseProblem(const SparsityInput& s,
                                                          const SparsityCase& c) {
  const IdentifyInput& input = s.input;
  formulation::IdentifySpec ispec = input.problem;
  ispec.llp.intervals = c.intervals;
  ispec.llp.scheme = c.scheme;
  try {
    if (!s.identify_file) {
      formulation::ReachingProblem reference(ispec.llp);
      core::BlockNlp& nlp = reference.transcription().nlp();
      std::vector<double> x0(nlp.num_variables());
      nlp.InitialGuess(x0.data());
      const formulation::Motion m = reference.Extract(x0.data());
      ispec.data = {};
      ispec.data.t = m.t;
      for (const auto& v : m.points.at("hand")) ispec.data.hand.push_back({v[0], v[1], v[2]});
      ispec.use_elbow = false;
    }
    return std::make_unique<formulation::IdentifyProblem>(ispec);
  } catch (const std::invalid_argument& e) {
    throw input.spec.ErrorAt(input.spec.root_where, e.what());
  }
}

std::string SettingLabel(const std::map<std::string, std::string>& o) {
  if (o.empty()) return "file's setting";
  std::string label;
  for (const auto& [k, v] : o) label += (label.empty() ? "" : ", ") + k + " " + v;
  return label;
}

const char* OrderingName(int order) {
  static const char* const kNames[] = {"AMD", "user", "AMF", "SCOTCH", "PORD", "METIS", "QAMD",
                                       "automatic"};
  return order >= 0 && order <= 7 ? kNames[order] : "?";
}

/// One setting's solve of case `c`: the identification (identify files) or the forward problem.
SolverSettingResult SolveSetting(const SparsityInput& s, const SparsityCase& c,
                                 const std::map<std::string, std::string>& setting) {
  SolverSettingResult r;
  r.ipopt = setting;
  r.label = SettingLabel(setting);
  solvers::IpoptSolverOptions options = dsl::MakeSolverOptions(s.input.spec);
  options.progress = nullptr;
  options.print_level = 0;
  for (const auto& [k, v] : setting) options.ipopt[k] = v;
  IdentifyInput in = s.input;
  in.problem.llp.intervals = c.intervals;
  in.problem.llp.scheme = c.scheme;
  solvers::IpoptStatisticsRecorder recorder;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  if (s.identify_file) {
    const std::unique_ptr<formulation::IdentifyProblem> problem = MakeIdentifyProblem(in);
    const std::string method = in.identify.method;
    std::unique_ptr<MethodSession> session = MakeMethodSession(
        method, *problem, options, MethodOptionsFromSpec(method, in.identify));
    Observer silent;
    MethodResult m = session->Solve(in.initial_weights, silent);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = m.report.status;
    r.weights = m.weights;
    r.x = m.x;
  } else {
    formulation::ReachingProblem problem(in.problem.llp);
    const solvers::SolveReport report =
        solvers::IpoptSolver(options).Solve(problem.transcription().nlp());
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = report.status;
    r.x = report.x;
  }
  r.cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
  r.ipopt_stats = recorder.Total();
  r.iterations = r.ipopt_stats.iterations;
  r.solves = static_cast<int>(recorder.solves().size());
  const auto order = setting.find("mumps_pivot_order");
  const int used = r.ipopt_stats.pivot_order_used;
  if (order != setting.end() && used >= 0 && order->second != "7" &&
      std::to_string(used) != order->second) {
    r.available = false;
    r.note = std::string("MUMPS used ") + OrderingName(used) + " (" + std::to_string(used) +
             "): " + OrderingName(std::stoi(order->second)) + " is not built into this MUMPS";
  } else if (used >= 0) {
    r.note = std::string("MUMPS ordering ") + OrderingName(used);
  }
  return r;
}

/// What the spy plot draws of a report's patterns; the full patterns are then released (the
/// counts, regions and orderings computed from them stay).
SpyPatterns Condense(solvers::SparsityReport* r) {
  SpyPatterns spy;
  spy.jacobian = core::CondensePattern(r->jacobian, false);
  spy.hessian = core::CondensePattern(r->hessian, true);
  spy.augmented = core::CondensePattern(r->kkt.pattern, true);
  r->jacobian = core::Sparsity();
  r->hessian = core::Sparsity();
  r->kkt.pattern = core::Sparsity();
  return spy;
}

/// Max |a − b| (∞ when the lengths differ).
double MaxChange(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

/// Measures every setting of case `r` (repeats: the fastest kept) and recommends one.
void MeasureSettings(const SparsityInput& s, const SparsityOptions& options,
                     SparsityCaseResult& r, SparsityObserver& observer) {
  const std::vector<std::map<std::string, std::string>> settings =
      options.settings.empty() ? SolverSettings(s.input.spec.solver.ipopt) : options.settings;
  r.solved_problem = s.identify_file ? "identify (method " + s.input.identify.method + ")"
                                     : "forward";
  for (const auto& setting : settings) {
    SolverSettingResult best;
    for (int k = 0; k < std::max(1, options.repeats); ++k) {
      SolverSettingResult one = SolveSetting(s, r.c, setting);
      if (k == 0 || one.cpu_s < best.cpu_s) best = std::move(one);
    }
    const SolverSettingResult* base = r.settings.empty() ? &best : &r.settings.front();
    best.max_weight_change = MaxChange(best.weights, base->weights);
    best.max_x_change = MaxChange(best.x, base->x);
    double x_scale = 1.0;
    for (double v : base->x) x_scale = std::max(x_scale, std::fabs(v));
    best.same_solution = s.identify_file ? best.max_weight_change <= 1e-6
                                         : best.max_x_change <= 1e-6 * x_scale;
    best.eligible = best.available && best.same_solution && best.status == base->status &&
                    solvers::Converged(best.status);
    observer.OnSolverSetting(r.c, best);
    r.settings.push_back(std::move(best));
  }
  // The file's setting unless an eligible one is more than 5 % faster.
  r.recommended = 0;
  for (std::size_t i = 1; i < r.settings.size(); ++i)
    if (r.settings[i].eligible && r.settings[i].cpu_s < 0.95 * r.settings[0].cpu_s &&
        r.settings[i].cpu_s < r.settings[r.recommended].cpu_s)
      r.recommended = static_cast<int>(i);
}

/// The recommendation over all cases and the growth fits (see the file comment).
void Summarise(SparsityResult& result) {
  if (!result.cases.empty() && !result.cases.front().settings.empty()) {
    const std::size_t k = result.cases.front().settings.size();
    double best_ratio = 1.0;
    std::size_t best = 0;
    for (std::size_t i = 1; i < k; ++i) {
      double log_sum = 0.0;
      bool ok = true;
      for (const SparsityCaseResult& c : result.cases) {
        if (c.settings.size() != k || !c.settings[i].eligible) {
          ok = false;
          break;
        }
        log_sum += std::log(c.settings[i].cpu_s / c.settings[0].cpu_s);
      }
      const double ratio = std::exp(log_sum / static_cast<double>(result.cases.size()));
      if (ok && ratio < 0.95 && ratio < best_ratio) best_ratio = ratio, best = i;
    }
    result.recommended = result.cases.front().settings[best].ipopt;
    result.recommended_label = result.cases.front().settings[best].label;
    result.recommended_ratio = best_ratio;
  }
  // Growth: per scheme, over the distinct N.
  std::vector<core::Scheme> schemes;
  for (const SparsityCaseResult& c : result.cases)
    if (std::find(schemes.begin(), schemes.end(), c.c.scheme) == schemes.end())
      schemes.push_back(c.c.scheme);
  for (core::Scheme scheme : schemes) {
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> series;
    for (const SparsityCaseResult& c : result.cases) {
      if (c.c.scheme != scheme) continue;
      auto add = [&](const std::string& figure, double y) {
        if (y > 0) series[figure].first.push_back(c.c.intervals), series[figure].second.push_back(y);
      };
      if (!c.settings.empty()) {
        add("solve_cpu_s", c.settings[0].cpu_s);
        add("factor_entries", static_cast<double>(c.settings[0].ipopt_stats.factor_doubles));
        add("factor_bytes", c.settings[0].ipopt_stats.factor_bytes());
      }
      for (const auto& o : c.kkt.kkt.orderings)
        if (o.ordering == "amd" && o.available) add("kkt_amd_nnz_l", static_cast<double>(o.nnz_l));
    }
    for (const auto& [figure, ny] : series) {
      std::vector<double> distinct = ny.first;
      std::sort(distinct.begin(), distinct.end());
      if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 2) continue;
      GrowthFit g = FitGrowth(ny.first, ny.second);
      g.figure = figure;
      g.scheme = core::SchemeName(scheme);
      result.growth.push_back(std::move(g));
    }
  }
}

}  // namespace

SparsityResult Sparsity(const SparsityInput& s, const SparsityOptions& options,
                        SparsityObserver& observer) {
  SparsityResult result;
  result.model = s.input.model.name;
  result.identify_file = s.identify_file;
  result.distance = s.input.problem.distance;
  result.file_ipopt = s.input.spec.solver.ipopt;
  std::vector<SparsityCase> cases = options.cases;
  if (cases.empty()) cases.push_back({s.input.problem.llp.intervals, s.input.problem.llp.scheme});
  solvers::SparsityOptions sopts;
  sopts.orderings = options.orderings;
  for (const SparsityCase& c : cases) {
    const std::unique_ptr<formulation::IdentifyProblem> problem = CaseProblem(s, c);
    core::BlockNlp& llp = problem->reaching().transcription().nlp();
    std::vector<double> x0(llp.num_variables(), 0.0);
    llp.InitialGuess(x0.data());
    const auto kkt = problem->BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
    SparsityCaseResult r;
    r.c = c;
    r.forward = solvers::AnalyzeSparsity(llp, "forward", nullptr, sopts);
    r.kkt = solvers::AnalyzeSparsity(*kkt, "kkt", &problem->layout(), sopts);
    r.forward_spy = Condense(&r.forward);
    r.kkt_spy = Condense(&r.kkt);
    if (options.solves) MeasureSettings(s, options, r, observer);
    for (SolverSettingResult& setting : r.settings) std::vector<double>().swap(setting.x);
    observer.OnSparsityCase(r);
    result.cases.push_back(std::move(r));
  }
  Summarise(result);
  for (const char* hsl : {"ma27", "ma57"}) {
    const std::vector<std::string> available = solvers::IpoptLinearSolvers();
    if (std::find(available.begin(), available.end(), hsl) == available.end())
      result.unavailable.push_back(std::string(hsl) +
                                   ": not measured — Ipopt's loader finds no libhsl.so");
  }
  result.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - options.started).count();
  return result;
}

SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options) {
  SparsityObserver silent;
  return Sparsity(input, options, silent);
}

}  // namespace invoc::pipeline
