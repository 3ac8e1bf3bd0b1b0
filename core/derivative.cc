#include "core/derivative.h"

#include <algorithm>
#include <stdexcept>

#include "core/node_map.h"

namespace invoc::core {
namespace {

using internal::NodeMap;

std::vector<const Node*> RootNodes(const ExprVector& roots) {
  std::vector<const Node*> r;
  r.reserve(roots.size());
  for (const Expr& e : roots) r.push_back(e.node());
  return r;
}

// active[p]: node order[p] depends on at least one of the symbols.
std::vector<char> Active(const std::vector<const Node*>& order, const NodeMap& index,
                         const NodeMap& symbols) {
  std::vector<char> active(order.size(), 0);
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (n->op == Op::kSymbol) {
      active[p] = symbols.Contains(n);
    } else if (n->a) {
      active[p] = active[index.Find(n->a)] || (n->b && active[index.Find(n->b)]);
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

NodeMap SymbolSet(const ExprVector& wrt) {
  NodeMap s(wrt.size());
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    if (!wrt[j].is_symbol())
      throw std::invalid_argument("differentiation with respect to a non-symbol: " +
                                  ToString(wrt[j]));
    s.Assign(wrt[j].node(), static_cast<int>(j));
  }
  return s;
}

}  // namespace

ExprVector Gradient(const Expr& f, const ExprVector& wrt) {
  const NodeMap symbols = SymbolSet(wrt);
  NodeMap index;
  const auto order = internal::ReachableSorted({f.node()}, &index);
  const auto active = Active(order, index, symbols);
  // Adjoints by position; `has` marks the positions that received one.
  std::vector<Expr> adj(order.size());
  std::vector<char> has(order.size(), 0);
  const std::size_t root = order.size() - 1;  // f has the largest id of its own graph
  adj[root] = Expr(1.0);
  has[root] = 1;
  for (std::size_t p = order.size(); p-- > 0;) {
    const Node* n = order[p];
    if (!active[p] || Arity(n->op) == 0 || !has[p] || adj[p].is_zero()) continue;
    const Expr g = adj[p];
    Expr da, db;
    Partials(n, &da, &db);
    auto push = [&](const Node* operand, const Expr& d) {
      const int q = index.Find(operand);
      if (!active[q]) return;
      adj[q] = has[q] ? adj[q] + g * d : g * d;
      has[q] = 1;
    };
    push(n->a, da);
    if (n->b) push(n->b, db);
  }
  ExprVector out;
  out.reserve(wrt.size());
  for (const Expr& x : wrt) {
    const int q = index.Find(x.node());
    out.push_back(q >= 0 && has[q] ? adj[q] : Expr(0.0));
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
  const NodeMap symbols = SymbolSet(wrt);
  NodeMap index;
  const auto order = internal::ReachableSorted(RootNodes(f), &index);
  const auto active = Active(order, index, symbols);
  std::vector<Expr> tangent(order.size());
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    const int q = index.Find(wrt[j].node());
    if (q >= 0) tangent[q] += v[j];
  }
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (!active[p] || Arity(n->op) == 0) continue;
    Expr da, db;
    Partials(n, &da, &db);
    Expr t(0.0);
    const int qa = index.Find(n->a);
    if (active[qa]) t += da * tangent[qa];
    if (n->b) {
      const int qb = index.Find(n->b);
      if (active[qb]) t += db * tangent[qb];
    }
    tangent[p] = t;
  }
  ExprVector out;
  out.reserve(f.size());
  for (const Expr& fi : f) {
    const int q = index.Find(fi.node());
    out.push_back(active[q] ? tangent[q] : Expr(0.0));
  }
  return out;
}

Expr Directional(const Expr& f, const ExprVector& wrt, const ExprVector& v) {
  return Directional(ExprVector{f}, wrt, v)[0];
}

Sparsity DependencyPattern(const ExprVector& f, const ExprVector& wrt) {
  NodeMap symbols(wrt.size());
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    if (!wrt[j].is_symbol())
      throw std::invalid_argument("DependencyPattern: wrt holds a non-symbol");
    symbols.Assign(wrt[j].node(), static_cast<int>(j));
  }
  NodeMap index;
  const auto order = internal::ReachableSorted(RootNodes(f), &index);
  // deps[p]: sorted indices of the wrt symbols that node order[p] depends on.
  std::vector<std::vector<int>> deps(order.size());
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    std::vector<int>& d = deps[p];
    if (n->op == Op::kSymbol) {
      const int j = symbols.Find(n);
      if (j >= 0) d.push_back(j);
    } else if (n->a) {
      const std::vector<int>& da = deps[index.Find(n->a)];
      if (n->b) {
        const std::vector<int>& db = deps[index.Find(n->b)];
        std::set_union(da.begin(), da.end(), db.begin(), db.end(), std::back_inserter(d));
      } else {
        d = da;
      }
    }
  }
  std::vector<Sparsity::Entry> entries;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int j : deps[index.Find(f[i].node())]) entries.push_back({static_cast<int>(i), j});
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

