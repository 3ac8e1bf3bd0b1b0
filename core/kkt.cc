#include "core/kkt.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace invoc::core {
namespace {

// Which side an llp row's bound is on: an equality (g_l = g_u), or a one-sided inequality.
enum class RowSide { kEquality, kLower, kUpper };

// The role of one output of an llp kind, shared by all its instances.
struct Role {
  bool constraint;
  int weight;  // weight index or kUnweighted
  RowSide side;
  bool operator==(const Role& o) const {
    return constraint == o.constraint && weight == o.weight && side == o.side;
  }
};

std::vector<Role> RolesOf(const BlockInstance& in, const std::vector<RowSide>& sides) {
  std::vector<Role> roles;
  for (std::size_t o = 0; o < in.rows.size(); ++o)
    roles.push_back({in.rows[o] >= 0,
                     in.weight_index.empty() ? BlockInstance::kUnweighted : in.weight_index[o],
                     in.rows[o] >= 0 ? sides[in.rows[o]] : RowSide::kEquality});
  return roles;
}

}  // namespace

std::shared_ptr<BlockNlp> BuildKktNlp(const BlockNlp& llp, KktLayout* layout,
                                      int extra_variables, int extra_constraints) {
  if (llp.num_weights() == 0)
    throw std::invalid_argument("KKT reformulation: the lower level has no weighted terms");
  KktLayout lay;
  lay.num_weights = llp.num_weights();
  lay.num_llp_variables = llp.num_variables();
  lay.num_llp_constraints = llp.num_constraints();
  lay.num_extra_variables = extra_variables;
  lay.num_extra_constraints = extra_constraints;

  // The llp's bounds: which rows are inequalities (one complementarity pair each, numbered in
  // row order), which variable bounds are finite (a multiplier ζ and a pair each).
  const int n = llp.num_variables(), m = llp.num_constraints();
  std::vector<double> xl(n), xu(n), gl(m), gu(m);
  llp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  std::vector<RowSide> sides(m, RowSide::kEquality);
  std::vector<int> row_pair(m, -1), row_outputs(m, 0);
  for (int r = 0; r < m; ++r) {
    if (gl[r] == gu[r]) continue;
    const bool lower = gl[r] > -kInf, upper = gu[r] < kInf;
    if (lower == upper)
      throw std::invalid_argument("KKT reformulation: row '" + llp.ConstraintName(r) +
                                  "' is a two-sided (or free) inequality; write it as two "
                                  "one-sided rows");
    sides[r] = lower ? RowSide::kLower : RowSide::kUpper;
    row_pair[r] = static_cast<int>(lay.pairs.size());
    lay.pairs.push_back({lower ? KktLayout::Pair::kRowLower : KktLayout::Pair::kRowUpper, r, -1,
                         -1, lower ? gl[r] : gu[r]});
  }
  for (int k = 0; k < llp.num_kinds(); ++k)
    for (int i = 0; i < llp.num_instances(k); ++i)
      for (int row : llp.instance(k, i).rows)
        if (row >= 0) ++row_outputs[row];
  for (int r = 0; r < m; ++r)
    if (sides[r] != RowSide::kEquality && row_outputs[r] != 1)
      throw std::invalid_argument("KKT reformulation: inequality row '" + llp.ConstraintName(r) +
                                  "' must be the output of exactly one block");
  for (int v = 0; v < n; ++v) {
    for (const bool lower : {true, false}) {
      const double b = lower ? xl[v] : xu[v];
      if (!std::isfinite(b)) continue;
      lay.pairs.push_back({lower ? KktLayout::Pair::kVariableLower
                                 : KktLayout::Pair::kVariableUpper,
                           v, lay.num_weights + n + m + lay.num_bound_multipliers++, -1, b});
    }
  }
  for (int r = 0; r < m; ++r)
    if (row_pair[r] >= 0) lay.pairs[row_pair[r]].multiplier = lay.lambda_offset() + r;
  for (int p = 0; p < lay.num_complementarity(); ++p)
    lay.pairs[p].row = lay.complementarity_row() + p;
  auto kkt = std::make_shared<BlockNlp>(lay.num_variables(), lay.num_constraints());

  for (int k = 0; k < llp.num_kinds(); ++k) {
    if (llp.num_instances(k) == 0) continue;
    const BlockKind& kind = llp.kind(k);
    const std::vector<Role> roles = RolesOf(llp.instance(k, 0), sides);
    for (int i = 1; i < llp.num_instances(k); ++i)
      if (!(RolesOf(llp.instance(k, i), sides) == roles))
        throw std::invalid_argument("KKT reformulation: instances of block '" + kind.name() +
                                    "' differ in the roles of their outputs");

    // Local symbols of K': the weights this kind uses, the multipliers of its constraint
    // outputs, one coefficient parameter per output and one bound parameter per inequality
    // output (the l or u of its row).
    std::map<int, Expr> weight_symbol;
    std::vector<int> used_weights;
    ExprVector lambda;
    const ExprVector coef = Expr::Symbols(kind.name() + "_c", kind.num_outputs());
    Expr lagrangian(0.0);
    for (int o = 0; o < kind.num_outputs(); ++o) {
      Expr multiplier(1.0);
      if (roles[o].constraint) {
        lambda.push_back(Expr::Symbol(kind.name() + "_lambda_" + std::to_string(o)));
        multiplier = lambda.back();
      } else if (roles[o].weight >= 0) {
        auto it = weight_symbol.find(roles[o].weight);
        if (it == weight_symbol.end()) {
          it = weight_symbol
                   .emplace(roles[o].weight,
                            Expr::Symbol(kind.name() + "_w_" + std::to_string(roles[o].weight)))
                   .first;
          used_weights.push_back(roles[o].weight);
        }
        multiplier = it->second;
      }
      lagrangian += coef[o] * multiplier * kind.outputs()[o];
    }
    ExprVector outputs = Gradient(lagrangian, kind.vars());
    for (int o = 0; o < kind.num_outputs(); ++o)
      if (roles[o].constraint) outputs.push_back(kind.outputs()[o]);
    // Relaxed products: −λ (c o − l) for a lower row, λ (u − c o) for an upper one.
    ExprVector bound;
    for (int o = 0, j = 0; o < kind.num_outputs(); ++o) {
      if (!roles[o].constraint) continue;
      const Expr& mult = lambda[j++];
      if (roles[o].side == RowSide::kEquality) continue;
      bound.push_back(Expr::Symbol(kind.name() + "_bound_" + std::to_string(o)));
      const Expr value = coef[o] * kind.outputs()[o];
      outputs.push_back(roles[o].side == RowSide::kLower ? -mult * (value - bound.back())
                                                         : mult * (bound.back() - value));
    }
    ExprVector vars = kind.vars();
    for (int w : used_weights) vars.push_back(weight_symbol.at(w));
    vars.insert(vars.end(), lambda.begin(), lambda.end());
    ExprVector params = kind.params();
    params.insert(params.end(), coef.begin(), coef.end());
    params.insert(params.end(), bound.begin(), bound.end());
    const int kk = kkt->AddKind(
        std::make_shared<BlockKind>("kkt_" + kind.name(), vars, params, outputs));

    for (int i = 0; i < llp.num_instances(k); ++i) {
      const BlockInstance& in = llp.instance(k, i);
      BlockInstance out;
      for (int v : in.vars) out.vars.push_back(lay.x_offset() + v);
      for (int w : used_weights) out.vars.push_back(lay.weight_offset() + w);
      for (int o = 0; o < kind.num_outputs(); ++o)
        if (roles[o].constraint) out.vars.push_back(lay.lambda_offset() + in.rows[o]);
      out.params = in.params;
      out.params.insert(out.params.end(), in.coefs.begin(), in.coefs.end());
      for (int o = 0; o < kind.num_outputs(); ++o)
        if (roles[o].constraint && roles[o].side != RowSide::kEquality)
          out.params.push_back(lay.pairs[row_pair[in.rows[o]]].bound);
      for (int v : in.vars) out.rows.push_back(lay.stationarity_row() + v);
      for (int o = 0; o < kind.num_outputs(); ++o)
        if (roles[o].constraint) out.rows.push_back(lay.constraint_row() + in.rows[o]);
      for (int o = 0; o < kind.num_outputs(); ++o)
        if (roles[o].constraint && roles[o].side != RowSide::kEquality)
          out.rows.push_back(lay.pairs[row_pair[in.rows[o]]].row);
      out.coefs.assign(out.rows.size(), 1.0);
      kkt->AddInstance(kk, std::move(out));
    }
  }

  // Σ wᵢ = 1.
  if (lay.num_weights > 0) {
    const ExprVector w = Expr::Symbols("simplex_w", lay.num_weights);
    Expr sum(-1.0);
    for (const Expr& wi : w) sum += wi;
    const int ks = kkt->AddKind(std::make_shared<BlockKind>("simplex", w, ExprVector{},
                                                            ExprVector{sum}));
    BlockInstance in;
    for (int i = 0; i < lay.num_weights; ++i) in.vars.push_back(lay.weight_offset() + i);
    in.rows = {lay.simplex_row()};
    in.coefs = {1.0};
    kkt->AddInstance(ks, std::move(in));
  }

  // Variable bounds: stationarity gains −ζ_L (lower) or +ζ_U (upper) in the variable's row,
  // and the relaxed product ζ_L (X − X_l) or ζ_U (X_u − X).
  if (lay.num_bound_multipliers > 0) {
    const Expr x = Expr::Symbol("bound_x"), zeta = Expr::Symbol("bound_zeta");
    const Expr b = Expr::Symbol("bound_value");
    const int k_lower = kkt->AddKind(std::make_shared<BlockKind>(
        "bound_lower", ExprVector{x, zeta}, ExprVector{b}, ExprVector{-zeta, zeta * (x - b)}));
    const int k_upper = kkt->AddKind(std::make_shared<BlockKind>(
        "bound_upper", ExprVector{x, zeta}, ExprVector{b}, ExprVector{zeta, zeta * (b - x)}));
    for (const KktLayout::Pair& p : lay.pairs) {
      const bool lower = p.side == KktLayout::Pair::kVariableLower;
      if (!lower && p.side != KktLayout::Pair::kVariableUpper) continue;
      BlockInstance in;
      in.vars = {lay.x_offset() + p.index, p.multiplier};
      in.params = {p.bound};
      in.rows = {lay.stationarity_row() + p.index, p.row};
      in.coefs = {1.0, 1.0};
      kkt->AddInstance(lower ? k_lower : k_upper, std::move(in));
      kkt->x_lower()[p.multiplier] = 0.0;
    }
  }

  for (int i = 0; i < lay.num_weights; ++i) {
    kkt->x_lower()[lay.weight_offset() + i] = 0.0;
    kkt->x_upper()[lay.weight_offset() + i] = 1.0;
  }
  // Primal feasibility keeps the llp's bounds; the multipliers of inequality rows their signs.
  for (int v = 0; v < n; ++v) {
    kkt->x_lower()[lay.x_offset() + v] = xl[v];
    kkt->x_upper()[lay.x_offset() + v] = xu[v];
  }
  for (int r = 0; r < m; ++r) {
    kkt->g_lower()[lay.constraint_row() + r] = gl[r];
    kkt->g_upper()[lay.constraint_row() + r] = gu[r];
    if (sides[r] == RowSide::kLower) kkt->x_upper()[lay.lambda_offset() + r] = 0.0;
    if (sides[r] == RowSide::kUpper) kkt->x_lower()[lay.lambda_offset() + r] = 0.0;
  }
  for (const KktLayout::Pair& p : lay.pairs) kkt->g_lower()[p.row] = -kInf;
  auto& names = kkt->variable_names();
  names.resize(lay.num_variables());
  for (int i = 0; i < lay.num_weights; ++i) names[i] = "w[" + std::to_string(i) + "]";
  for (int i = 0; i < lay.num_llp_variables; ++i)
    names[lay.x_offset() + i] = llp.VariableName(i);
  for (int i = 0; i < lay.num_llp_constraints; ++i)
    names[lay.lambda_offset() + i] = "lambda " + llp.ConstraintName(i);
  auto& rows = kkt->constraint_names();
  rows.resize(lay.num_constraints());
  for (int i = 0; i < lay.num_llp_variables; ++i)
    rows[lay.stationarity_row() + i] = "stationarity " + llp.VariableName(i);
  for (int i = 0; i < lay.num_llp_constraints; ++i)
    rows[lay.constraint_row() + i] = llp.ConstraintName(i);
  for (const KktLayout::Pair& p : lay.pairs) {
    const bool row = p.side == KktLayout::Pair::kRowLower || p.side == KktLayout::Pair::kRowUpper;
    const std::string what = row ? llp.ConstraintName(p.index) : llp.VariableName(p.index);
    const char* side = (p.side == KktLayout::Pair::kRowLower ||
                        p.side == KktLayout::Pair::kVariableLower) ? "lower" : "upper";
    rows[p.row] = std::string("complementarity ") + side + " " + what;
    if (!row) names[p.multiplier] = std::string("zeta ") + side + " " + what;
  }
  rows[lay.simplex_row()] = "simplex";
  for (int i = 0; i < extra_variables; ++i)
    names[lay.extra_offset() + i] = "upper[" + std::to_string(i) + "]";
  for (int i = 0; i < extra_constraints; ++i)
    rows[lay.extra_row() + i] = "upper[" + std::to_string(i) + "]";
  if (layout) *layout = lay;
  return kkt;
}

