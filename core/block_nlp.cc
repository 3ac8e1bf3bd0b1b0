#include "core/block_nlp.h"

#include <algorithm>
#include <stdexcept>

namespace invoc::core {

BlockKind::BlockKind(std::string name, ExprVector y, ExprVector p, ExprVector outputs)
    : name_(std::move(name)), y_(std::move(y)), p_(std::move(p)), outputs_(std::move(outputs)) {
  SparseExprMatrix jac = SparseJacobian(outputs_, y_);
  jacobian_pattern_ = jac.pattern;
  const ExprVector mu = Expr::Symbols(name_ + "_mu", num_outputs());
  Expr weighted(0.0);
  for (int o = 0; o < num_outputs(); ++o) weighted += mu[o] * outputs_[o];
  SparseExprMatrix hess = SparseHessianLower(weighted, y_);
  hessian_pattern_ = hess.pattern;
  values_fn_ = Function(name_, {y_, p_}, {outputs_});
  jacobian_fn_ = Function(name_ + "_jac", {y_, p_}, {jac.values});
  hessian_fn_ = Function(name_ + "_hess", {y_, p_, mu}, {hess.values});
}

BlockNlp::BlockNlp(int num_variables, int num_constraints)
    : n_(num_variables),
      m_(num_constraints),
      x_lower_(num_variables, -kInf),
      x_upper_(num_variables, kInf),
      g_lower_(num_constraints, 0.0),
      g_upper_(num_constraints, 0.0),
      x0_(num_variables, 0.0) {}

void BlockNlp::SetWeights(std::vector<double> w) {
  if (w.size() != weights_.size())
    throw std::invalid_argument("BlockNlp::SetWeights: expected " +
                                std::to_string(weights_.size()) + " weights, got " +
                                std::to_string(w.size()));
  weights_ = std::move(w);
}

int BlockNlp::AddKind(std::shared_ptr<const BlockKind> kind) {
  if (finalized_) throw std::logic_error("BlockNlp::AddKind after Finalize");
  KindData kd;
  kd.kind = std::move(kind);
  kinds_.push_back(std::move(kd));
  return static_cast<int>(kinds_.size()) - 1;
}

int BlockNlp::AddInstance(int kind, BlockInstance instance) {
  if (finalized_) throw std::logic_error("BlockNlp::AddInstance after Finalize");
  const BlockKind& k = *kinds_.at(kind).kind;
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("BlockNlp: instance of block '" + k.name() + "': " + what);
  };
  if (static_cast<int>(instance.vars.size()) != k.num_vars()) fail("wrong number of variables");
  if (static_cast<int>(instance.params.size()) != k.num_params())
    fail("wrong number of parameters");
  if (static_cast<int>(instance.rows.size()) != k.num_outputs() ||
      static_cast<int>(instance.coefs.size()) != k.num_outputs())
    fail("rows/coefs do not match the outputs");
  if (!instance.weight_index.empty()) {
    if (static_cast<int>(instance.weight_index.size()) != k.num_outputs())
      fail("weight_index does not match the outputs");
    for (int o = 0; o < k.num_outputs(); ++o) {
      const int wi = instance.weight_index[o];
      if (wi >= num_weights()) fail("weight index " + std::to_string(wi) + " out of range");
      if (wi >= 0 && instance.rows[o] >= 0) fail("a constraint output cannot be weighted");
    }
  }
  for (int v : instance.vars)
    if (v < 0 || v >= n_) fail("variable index " + std::to_string(v) + " out of range");
  for (int r : instance.rows)
    if (r < BlockInstance::kObjective || r >= m_)
      fail("constraint row " + std::to_string(r) + " out of range");
  kinds_[kind].instances.push_back(std::move(instance));
  return static_cast<int>(kinds_[kind].instances.size()) - 1;
}

namespace {

// One local non-zero of one instance, placed at global (row, col); `slot` is where its global
// index goes (an entry of the concatenated per-kind target maps).
struct Placed {
  int row, col;
  std::size_t slot;
};

// Sorts the placed entries row-major, writes each one's index in the resulting pattern to
// targets[slot], and returns the pattern: one sort for the pattern and all the scatter maps,
// instead of a binary search per instance and entry.
Sparsity PatternAndTargets(int rows, int cols, std::vector<Placed> placed,
                           std::vector<long>* targets) {
  std::sort(placed.begin(), placed.end(), [](const Placed& x, const Placed& y) {
    return x.row != y.row ? x.row < y.row : x.col < y.col;
  });
  std::vector<Sparsity::Entry> entries;
  for (const Placed& e : placed) {
    if (entries.empty() || entries.back().row != e.row || entries.back().col != e.col)
      entries.push_back({e.row, e.col});
    (*targets)[e.slot] = static_cast<long>(entries.size()) - 1;
  }
  return Sparsity(rows, cols, std::move(entries));
}

}  // namespace

