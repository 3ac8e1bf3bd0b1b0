#include "core/transcription.h"

#include <stdexcept>

namespace invoc::core {
namespace {

ExprVector Concat(std::initializer_list<const ExprVector*> parts) {
  ExprVector out;
  for (const ExprVector* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

std::string Name(const std::vector<std::string>& names, int i, const char* fallback) {
  return i < static_cast<int>(names.size()) ? names[i] : fallback + std::to_string(i);
}

}  // namespace

const char* SchemeName(Scheme s) {
  switch (s) {
    case Scheme::kTrapezoidal: return "trapezoidal";
    case Scheme::kEuler: return "euler";
    case Scheme::kHermiteSimpson: return "hermite-simpson";
  }
  return "?";
}

std::vector<std::string> SchemeNames() { return {"trapezoidal", "euler", "hermite-simpson"}; }

Scheme ParseScheme(const std::string& name) {
  if (name == "trapezoidal") return Scheme::kTrapezoidal;
  if (name == "euler") return Scheme::kEuler;
  if (name == "hermite-simpson") return Scheme::kHermiteSimpson;
  throw std::invalid_argument("unknown scheme '" + name +
                              "'; allowed: trapezoidal, euler, hermite-simpson");
}

int SchemeOrder(Scheme s) {
  switch (s) {
    case Scheme::kTrapezoidal: return 2;
    case Scheme::kEuler: return 1;
    case Scheme::kHermiteSimpson: return 4;
  }
  return 0;
}

Transcription::Transcription(const OcpSpec& spec)
    : scheme_(spec.scheme),
      n_(spec.intervals),
      ns_(static_cast<int>(spec.state.size())),
      nu_(static_cast<int>(spec.control.size())),
      nz_(ns_ + nu_),
      nt_(static_cast<int>(spec.terms.size())),
      nc_(static_cast<int>(spec.path.size())),
      ni_(static_cast<int>(spec.path_inequality.size())),
      free_(spec.free_duration) {
  if (n_ < 1) throw std::invalid_argument("transcription: intervals must be at least 1");
  if (!(spec.duration > 0.0))
    throw std::invalid_argument("transcription: duration must be positive");
  if (static_cast<int>(spec.dynamics.size()) != ns_)
    throw std::invalid_argument("transcription: dynamics must have one entry per state");
  if (!spec.term_names.empty() && static_cast<int>(spec.term_names.size()) != nt_)
    throw std::invalid_argument("transcription: term_names and terms differ in length");
  if (spec.parameters.size() != spec.parameter_values.size())
    throw std::invalid_argument("transcription: parameters and their values differ in length");
  if ((!spec.lower.empty() && static_cast<int>(spec.lower.size()) != nz_) ||
      (!spec.upper.empty() && static_cast<int>(spec.upper.size()) != nz_))
    throw std::invalid_argument("transcription: node bounds must have one entry per component");
  if (static_cast<int>(spec.path_inequality_lower.size()) != ni_ ||
      static_cast<int>(spec.path_inequality_upper.size()) != ni_)
    throw std::invalid_argument("transcription: path inequalities need one lower and one upper "
                                "bound each");
  for (int c = 0; c < ni_; ++c) {
    const bool lower = spec.path_inequality_lower[c] > -kInf;
    const bool upper = spec.path_inequality_upper[c] < kInf;
    if (lower == upper)
      throw std::invalid_argument("transcription: path inequality " + std::to_string(c) +
                                  " must have exactly one finite bound");
  }
  const int nq = static_cast<int>(spec.node_constraint.size());
  if (static_cast<int>(spec.node_constraint_lower.size()) != nq ||
      static_cast<int>(spec.node_constraint_upper.size()) != nq ||
      static_cast<int>(spec.node_constraint_nodes.size()) != nq)
    throw std::invalid_argument("transcription: node constraints need bounds and nodes each");
  for (int c = 0; c < nq; ++c) {
    const double lo = spec.node_constraint_lower[c], up = spec.node_constraint_upper[c];
    if (!(lo == up) && (lo > -kInf) == (up < kInf))
      throw std::invalid_argument("transcription: node constraint " + std::to_string(c) +
                                  " must be an equality or have exactly one finite bound");
    const std::vector<int>& nodes = spec.node_constraint_nodes[c];
    if (nodes.empty())
      throw std::invalid_argument("transcription: node constraint " + std::to_string(c) +
                                  " has no nodes");
    for (std::size_t j = 0; j < nodes.size(); ++j)
      if (nodes[j] < 0 || nodes[j] > spec.intervals || (j > 0 && nodes[j] <= nodes[j - 1]))
        throw std::invalid_argument("transcription: node constraint " + std::to_string(c) +
                                    ": nodes must be ascending in 0..N");
  }
  if (free_ && !(spec.duration_min > 0.0 && spec.duration_min <= spec.duration &&
                 spec.duration <= spec.duration_max))
    throw std::invalid_argument("transcription: a free duration needs 0 < min <= initial <= max");
  h_ = spec.duration / n_;
  quad_h_ = free_ ? 1.0 / n_ : h_;
  scales_ = spec.term_scales.empty() ? std::vector<double>(nt_, 1.0) : spec.term_scales;
  const std::vector<double> weights = spec.weights.empty() ? std::vector<double>(nt_, 1.0) : spec.weights;
  if (static_cast<int>(scales_.size()) != nt_ || static_cast<int>(weights.size()) != nt_)
    throw std::invalid_argument("transcription: term_scales/weights must match the terms");
  term_nodes_ = spec.term_nodes.empty() ? std::vector<int>(nt_, -1) : spec.term_nodes;
  if (static_cast<int>(term_nodes_.size()) != nt_)
    throw std::invalid_argument("transcription: term_nodes must match the terms");
  for (int node : term_nodes_)
    if (node < -1 || node > n_)
      throw std::invalid_argument("transcription: a term's node must be in 0..N (or -1)");

  const ExprVector z = Concat({&spec.state, &spec.control});
  const ExprVector& par = spec.parameters;
  const bool hs = scheme_ == Scheme::kHermiteSimpson;
  const int nb0 = static_cast<int>(spec.start.size()) + (scheme_ == Scheme::kEuler ? nu_ : 0);
  const int nbT = static_cast<int>(spec.goal.size());
  const int num_vars = (n_ + 1) * nz_ + (hs ? n_ * nu_ : 0) + (free_ ? 1 : 0);
  duration_index_ = num_vars - 1;
  // The final time: a variable (free) that scales the integrands and the step, or absent.
  const Expr T = free_ && spec.final_time.is_symbol() ? spec.final_time : Expr::Symbol("T_final");
  auto scaled = [&](const ExprVector& v) {
    if (!free_) return v;
    ExprVector out;
    for (const Expr& e : v) out.push_back(T * e);
    return out;
  };
  // The terms' node outputs: integrands times T with a free duration, point terms as they are.
  auto scaled_terms = [&](const ExprVector& v) {
    ExprVector out = v;
    for (int i = 0; free_ && i < nt_; ++i)
      if (term_nodes_[i] < 0) out[i] = T * v[i];
    return out;
  };
  // The time at a node: t = τ T with τ a parameter of each instance (see the header).
  const bool timed = spec.time.is_symbol();
  const Expr tau = Expr::Symbol("tau_node");
  const Expr t_of_tau = free_ ? tau * T : tau * spec.duration;
  auto timed_at = [&](const ExprVector& v, const Expr& t) {
    return timed ? Substitute(v, {spec.time}, {t}) : v;
  };
  // τ comes first: the problem's parameters end every kind's parameter vector (callers such as
  // ReachingProblem::SetEndPostures rely on it).
  ExprVector node_par;
  if (timed) node_par.push_back(tau);
  node_par.insert(node_par.end(), par.begin(), par.end());
  const int defect_rows = n_ * ns_, path_rows = (n_ + 1) * nc_;
  inequality_row0_ = defect_rows + path_rows + nb0 + nbT;
  int num_cons = inequality_row0_ + (n_ + 1) * ni_;
  for (int c = 0; c < nq; ++c) {
    node_constraint_row0_.push_back(num_cons);
    num_cons += static_cast<int>(spec.node_constraint_nodes[c].size());
  }
  nlp_ = std::make_shared<BlockNlp>(num_vars, num_cons);
  nlp_->SetNumWeights(nt_);
  nlp_->SetWeights(weights);

  // Quadrature weights of the node integrands (free duration: on the normalised grid).
  const double hq = quad_h_;
  beta_.assign(n_ + 1, hq);
  switch (scheme_) {
    case Scheme::kTrapezoidal: beta_.front() = beta_.back() = hq / 2; break;
    case Scheme::kEuler: beta_.front() = 0.0; break;
    case Scheme::kHermiteSimpson:
      beta_.assign(n_ + 1, hq / 3);
      beta_.front() = beta_.back() = hq / 6;
      break;
  }

  // Node kind: [terms…, r, path…] of (z[, T]; p); with a free duration the integrands times T.
  {
    ExprVector out = scaled_terms(spec.terms);
    out.push_back(free_ ? T * spec.regularization : spec.regularization);
    out.insert(out.end(), spec.path.begin(), spec.path.end());
    out.insert(out.end(), spec.path_inequality.begin(), spec.path_inequality.end());
    out = timed_at(out, t_of_tau);
    ExprVector y = z;
    if (free_) y.push_back(T);
    node_kind_ = nlp_->AddKind(std::make_shared<BlockKind>("node", y, node_par, out));
    for (int k = 0; k <= n_; ++k) {
      BlockInstance in;
      for (int i = 0; i < nz_; ++i) in.vars.push_back(NodeIndex(k, i));
      if (free_) in.vars.push_back(duration_index_);
      if (timed) in.params.push_back(static_cast<double>(k) / n_);
      in.params.insert(in.params.end(), spec.parameter_values.begin(),
                       spec.parameter_values.end());
      for (int i = 0; i < nt_; ++i) {
        in.rows.push_back(BlockInstance::kObjective);
        const int node = term_nodes_[i];
        in.coefs.push_back(node < 0 ? beta_[k] * scales_[i] : node == k ? scales_[i] : 0.0);
        in.weight_index.push_back(i);
      }
      in.rows.push_back(BlockInstance::kObjective);
      in.coefs.push_back(beta_[k]);
      in.weight_index.push_back(BlockInstance::kUnweighted);
      for (int c = 0; c < nc_; ++c) {
        in.rows.push_back(defect_rows + k * nc_ + c);
        in.coefs.push_back(1.0);
        in.weight_index.push_back(BlockInstance::kUnweighted);
      }
      for (int c = 0; c < ni_; ++c) {
        in.rows.push_back(PathInequalityRow(k, c));
        in.coefs.push_back(1.0);
        in.weight_index.push_back(BlockInstance::kUnweighted);
      }
      nlp_->AddInstance(node_kind_, std::move(in));
    }
  }

  // Interval kind: defects (and Simpson midpoint integrands) of (z_k, z_{k+1}[, u_c]; h, p),
  // or with a free duration of (z_k, z_{k+1}[, u_c], T; p) with h = T/N.
  {
    const ExprVector z0 = Expr::Symbols("z0", nz_), z1 = Expr::Symbols("z1", nz_);
    const ExprVector uc = hs ? Expr::Symbols("uc", nu_) : ExprVector{};
    const Expr h = free_ ? T / static_cast<double>(n_) : Expr::Symbol("h");
    const ExprVector f0 = Substitute(spec.dynamics, z, z0);
    const ExprVector f1 = Substitute(spec.dynamics, z, z1);
    ExprVector out;
    ExprVector mid_terms;
    Expr mid_reg(0.0);
    if (hs) {
      ExprVector zc;
      for (int i = 0; i < ns_; ++i)
        zc.push_back(0.5 * (z0[i] + z1[i]) + h / 8.0 * (f0[i] - f1[i]));
      zc.insert(zc.end(), uc.begin(), uc.end());
      const ExprVector fc = Substitute(spec.dynamics, z, zc);
      for (int i = 0; i < ns_; ++i)
        out.push_back(z1[i] - z0[i] - h / 6.0 * (f0[i] + 4.0 * fc[i] + f1[i]));
      // A point term has no midpoint value (its coefficient there is 0): output 0, so that it
      // costs nothing and cannot make a NaN between nodes.
      ExprVector integrated = spec.terms;
      for (int i = 0; i < nt_; ++i)
        if (term_nodes_[i] >= 0) integrated[i] = Expr(0.0);
      mid_terms = timed_at(scaled(Substitute(integrated, z, zc)), t_of_tau);
      mid_reg = timed_at({Substitute(spec.regularization, z, zc)}, t_of_tau)[0];
      if (free_) mid_reg = T * mid_reg;
    } else {
      for (int i = 0; i < ns_; ++i) {
        out.push_back(scheme_ == Scheme::kTrapezoidal ? z1[i] - z0[i] - h / 2.0 * (f0[i] + f1[i])
                                                      : z1[i] - z0[i] - h * f1[i]);
      }
    }
    out.insert(out.end(), mid_terms.begin(), mid_terms.end());
    if (hs) out.push_back(mid_reg);
    ExprVector y = Concat({&z0, &z1, &uc});
    ExprVector p;
    if (free_) {
      y.push_back(T);
    } else {
      p.push_back(h);
    }
    if (timed && hs) p.push_back(tau);
    p.insert(p.end(), par.begin(), par.end());
    interval_kind_ = nlp_->AddKind(std::make_shared<BlockKind>("interval", y, p, out));
    for (int k = 0; k < n_; ++k) {
      BlockInstance in;
      for (int i = 0; i < nz_; ++i) in.vars.push_back(NodeIndex(k, i));
      for (int i = 0; i < nz_; ++i) in.vars.push_back(NodeIndex(k + 1, i));
      for (int j = 0; hs && j < nu_; ++j) in.vars.push_back(MidpointIndex(k, j));
      if (free_) {
        in.vars.push_back(duration_index_);
      } else {
        in.params.push_back(h_);
      }
      if (timed && hs) in.params.push_back((k + 0.5) / n_);
      in.params.insert(in.params.end(), spec.parameter_values.begin(),
                       spec.parameter_values.end());
      for (int i = 0; i < ns_; ++i) {
        in.rows.push_back(k * ns_ + i);
        in.coefs.push_back(1.0);
        in.weight_index.push_back(BlockInstance::kUnweighted);
      }
      if (hs) {
        for (int i = 0; i < nt_; ++i) {
          in.rows.push_back(BlockInstance::kObjective);
          in.coefs.push_back(term_nodes_[i] < 0 ? 4.0 * hq / 6.0 * scales_[i] : 0.0);
          in.weight_index.push_back(i);
        }
        in.rows.push_back(BlockInstance::kObjective);
        in.coefs.push_back(4.0 * hq / 6.0);
        in.weight_index.push_back(BlockInstance::kUnweighted);
      }
      nlp_->AddInstance(interval_kind_, std::move(in));
    }
  }

  // Boundary kinds.
  int row = defect_rows + path_rows;
  auto add_boundary = [&](const char* name, ExprVector out, int k) {
    if (out.empty()) return -1;
    const int kind = nlp_->AddKind(std::make_shared<BlockKind>(name, z, par, out));
    BlockInstance in;
    for (int i = 0; i < nz_; ++i) in.vars.push_back(NodeIndex(k, i));
    in.params = spec.parameter_values;
    for (std::size_t o = 0; o < out.size(); ++o) {
      in.rows.push_back(row++);
      in.coefs.push_back(1.0);
    }
    nlp_->AddInstance(kind, std::move(in));
    return kind;
  };
  ExprVector start = spec.start;
  if (scheme_ == Scheme::kEuler)
    start.insert(start.end(), spec.control.begin(), spec.control.end());
  start_kind_ = add_boundary("start", start, 0);
  goal_kind_ = add_boundary("goal", spec.goal, n_);

  // Node constraints: one kind each, instances at its nodes only.
  for (int c = 0; c < nq; ++c) {
    ExprVector y = z;
    if (free_) y.push_back(T);
    const int kind = nlp_->AddKind(std::make_shared<BlockKind>(
        "node constraint " + Name(spec.node_constraint_names, c, "c"), y, node_par,
        timed_at({spec.node_constraint[c]}, t_of_tau)));
    const std::vector<int>& nodes = spec.node_constraint_nodes[c];
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      BlockInstance in;
      for (int i = 0; i < nz_; ++i) in.vars.push_back(NodeIndex(nodes[j], i));
      if (free_) in.vars.push_back(duration_index_);
      if (timed) in.params.push_back(static_cast<double>(nodes[j]) / n_);
      in.params.insert(in.params.end(), spec.parameter_values.begin(),
                       spec.parameter_values.end());
      in.rows.push_back(NodeConstraintRow(c, static_cast<int>(j)));
      in.coefs.push_back(1.0);
      in.weight_index.push_back(BlockInstance::kUnweighted);
      nlp_->AddInstance(kind, std::move(in));
    }
  }

  // Bounds and names.
  for (int k = 0; k <= n_; ++k) {
    for (int i = 0; i < nz_; ++i) {
      const int g = NodeIndex(k, i);
      if (!spec.lower.empty()) nlp_->x_lower()[g] = spec.lower[i];
      if (!spec.upper.empty()) nlp_->x_upper()[g] = spec.upper[i];
    }
  }
  for (int k = 0; hs && k < n_; ++k) {
    for (int j = 0; j < nu_; ++j) {
      const int g = MidpointIndex(k, j);
      if (!spec.lower.empty()) nlp_->x_lower()[g] = spec.lower[ns_ + j];
      if (!spec.upper.empty()) nlp_->x_upper()[g] = spec.upper[ns_ + j];
    }
  }
  if (free_) {
    nlp_->x_lower()[duration_index_] = spec.duration_min;
    nlp_->x_upper()[duration_index_] = spec.duration_max;
    nlp_->x0()[duration_index_] = spec.duration;
  }
  auto& vn = nlp_->variable_names();
  vn.resize(num_vars);
  if (free_) vn[duration_index_] = "T (final time)";
  for (int k = 0; k <= n_; ++k) {
    for (int i = 0; i < ns_; ++i)
      vn[NodeIndex(k, i)] = Name(spec.state_names, i, "s") + "[k=" + std::to_string(k) + "]";
    for (int j = 0; j < nu_; ++j)
      vn[NodeIndex(k, ns_ + j)] =
          Name(spec.control_names, j, "u") + "[k=" + std::to_string(k) + "]";
  }
  for (int k = 0; hs && k < n_; ++k)
    for (int j = 0; j < nu_; ++j)
      vn[MidpointIndex(k, j)] =
          Name(spec.control_names, j, "u") + "[mid k=" + std::to_string(k) + "]";
  auto& cn = nlp_->constraint_names();
  cn.resize(num_cons);
  for (int k = 0; k < n_; ++k)
    for (int i = 0; i < ns_; ++i)
      cn[k * ns_ + i] = "defect " + Name(spec.state_names, i, "s") + "[k=" + std::to_string(k) +
                        "]";
  for (int k = 0; k <= n_; ++k)
    for (int c = 0; c < nc_; ++c)
      cn[defect_rows + k * nc_ + c] = "path[" + std::to_string(c) + "][k=" + std::to_string(k) +
                                      "]";
  for (int r = defect_rows + path_rows; r < defect_rows + path_rows + nb0; ++r)
    cn[r] = "start[" + std::to_string(r - defect_rows - path_rows) + "]";
  for (int r = defect_rows + path_rows + nb0; r < inequality_row0_; ++r)
    cn[r] = "goal[" + std::to_string(r - defect_rows - path_rows - nb0) + "]";
  for (int k = 0; k <= n_; ++k)
    for (int c = 0; c < ni_; ++c) {
      const int r = PathInequalityRow(k, c);
      cn[r] = Name(spec.path_inequality_names, c, "limit") + "[k=" + std::to_string(k) + "]";
      nlp_->g_lower()[r] = spec.path_inequality_lower[c];
      nlp_->g_upper()[r] = spec.path_inequality_upper[c];
    }
  for (int c = 0; c < nq; ++c) {
    const std::vector<int>& nodes = spec.node_constraint_nodes[c];
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      const int r = NodeConstraintRow(c, static_cast<int>(j));
      cn[r] = Name(spec.node_constraint_names, c, "node constraint ") + "[k=" +
              std::to_string(nodes[j]) + "]";
      nlp_->g_lower()[r] = spec.node_constraint_lower[c];
      nlp_->g_upper()[r] = spec.node_constraint_upper[c];
    }
  }