void SetComplementarityRelaxation(BlockNlp* kkt, const KktLayout& layout, double tau) {
  if (!(tau >= 0.0)) throw std::invalid_argument("complementarity relaxation must be >= 0");
  for (const KktLayout::Pair& p : layout.pairs) kkt->g_upper()[p.row] = tau;
}

void InitBoundMultipliers(BlockNlp* kkt, const KktLayout& layout,
                          const std::vector<double>& z_lower,
                          const std::vector<double>& z_upper) {
  for (const KktLayout::Pair& p : layout.pairs) {
    if (p.side == KktLayout::Pair::kVariableLower)
      kkt->x0()[p.multiplier] = z_lower.empty() ? 0.0 : z_lower[p.index];
    else if (p.side == KktLayout::Pair::kVariableUpper)
      kkt->x0()[p.multiplier] = z_upper.empty() ? 0.0 : z_upper[p.index];
  }
}

ComplementarityState InspectComplementarity(BlockNlp& kkt, const KktLayout& layout,
                                            const double* x, double gap_tol, double mult_tol) {
  ComplementarityState s;
  if (layout.pairs.empty()) return s;
  std::vector<double> g(kkt.num_constraints());
  kkt.Constraints(x, g.data());
  for (int i = 0; i < layout.num_complementarity(); ++i) {
    const KktLayout::Pair& p = layout.pairs[i];
    double gap = 0.0;
    switch (p.side) {
      case KktLayout::Pair::kRowLower: gap = g[layout.constraint_row() + p.index] - p.bound; break;
      case KktLayout::Pair::kRowUpper: gap = p.bound - g[layout.constraint_row() + p.index]; break;
      case KktLayout::Pair::kVariableLower: gap = x[layout.x_offset() + p.index] - p.bound; break;
      case KktLayout::Pair::kVariableUpper: gap = p.bound - x[layout.x_offset() + p.index]; break;
    }
    const double mult = std::abs(x[p.multiplier]);
    s.max_product = std::max(s.max_product, mult * std::max(gap, 0.0));
    if (gap > gap_tol) continue;
    ++s.active;
    s.active_pairs.push_back(i);
    if (mult <= mult_tol) {
      ++s.biactive;
      s.biactive_pairs.push_back(i);
    } else {
      ++s.strictly_active;
    }
  }
  return s;
}

}  // namespace invoc::core