void BlockNlp::Finalize() {
  std::size_t jac_slots = 0, hess_slots = 0;
  for (const KindData& kd : kinds_) {
    jac_slots += kd.instances.size() * kd.kind->jacobian_pattern().nnz();
    hess_slots += kd.instances.size() * kd.kind->hessian_pattern().nnz();
  }
  std::vector<Placed> jac, hess;
  jac.reserve(jac_slots);
  hess.reserve(hess_slots);
  std::vector<long> jac_target(jac_slots, -1), hess_target(hess_slots, -1);
  std::size_t js = 0, hs = 0;
  for (KindData& kd : kinds_) {
    const auto& jp = kd.kind->jacobian_pattern().entries();
    const auto& hp = kd.kind->hessian_pattern().entries();
    kd.hessian_factor.clear();
    for (const BlockInstance& in : kd.instances) {
      for (const auto& e : jp) {
        if (in.rows[e.row] >= 0) jac.push_back({in.rows[e.row], in.vars[e.col], js});
        ++js;  // objective outputs keep the target -1
      }
      for (const auto& e : hp) {
        const int gi = in.vars[e.row], gj = in.vars[e.col];
        hess.push_back({std::max(gi, gj), std::min(gi, gj), hs++});
        // A local off-diagonal pair that lands on one global variable is both H_ij and H_ji.
        kd.hessian_factor.push_back(e.row != e.col && gi == gj ? 2.0 : 1.0);
      }
    }
  }
  jacobian_pattern_ = PatternAndTargets(m_, n_, std::move(jac), &jac_target);
  hessian_pattern_ = PatternAndTargets(n_, n_, std::move(hess), &hess_target);

  js = hs = 0;
  for (KindData& kd : kinds_) {
    const BlockKind& k = *kd.kind;
    const auto& jp = k.jacobian_pattern().entries();
    const auto& hp = k.hessian_pattern().entries();
    const std::size_t nj = kd.instances.size() * jp.size(), nh = kd.instances.size() * hp.size();
    kd.jacobian_target.assign(jac_target.begin() + js, jac_target.begin() + js + nj);
    kd.hessian_target.assign(hess_target.begin() + hs, hess_target.begin() + hs + nh);
    js += nj;
    hs += nh;
    const int cap = std::max(1, std::min<int>(kBatch, static_cast<int>(kd.instances.size())));
    kd.y.assign(static_cast<std::size_t>(cap) * k.num_vars(), 0.0);
    kd.p.assign(static_cast<std::size_t>(cap) * k.num_params(), 0.0);
    kd.mu.assign(static_cast<std::size_t>(cap) * k.num_outputs(), 0.0);
    const std::size_t widest = std::max({k.num_outputs(), static_cast<int>(jp.size()),
                                         static_cast<int>(hp.size()), 1});
    kd.out.assign(static_cast<std::size_t>(cap) * widest, 0.0);
    kd.values_ws = k.values_function().MakeWorkspace(cap);
    kd.jacobian_ws = k.jacobian_function().MakeWorkspace(cap);
    kd.hessian_ws = k.hessian_function().MakeWorkspace(cap);
  }
  finalized_ = true;
}

void BlockNlp::Gather(KindData& kd, const double* x, int begin, int count) {
  const int ny = kd.kind->num_vars(), np = kd.kind->num_params();
  for (int c = 0; c < count; ++c) {
    const BlockInstance& in = kd.instances[begin + c];
    double* y = kd.y.data() + static_cast<std::size_t>(c) * ny;
    for (int j = 0; j < ny; ++j) y[j] = x[in.vars[j]];
    std::copy(in.params.begin(), in.params.end(), kd.p.data() + static_cast<std::size_t>(c) * np);
  }
}

void BlockNlp::Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  std::copy(x_lower_.begin(), x_lower_.end(), x_l);
  std::copy(x_upper_.begin(), x_upper_.end(), x_u);
  std::copy(g_lower_.begin(), g_lower_.end(), g_l);
  std::copy(g_upper_.begin(), g_upper_.end(), g_u);
}

void BlockNlp::InitialGuess(double* x) const { std::copy(x0_.begin(), x0_.end(), x); }

template <typename Consume>
void BlockNlp::ForEachBatch(KindData& kd, const double* x, bool jacobian, Consume&& consume) {
  const Function& fn = jacobian ? kd.kind->jacobian_function() : kd.kind->values_function();
  Workspace& ws = jacobian ? kd.jacobian_ws : kd.values_ws;
  const int total = static_cast<int>(kd.instances.size());
  for (int begin = 0; begin < total; begin += ws.batch_capacity()) {
    const int count = std::min(ws.batch_capacity(), total - begin);
    Gather(kd, x, begin, count);
    const double* in[2] = {kd.y.data(), kd.p.data()};
    double* out = kd.out.data();
    fn.EvalBatch(count, in, &out, &ws);
    consume(begin, count, static_cast<const double*>(out));
  }
}

