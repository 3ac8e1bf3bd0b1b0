#include "solvers/sparsity_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_set>

#include <suitesparse/cholmod.h>
#include <suitesparse/colamd.h>

namespace invoc::solvers {
namespace {

using Entry = core::Sparsity::Entry;

std::uint64_t Key(int r, int c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(r)) << 32) |
         static_cast<std::uint32_t>(c);
}

std::string GroupOf(const std::vector<IndexGroup>& groups, int i) {
  for (const IndexGroup& g : groups)
    if (i >= g.begin && i < g.end) return g.name;
  return "?";
}

/// Counts entries per (row group, col group), in the order the groups are listed.
std::vector<RegionCount> Regions(const core::Sparsity& s, const std::vector<IndexGroup>& rows,
                                 const std::vector<IndexGroup>& cols) {
  std::map<std::pair<std::string, std::string>, long> count;
  for (const Entry& e : s.entries()) ++count[{GroupOf(rows, e.row), GroupOf(cols, e.col)}];
  std::vector<RegionCount> out;
  for (const IndexGroup& r : rows)
    for (const IndexGroup& c : cols) {
      auto it = count.find({r.name, c.name});
      if (it != count.end() && it->second > 0) out.push_back({r.name, c.name, it->second});
    }
  return out;
}

double Seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

/// The pattern as a CHOLMOD symmetric matrix, upper triangle stored (stype = 1): the lower entry
/// (r, c) is the upper entry (c, r), i.e. column r; the row-major order of the lower entries is
/// then the column-major order of the upper ones.
cholmod_sparse* UpperPattern(const core::Sparsity& lower, cholmod_common* cm) {
  const int n = lower.rows();
  cholmod_sparse* a = cholmod_allocate_sparse(n, n, lower.nnz(), /*sorted=*/1, /*packed=*/1,
                                              /*stype=*/1, CHOLMOD_PATTERN, cm);
  if (a == nullptr) throw std::runtime_error("cholmod_allocate_sparse failed");
  int* p = static_cast<int*>(a->p);
  int* i = static_cast<int*>(a->i);
  std::fill(p, p + n + 1, 0);
  for (const Entry& e : lower.entries()) ++p[e.row + 1];
  for (int j = 0; j < n; ++j) p[j + 1] += p[j];
  long k = 0;
  for (const Entry& e : lower.entries()) i[k++] = e.col;
  return a;
}

/// nnz(L) and flops of the symbolic factorisation under one CHOLMOD ordering (or a given
/// permutation when `perm` is not null).
bool Analyse(cholmod_sparse* a, int ordering, int* perm, cholmod_common* cm, OrderingStats* out) {
  cm->nmethods = 1;
  cm->method[0].ordering = ordering;
  cm->postorder = 1;
  cm->supernodal = CHOLMOD_SIMPLICIAL;
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_factor* l = perm ? cholmod_analyze_p(a, perm, nullptr, 0, cm) : cholmod_analyze(a, cm);
  out->analyse_s = Seconds(t0);
  if (l == nullptr || cm->status < CHOLMOD_OK) {
    if (l) cholmod_free_factor(&l, cm);
    return false;
  }
  out->nnz_l = static_cast<long>(std::llround(cm->lnz));
  out->flops = cm->fl;
  cholmod_free_factor(&l, cm);
  return true;
}

/// Full (both triangles) compressed-column arrays of the symmetric pattern.
void FullColumns(const core::Sparsity& lower, std::vector<int>* p, std::vector<int>* i) {
  const int n = lower.rows();
  std::vector<std::vector<int>> cols(n);
  for (const Entry& e : lower.entries()) {
    cols[e.col].push_back(e.row);
    if (e.row != e.col) cols[e.row].push_back(e.col);
  }
  p->assign(n + 1, 0);
  i->clear();
  for (int j = 0; j < n; ++j) {
    std::sort(cols[j].begin(), cols[j].end());
    i->insert(i->end(), cols[j].begin(), cols[j].end());
    (*p)[j + 1] = static_cast<int>(i->size());
  }
}

}  // namespace