// Forward over reverse: g = ∇f by one reverse sweep, then column j of ∇²f is the tangent of g in
// the direction e_j, propagated forward through g's graph. A seed of one symbol makes most
// tangents 0 or one operand's partial, and the partials ∂n/∂a, ∂n/∂b of g's nodes are built once
// and shared by all columns, so the columns share their subexpressions; a Jacobian of g by one
// reverse sweep per row (the former construction) builds a fresh adjoint graph per row instead.
// Only the lower triangle is read. The pattern stays structural: (i, j) with g_i depending on x_j.
SparseExprMatrix SparseHessianLower(const Expr& f, const ExprVector& wrt) {
  const ExprVector g = Gradient(f, wrt);
  const Sparsity full = DependencyPattern(g, wrt);
  std::vector<Sparsity::Entry> entries;
  for (const auto& e : full.entries())
    if (e.row >= e.col) entries.push_back(e);
  SparseExprMatrix lower;
  lower.pattern = Sparsity(full.rows(), full.cols(), std::move(entries));
  lower.values.assign(lower.pattern.nnz(), Expr(0.0));
  if (lower.pattern.nnz() == 0) return lower;

  const NodeMap symbols = SymbolSet(wrt);
  NodeMap index;
  const auto order = internal::ReachableSorted(RootNodes(g), &index);
  const auto active = Active(order, index, symbols);
  std::vector<int> qa(order.size(), -1), qb(order.size(), -1);
  std::vector<Expr> da(order.size()), db(order.size());
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node* n = order[p];
    if (!active[p] || Arity(n->op) == 0) continue;
    qa[p] = index.Find(n->a);
    if (n->b) qb[p] = index.Find(n->b);
    Partials(n, &da[p], &db[p]);
  }
  // Entries grouped by column: the pattern is sorted row-major, so collect per column.
  std::vector<std::vector<std::size_t>> by_column(wrt.size());
  for (std::size_t k = 0; k < lower.pattern.nnz(); ++k)
    by_column[lower.pattern.entries()[k].col].push_back(k);

  std::vector<Expr> tangent(order.size());
  std::vector<char> live(order.size());
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    if (by_column[j].empty()) continue;
    const int seed = index.Find(wrt[j].node());
    if (seed < 0) continue;
    std::fill(live.begin(), live.end(), 0);
    tangent[seed] = Expr(1.0);
    live[seed] = 1;
    for (std::size_t p = static_cast<std::size_t>(seed) + 1; p < order.size(); ++p) {
      if (qa[p] < 0) continue;  // a leaf, or independent of every wrt symbol
      const bool la = live[qa[p]], lb = qb[p] >= 0 && live[qb[p]];
      if (!la && !lb) continue;
      Expr t(0.0);
      if (la) t += da[p] * tangent[qa[p]];
      if (lb) t += db[p] * tangent[qb[p]];
      tangent[p] = t;
      live[p] = 1;
    }
    for (std::size_t k : by_column[j]) {
      const int q = index.Find(g[lower.pattern.entries()[k].row].node());
      if (live[q]) lower.values[k] = tangent[q];
    }
  }
  return lower;
}

}  // namespace invoc::core