double BlockNlp::Objective(const double* x) {
  double f = 0.0;
  for (KindData& kd : kinds_) {
    const int no = kd.kind->num_outputs();
    ForEachBatch(kd, x, false, [&](int begin, int count, const double* out) {
      for (int c = 0; c < count; ++c) {
        const BlockInstance& inst = kd.instances[begin + c];
        for (int o = 0; o < no; ++o)
          if (inst.rows[o] < 0) f += Coef(inst, o) * out[static_cast<std::size_t>(c) * no + o];
      }
    });
  }
  return f;
}

void BlockNlp::Constraints(const double* x, double* g) {
  std::fill_n(g, m_, 0.0);
  for (KindData& kd : kinds_) {
    const int no = kd.kind->num_outputs();
    ForEachBatch(kd, x, false, [&](int begin, int count, const double* out) {
      for (int c = 0; c < count; ++c) {
        const BlockInstance& inst = kd.instances[begin + c];
        for (int o = 0; o < no; ++o)
          if (inst.rows[o] >= 0)
            g[inst.rows[o]] += Coef(inst, o) * out[static_cast<std::size_t>(c) * no + o];
      }
    });
  }
}

void BlockNlp::ObjectiveGradient(const double* x, double* grad) {
  std::fill_n(grad, n_, 0.0);
  for (KindData& kd : kinds_) {
    const auto& jp = kd.kind->jacobian_pattern().entries();
    const std::size_t nnz = jp.size();
    ForEachBatch(kd, x, true, [&](int begin, int count, const double* out) {
      for (int c = 0; c < count; ++c) {
        const BlockInstance& inst = kd.instances[begin + c];
        for (std::size_t e = 0; e < nnz; ++e) {
          const int o = jp[e].row;
          if (inst.rows[o] < 0) grad[inst.vars[jp[e].col]] += Coef(inst, o) * out[c * nnz + e];
        }
      }
    });
  }
}

void BlockNlp::JacobianValues(const double* x, double* values) {
  std::fill_n(values, jacobian_pattern_.nnz(), 0.0);
  for (KindData& kd : kinds_) {
    const auto& jp = kd.kind->jacobian_pattern().entries();
    const std::size_t nnz = jp.size();
    ForEachBatch(kd, x, true, [&](int begin, int count, const double* out) {
      for (int c = 0; c < count; ++c) {
        const BlockInstance& inst = kd.instances[begin + c];
        const long* target = kd.jacobian_target.data() + (begin + c) * nnz;
        for (std::size_t e = 0; e < nnz; ++e)
          if (target[e] >= 0) values[target[e]] += Coef(inst, jp[e].row) * out[c * nnz + e];
      }
    });
  }
}

void BlockNlp::HessianValues(const double* x, double sigma, const double* lambda,
                             double* values) {
  std::fill_n(values, hessian_pattern_.nnz(), 0.0);
  for (KindData& kd : kinds_) {
    const int no = kd.kind->num_outputs();
    const std::size_t nnz = kd.kind->hessian_pattern().nnz();
    if (nnz == 0) continue;
    const int total = static_cast<int>(kd.instances.size());
    for (int begin = 0; begin < total; begin += kd.hessian_ws.batch_capacity()) {
      const int count = std::min(kd.hessian_ws.batch_capacity(), total - begin);
      Gather(kd, x, begin, count);
      for (int c = 0; c < count; ++c) {
        const BlockInstance& inst = kd.instances[begin + c];
        double* mu = kd.mu.data() + static_cast<std::size_t>(c) * no;
        for (int o = 0; o < no; ++o)
          mu[o] = Coef(inst, o) * (inst.rows[o] < 0 ? sigma : lambda[inst.rows[o]]);
      }
      const double* in[3] = {kd.y.data(), kd.p.data(), kd.mu.data()};
      double* out = kd.out.data();
      kd.kind->hessian_function().EvalBatch(count, in, &out, &kd.hessian_ws);
      for (int c = 0; c < count; ++c) {
        const std::size_t base = static_cast<std::size_t>(begin + c) * nnz;
        for (std::size_t e = 0; e < nnz; ++e)
          values[kd.hessian_target[base + e]] += kd.hessian_factor[base + e] * out[c * nnz + e];
      }
    }
  }
}

std::vector<std::vector<double>> BlockNlp::BlockOutputs(const double* x) {
  std::vector<std::vector<double>> result;
  for (KindData& kd : kinds_) {
    const std::size_t no = kd.kind->num_outputs();
    std::vector<double> all(kd.instances.size() * no);
    ForEachBatch(kd, x, false, [&](int begin, int count, const double* out) {
      std::copy(out, out + count * no, all.begin() + begin * no);
    });
    result.push_back(std::move(all));
  }
  return result;
}

std::string BlockNlp::VariableName(int i) const {
  if (i >= 0 && i < static_cast<int>(variable_names_.size())) return variable_names_[i];
  return Nlp::VariableName(i);
}

std::string BlockNlp::ConstraintName(int i) const {
  if (i >= 0 && i < static_cast<int>(constraint_names_.size())) return constraint_names_[i];
  return Nlp::ConstraintName(i);
}

}  // namespace invoc::core
