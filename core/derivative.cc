#include "core/derivative.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace invoc::core {
namespace {

// All nodes reachable from the roots, sorted by increasing id (a topological order).
std::vector<const Node*> Reachable(const ExprVector& roots) {
  std::unordered_set<const Node*> seen;
  std::vector<const Node*> stack, out;
  for (const Expr& r : roots) stack.push_back(r.node());
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second) continue;
    out.push_back(n);
    if (n->a) stack.push_back(n->a);
    if (n->b) stack.push_back(n->b);
  }
  std::sort(out.begin(), out.end(), [](const Node* x, const Node* y) { return x->id < y->id; });
  return out;
}

// Nodes (among `order`, increasing id) that depend on at least one of the symbols.
std::unordered_set<const Node*> Active(const std::vector<const Node*>& order,
                                       const std::unordered_set<const Node*>& symbols) {
  std::unordered_set<const Node*> active;
  for (const Node* n : order) {
    if (n->op == Op::kSymbol) {
      if (symbols.count(n)) active.insert(n);
    } else if ((n->a && active.count(n->a)) || (n->b && active.count(n->b))) {
      active.insert(n);
    }
  }
  return active;
}

// ∂n/∂a and ∂n/∂b as expressions of the node and its operands.
void Partials(const Node* n, Expr* da, Expr* db) {
  const Expr self(n), a(n->a);
  const Expr b = n->b ? Expr(n->b) : Expr(0.0);
  switch (n->op) {
    case Op::kAdd: *da = 1.0; *db = 1.0; return;
    case Op::kSub: *da = 1.0; *db = -1.0; return;
    case Op::kMul: *da = b; *db = a; return;
    case Op::kDiv: *da = 1.0 / b; *db = -self / b; return;
    case Op::kNeg: *da = -1.0; return;
    case Op::kSquare: *da = 2.0 * a; return;
    case Op::kSqrt: *da = 0.5 / self; return;
    case Op::kPowConst: *da = n->value * pow(a, n->value - 1.0); return;
    case Op::kExp: *da = self; return;
    case Op::kLog: *da = 1.0 / a; return;
    case Op::kSin: *da = cos(a); return;
    case Op::kCos: *da = -sin(a); return;
    case Op::kTan: *da = 1.0 + square(self); return;
    case Op::kTanh: *da = 1.0 - square(self); return;
    case Op::kAtan2: {  // atan2(y = a, x = b)
      const Expr r2 = square(a) + square(b);
      *da = b / r2;
      *db = -a / r2;
      return;
    }
    case Op::kConstant:
    case Op::kSymbol:
      break;
  }
  throw std::logic_error("Partials of a leaf");
}

std::unordered_set<const Node*> SymbolSet(const ExprVector& wrt) {
  std::unordered_set<const Node*> s;
  for (const Expr& x : wrt) {
    if (!x.is_symbol())
      throw std::invalid_argument("differentiation with respect to a non-symbol: " +
                                  ToString(x));
    s.insert(x.node());
  }
  return s;
}

}  // namespace

ExprVector Gradient(const Expr& f, const ExprVector& wrt) {
  const auto symbols = SymbolSet(wrt);
  const auto order = Reachable({f});
  const auto active = Active(order, symbols);
  std::unordered_map<const Node*, Expr> adj;
  adj[f.node()] = Expr(1.0);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Node* n = *it;
    if (!active.count(n) || Arity(n->op) == 0) continue;
    auto found = adj.find(n);
    if (found == adj.end() || found->second.is_zero()) continue;
    const Expr g = found->second;
    Expr da, db;
    Partials(n, &da, &db);
    if (active.count(n->a)) adj[n->a] += g * da;
    if (n->b && active.count(n->b)) adj[n->b] += g * db;
  }
  ExprVector out;
  out.reserve(wrt.size());
  for (const Expr& x : wrt) {
    auto found = adj.find(x.node());
    out.push_back(found == adj.end() ? Expr(0.0) : found->second);
  }
  return out;
}