  nlp_->Finalize();
}

void Transcription::SetWeights(const std::vector<double>& w) {
  if (static_cast<int>(w.size()) != nt_)
    throw std::invalid_argument("SetWeights: expected " + std::to_string(nt_) + " weights");
  nlp_->SetWeights(w);
}

void Transcription::SetInitialGuess(const std::vector<std::vector<double>>& nodes) {
  if (static_cast<int>(nodes.size()) != n_ + 1)
    throw std::invalid_argument("SetInitialGuess: expected N+1 node vectors");
  auto& x0 = nlp_->x0();
  for (int k = 0; k <= n_; ++k) {
    if (static_cast<int>(nodes[k].size()) != nz_)
      throw std::invalid_argument("SetInitialGuess: node vector of wrong size");
    for (int i = 0; i < nz_; ++i) x0[NodeIndex(k, i)] = nodes[k][i];
  }
  if (scheme_ == Scheme::kHermiteSimpson)
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < nu_; ++j)
        x0[MidpointIndex(k, j)] = 0.5 * (nodes[k][ns_ + j] + nodes[k + 1][ns_ + j]);
}

std::vector<std::vector<double>> Transcription::Nodes(const double* x) const {
  std::vector<std::vector<double>> out(n_ + 1, std::vector<double>(nz_));
  for (int k = 0; k <= n_; ++k)
    for (int i = 0; i < nz_; ++i) out[k][i] = x[NodeIndex(k, i)];
  return out;
}

