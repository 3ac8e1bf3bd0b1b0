#include "core/kkt.h"

#include <map>
#include <stdexcept>

namespace invoc::core {
namespace {

// The role of one output of an llp kind, shared by all its instances.
struct Role {
  bool constraint;
  int weight;  // weight index or kUnweighted
  bool operator==(const Role& o) const { return constraint == o.constraint && weight == o.weight; }
};

std::vector<Role> RolesOf(const BlockInstance& in) {
  std::vector<Role> roles;
  for (std::size_t o = 0; o < in.rows.size(); ++o)
    roles.push_back({in.rows[o] >= 0, in.weight_index.empty() ? BlockInstance::kUnweighted
                                                              : in.weight_index[o]});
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
  auto kkt = std::make_shared<BlockNlp>(lay.num_variables(), lay.num_constraints());

  for (int k = 0; k < llp.num_kinds(); ++k) {
    if (llp.num_instances(k) == 0) continue;
    const BlockKind& kind = llp.kind(k);
    const std::vector<Role> roles = RolesOf(llp.instance(k, 0));
    for (int i = 1; i < llp.num_instances(k); ++i)
      if (!(RolesOf(llp.instance(k, i)) == roles))
        throw std::invalid_argument("KKT reformulation: instances of block '" + kind.name() +
                                    "' differ in the roles of their outputs");

    // Local symbols of K': the weights this kind uses, the multipliers of its constraint
    // outputs, and one coefficient parameter per output.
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
    ExprVector vars = kind.vars();
    for (int w : used_weights) vars.push_back(weight_symbol.at(w));
    vars.insert(vars.end(), lambda.begin(), lambda.end());
    ExprVector params = kind.params();
    params.insert(params.end(), coef.begin(), coef.end());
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
      for (int v : in.vars) out.rows.push_back(lay.stationarity_row() + v);
      for (int o = 0; o < kind.num_outputs(); ++o)
        if (roles[o].constraint) out.rows.push_back(lay.constraint_row() + in.rows[o]);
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

  for (int i = 0; i < lay.num_weights; ++i) {
    kkt->x_lower()[lay.weight_offset() + i] = 0.0;
    kkt->x_upper()[lay.weight_offset() + i] = 1.0;
  }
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
  rows[lay.simplex_row()] = "simplex";
  for (int i = 0; i < extra_variables; ++i)
    names[lay.extra_offset() + i] = "upper[" + std::to_string(i) + "]";
  for (int i = 0; i < extra_constraints; ++i)
    rows[lay.extra_row() + i] = "upper[" + std::to_string(i) + "]";
  if (layout) *layout = lay;
  return kkt;
}

}  // namespace invoc::core