std::vector<ExprVector> Jacobian(const ExprVector& f, const ExprVector& wrt) {
  std::vector<ExprVector> rows;
  rows.reserve(f.size());
  for (const Expr& fi : f) rows.push_back(Gradient(fi, wrt));
  return rows;
}

ExprVector Directional(const ExprVector& f, const ExprVector& wrt, const ExprVector& v) {
  if (wrt.size() != v.size())
    throw std::invalid_argument("Directional: wrt and direction differ in length");
  const auto symbols = SymbolSet(wrt);
  const auto order = Reachable(f);
  const auto active = Active(order, symbols);
  std::unordered_map<const Node*, Expr> tangent;
  for (std::size_t j = 0; j < wrt.size(); ++j) tangent[wrt[j].node()] += v[j];
  for (const Node* n : order) {
    if (!active.count(n) || Arity(n->op) == 0) continue;
    Expr da, db;
    Partials(n, &da, &db);
    Expr t(0.0);
    if (active.count(n->a)) t += da * tangent[n->a];
    if (n->b && active.count(n->b)) t += db * tangent[n->b];
    tangent[n] = t;
  }
  ExprVector out;
  out.reserve(f.size());
  for (const Expr& fi : f) {
    auto found = tangent.find(fi.node());
    out.push_back(found == tangent.end() || !active.count(fi.node()) ? Expr(0.0)
                                                                     : found->second);
  }
  return out;
}

Expr Directional(const Expr& f, const ExprVector& wrt, const ExprVector& v) {
  return Directional(ExprVector{f}, wrt, v)[0];
}

Sparsity DependencyPattern(const ExprVector& f, const ExprVector& wrt) {
  std::unordered_map<const Node*, int> index;
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    if (!wrt[j].is_symbol())
      throw std::invalid_argument("DependencyPattern: wrt holds a non-symbol");
    index[wrt[j].node()] = static_cast<int>(j);
  }
  const auto order = Reachable(f);
  // deps[n]: sorted indices of the wrt symbols that node n depends on.
  std::unordered_map<const Node*, std::vector<int>> deps;
  for (const Node* n : order) {
    std::vector<int>& d = deps[n];
    if (n->op == Op::kSymbol) {
      auto it = index.find(n);
      if (it != index.end()) d.push_back(it->second);
    } else if (n->a) {
      const std::vector<int>& da = deps[n->a];
      if (n->b) {
        const std::vector<int>& db = deps[n->b];
        std::set_union(da.begin(), da.end(), db.begin(), db.end(), std::back_inserter(d));
      } else {
        d = da;
      }
    }
  }
  std::vector<Sparsity::Entry> entries;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int j : deps[f[i].node()]) entries.push_back({static_cast<int>(i), j});
  return Sparsity(static_cast<int>(f.size()), static_cast<int>(wrt.size()), std::move(entries));
}

SparseExprMatrix SparseJacobian(const ExprVector& f, const ExprVector& wrt) {
  SparseExprMatrix m;
  m.pattern = DependencyPattern(f, wrt);
  m.values.reserve(m.pattern.nnz());
  int current_row = -1;
  ExprVector row_gradient;
  for (const Sparsity::Entry& e : m.pattern.entries()) {
    if (e.row != current_row) {
      row_gradient = Gradient(f[e.row], wrt);
      current_row = e.row;
    }
    m.values.push_back(row_gradient[e.col]);
  }
  return m;
}

SparseExprMatrix SparseHessianLower(const Expr& f, const ExprVector& wrt) {
  const SparseExprMatrix full = SparseJacobian(Gradient(f, wrt), wrt);
  SparseExprMatrix lower;
  std::vector<Sparsity::Entry> entries;
  for (std::size_t k = 0; k < full.pattern.nnz(); ++k) {
    const auto& e = full.pattern.entries()[k];
    if (e.row >= e.col) {
      entries.push_back(e);
      lower.values.push_back(full.values[k]);
    }
  }
  lower.pattern = Sparsity(full.pattern.rows(), full.pattern.cols(), std::move(entries));
  return lower;
}

}  // namespace invoc::core