std::vector<double> Transcription::Times() const {
  std::vector<double> t(n_ + 1);
  for (int k = 0; k <= n_; ++k) t[k] = k * h_;
  return t;
}

std::vector<double> Transcription::Times(const double* x) const {
  const double T = Duration(x);
  std::vector<double> t(n_ + 1);
  for (int k = 0; k <= n_; ++k) t[k] = T * k / n_;
  return t;
}

std::vector<double> Transcription::TermIntegrals(const double* x) const {
  const auto outputs = nlp_->BlockOutputs(x);
  const int no = nlp_->kind(node_kind_).num_outputs();
  std::vector<double> integral(nt_, 0.0);
  for (int k = 0; k <= n_; ++k)
    for (int i = 0; i < nt_; ++i) {
      const int node = term_nodes_[i];
      if (node < 0 || node == k)
        integral[i] += (node < 0 ? beta_[k] : 1.0) * scales_[i] * outputs[node_kind_][k * no + i];
    }
  if (scheme_ == Scheme::kHermiteSimpson) {
    const int ni = nlp_->kind(interval_kind_).num_outputs();
    for (int k = 0; k < n_; ++k)
      for (int i = 0; i < nt_; ++i)
        if (term_nodes_[i] < 0)
          integral[i] +=
              4.0 * quad_h_ / 6.0 * scales_[i] * outputs[interval_kind_][k * ni + ns_ + i];
  }
  return integral;
}

double Transcription::RegularizationIntegral(const double* x) const {
  const auto outputs = nlp_->BlockOutputs(x);
  const int no = nlp_->kind(node_kind_).num_outputs();
  double r = 0.0;
  for (int k = 0; k <= n_; ++k) r += beta_[k] * outputs[node_kind_][k * no + nt_];
  if (scheme_ == Scheme::kHermiteSimpson) {
    const int ni = nlp_->kind(interval_kind_).num_outputs();
    for (int k = 0; k < n_; ++k)
      r += 4.0 * quad_h_ / 6.0 * outputs[interval_kind_][k * ni + ns_ + nt_];
  }
  return r;
}

}  // namespace invoc::core