std::string BlockRole(const std::string& kind_name) {
  const std::string prefix = "kkt_";
  if (kind_name.compare(0, prefix.size(), prefix) == 0)
    return "stationarity + " + BlockRole(kind_name.substr(prefix.size()));
  if (kind_name == "node") return "path";
  if (kind_name == "interval") return "defects";
  if (kind_name == "start" || kind_name == "goal") return "boundary";
  if (kind_name == "simplex") return "weights";
  if (kind_name == "bound_lower" || kind_name == "bound_upper") return "complementarity";
  if (kind_name.find("distance") != std::string::npos || kind_name.find("chord") != std::string::npos)
    return "upper level";
  return "other";
}

AugmentedSystem AugmentedSystemOf(const core::Sparsity& jacobian, const core::Sparsity& hessian,
                                  const std::vector<bool>& fixed_variable,
                                  const std::vector<bool>& equality_row) {
  const int n = hessian.rows(), m = jacobian.rows();
  AugmentedSystem a;
  // Free variables first (in order), then one slack per inequality row, then the equality rows,
  // then the inequality rows — Ipopt's block order.
  std::vector<int> var(n, -1);
  int nx = 0;
  for (int j = 0; j < n; ++j)
    if (!fixed_variable[j]) var[j] = nx++;
  int nd = 0, nc = 0;
  for (int r = 0; r < m; ++r) (equality_row[r] ? nc : nd)++;
  std::vector<int> row(m, -1), slack(m, -1);
  int ic = 0, id = 0;
  for (int r = 0; r < m; ++r) {
    if (equality_row[r]) {
      row[r] = nx + nd + ic++;
    } else {
      slack[r] = nx + id;
      row[r] = nx + nd + nc + id++;
    }
  }
  a.free_variables = nx;
  a.slacks = nd;
  a.dimension = nx + nd + nc + nd;
  std::vector<Entry> e;
  e.reserve(hessian.nnz() + jacobian.nnz() + a.dimension + nd);
  for (int k = 0; k < a.dimension; ++k) e.push_back({k, k});  // W+Σ+δ, Σ_s, −δ_c diagonals
  for (const Entry& h : hessian.entries())
    if (var[h.row] >= 0 && var[h.col] >= 0) e.push_back({var[h.row], var[h.col]});
  for (const Entry& j : jacobian.entries())
    if (var[j.col] >= 0) e.push_back({row[j.row], var[j.col]});
  for (int r = 0; r < m; ++r)
    if (slack[r] >= 0) e.push_back({row[r], slack[r]});  // −I
  a.pattern = core::Sparsity(a.dimension, a.dimension, std::move(e));
  a.nnz_lower = static_cast<long>(a.pattern.nnz());
  a.groups.push_back({"x", 0, nx});
  if (nd > 0) a.groups.push_back({"slacks", nx, nx + nd});
  if (nc > 0) a.groups.push_back({"equality rows", nx + nd, nx + nd + nc});
  if (nd > 0) a.groups.push_back({"inequality rows", nx + nd + nc, a.dimension});
  return a;
}

std::vector<OrderingStats> AnalyzeOrderings(const core::Sparsity& lower,
                                            const SparsityOptions& options) {
  std::vector<OrderingStats> out;
  const int n = lower.rows();
  if (n == 0) return out;
  const long nnz_a = static_cast<long>(lower.nnz());
  cholmod_common cm;
  cholmod_start(&cm);
  cm.print = 0;
  cm.error_handler = nullptr;
  cholmod_sparse* a = UpperPattern(lower, &cm);

  auto run = [&](const std::string& name, int ordering, int* perm, const std::string& note) {
    OrderingStats s;
    s.ordering = name;
    s.note = note;
    if (!Analyse(a, ordering, perm, &cm, &s)) {
      s.available = false;
      s.note = "cholmod_analyze failed (status " + std::to_string(cm.status) + ")";
    }
    s.fill = s.nnz_l - nnz_a;
    out.push_back(s);
  };

  if (options.natural) run("natural", CHOLMOD_NATURAL, nullptr, "no permutation");
  if (options.amd) run("amd", CHOLMOD_AMD, nullptr, "cholmod_analyze, AMD");

  if (options.colamd || options.symamd) {
    std::vector<int> p, i;
    FullColumns(lower, &p, &i);
    if (options.colamd) {
      // COLAMD orders the columns of the full symmetric pattern (the ordering an LU of the same
      // matrix would use); the symmetric permutation P A Pᵀ is then analysed.
      const auto t0 = std::chrono::steady_clock::now();
      const std::size_t alen = colamd_recommended(static_cast<int>(i.size()), n, n);
      std::vector<int> ai(alen), ap = p;
      std::copy(i.begin(), i.end(), ai.begin());
      double knobs[COLAMD_KNOBS];
      int stats[COLAMD_STATS];
      colamd_set_defaults(knobs);
      const bool ok = colamd(n, n, static_cast<int>(alen), ai.data(), ap.data(), knobs, stats);
      const double order_s = Seconds(t0);
      if (ok) {
        run("colamd", CHOLMOD_GIVEN, ap.data(), "colamd on the full pattern, then cholmod_analyze_p");
        out.back().analyse_s += order_s;
      } else {
        OrderingStats s;
        s.ordering = "colamd";
        s.available = false;
        s.note = "colamd failed (status " + std::to_string(stats[COLAMD_STATUS]) + ")";
        out.push_back(s);
      }
    }
    if (options.symamd) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<int> perm(n + 1);
      double knobs[COLAMD_KNOBS];
      int stats[COLAMD_STATS];
      colamd_set_defaults(knobs);
      const bool ok = symamd(n, i.data(), p.data(), perm.data(), knobs, stats, &calloc, &free);
      const double order_s = Seconds(t0);
      if (ok) {
        run("symamd", CHOLMOD_GIVEN, perm.data(), "symamd (colamd.h), then cholmod_analyze_p");
        out.back().analyse_s += order_s;
      } else {
        OrderingStats s;
        s.ordering = "symamd";
        s.available = false;
        s.note = "symamd failed (status " + std::to_string(stats[COLAMD_STATUS]) + ")";
        out.push_back(s);
      }
    }
  }
  if (options.metis) run("metis", CHOLMOD_METIS, nullptr, "cholmod_analyze, METIS_NodeND");
  if (options.nesdis)
    run("nesdis", CHOLMOD_NESDIS, nullptr, "cholmod_analyze, CHOLMOD nested dissection");
  cholmod_free_sparse(&a, &cm);
  cholmod_finish(&cm);
  return out;
}

SparsityReport AnalyzeSparsity(const core::BlockNlp& nlp, const std::string& name,
                               const core::KktLayout* layout, const SparsityOptions& options) {
  SparsityReport r;
  r.name = name;
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  r.variables = n;
  r.constraints = m;

  // Bounds: fixed variables and equality rows, as Ipopt classifies them.
  std::vector<double> xl(n), xu(n), gl(m), gu(m);
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  std::vector<bool> fixed(n), equality(m);
  for (int j = 0; j < n; ++j) fixed[j] = xl[j] == xu[j];
  for (int i = 0; i < m; ++i) equality[i] = gl[i] == gu[i];
  r.fixed_variables = static_cast<int>(std::count(fixed.begin(), fixed.end(), true));
  r.equality_constraints = static_cast<int>(std::count(equality.begin(), equality.end(), true));

  // Per kind: local counts, touched entries, and the entries no earlier kind wrote.
  std::unordered_set<std::uint64_t> jac_seen, hess_seen;
  std::vector<Entry> jac_all, hess_all;
  std::vector<int> row_kind(m, -1);
  for (int k = 0; k < nlp.num_kinds(); ++k) {
    const core::BlockKind& kind = nlp.kind(k);
    BlockSparsity b;
    b.kind = kind.name();
    b.role = BlockRole(kind.name());
    b.instances = nlp.num_instances(k);
    b.outputs = kind.num_outputs();
    std::unordered_set<std::uint64_t> jac_kind, hess_kind;
    std::set<int> rows;
    for (int i = 0; i < b.instances; ++i) {
      const core::BlockInstance& in = nlp.instance(k, i);
      for (int row : in.rows)
        if (row >= 0) {
          rows.insert(row);
          if (row_kind[row] < 0) row_kind[row] = k;
        }
      for (const Entry& e : kind.jacobian_pattern().entries()) {
        const int row = in.rows[e.row];
        if (row < 0) continue;
        ++b.jacobian_local;
        const std::uint64_t key = Key(row, in.vars[e.col]);
        if (jac_kind.insert(key).second && jac_seen.insert(key).second) {
          ++b.jacobian_own;
          jac_all.push_back({row, in.vars[e.col]});
        }
      }
      for (const Entry& e : kind.hessian_pattern().entries()) {
        const int gi = in.vars[e.row], gj = in.vars[e.col];
        ++b.hessian_local;
        const std::uint64_t key = Key(std::max(gi, gj), std::min(gi, gj));
        if (hess_kind.insert(key).second && hess_seen.insert(key).second) {
          ++b.hessian_own;
          hess_all.push_back({std::max(gi, gj), std::min(gi, gj)});
        }
      }
    }
    b.constraint_rows = static_cast<int>(rows.size());
    b.jacobian_touched = static_cast<long>(jac_kind.size());
    b.hessian_touched = static_cast<long>(hess_kind.size());
    r.blocks.push_back(b);
  }
  r.jacobian = core::Sparsity(m, n, std::move(jac_all));
  r.hessian = core::Sparsity(n, n, std::move(hess_all));
  r.jacobian_nnz = static_cast<long>(r.jacobian.nnz());
  r.hessian_nnz = static_cast<long>(r.hessian.nnz());
  for (const Entry& e : r.jacobian.entries())
    if (!fixed[e.col]) ++(equality[e.row] ? r.ipopt_equality_jacobian_nnz
                                          : r.ipopt_inequality_jacobian_nnz);
  for (const Entry& e : r.hessian.entries())
    if (!fixed[e.row] && !fixed[e.col]) ++r.ipopt_hessian_nnz;

  // Groups: the KKT layout's blocks, else one variable group and the rows by their kind.
  if (layout) {
    const core::KktLayout& l = *layout;
    auto add = [](std::vector<IndexGroup>* g, const std::string& nm, int b, int e) {
      if (e > b) g->push_back({nm, b, e});
    };
    add(&r.variable_groups, "w", l.weight_offset(), l.x_offset());
    add(&r.variable_groups, "x", l.x_offset(), l.lambda_offset());
    add(&r.variable_groups, "lambda", l.lambda_offset(), l.bound_multiplier_offset());
    add(&r.variable_groups, "zeta", l.bound_multiplier_offset(), l.extra_offset());
    add(&r.variable_groups, "upper", l.extra_offset(), l.num_variables());
    add(&r.row_groups, "stationarity", l.stationarity_row(), l.constraint_row());
    add(&r.row_groups, "llp constraints", l.constraint_row(), l.complementarity_row());
    add(&r.row_groups, "complementarity", l.complementarity_row(), l.simplex_row());
    add(&r.row_groups, "simplex", l.simplex_row(), l.extra_row());
    add(&r.row_groups, "upper", l.extra_row(), l.num_constraints());
  } else {
    r.variable_groups.push_back({"z", 0, n});
    // Rows are contiguous per kind in the transcription; a kind's range is [first, last].
    for (int k = 0; k < nlp.num_kinds(); ++k) {
      int lo = m, hi = -1;
      for (int row = 0; row < m; ++row)
        if (row_kind[row] == k) {
          lo = std::min(lo, row);
          hi = std::max(hi, row);
        }
      if (hi >= lo) r.row_groups.push_back({nlp.kind(k).name(), lo, hi + 1});
    }
  }
  r.jacobian_regions = Regions(r.jacobian, r.row_groups, r.variable_groups);
  r.hessian_regions = Regions(r.hessian, r.variable_groups, r.variable_groups);

  r.kkt = AugmentedSystemOf(r.jacobian, r.hessian, fixed, equality);
  if (options.orderings) r.kkt.orderings = AnalyzeOrderings(r.kkt.pattern, options);
  return r;
}

}  // namespace invoc::solvers
