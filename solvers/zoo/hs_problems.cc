#include "solvers/zoo/hs_problems.h"

#include <cmath>
#include <stdexcept>

namespace invoc::solvers::zoo {
namespace {

using core::Expr;
using core::ExprVector;
using core::kInf;

/// HS071: min x₁x₄(x₁+x₂+x₃) + x₃ s.t. x₁x₂x₃x₄ ≥ 25, Σxᵢ² = 40, 1 ≤ x ≤ 5.
ZooProblem Hs071() {
  ZooProblem p;
  p.name = "hs071";
  p.description = "min x1 x4 (x1+x2+x3) + x3  s.t. x1 x2 x3 x4 >= 25, sum x^2 = 40, 1 <= x <= 5";
  const ExprVector x = Expr::Symbols("x", 4);
  p.spec.x = x;
  p.spec.x_lower = {1, 1, 1, 1};
  p.spec.x_upper = {5, 5, 5, 5};
  p.spec.x0 = {1, 5, 5, 1};
  p.spec.objective = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  p.spec.constraints = {x[0] * x[1] * x[2] * x[3],
                        square(x[0]) + square(x[1]) + square(x[2]) + square(x[3])};
  p.spec.g_lower = {25, 40};
  p.spec.g_upper = {kInf, 40};
  p.f_star = 17.0140173;
  p.x_star = {1.0, 4.74299963, 3.82114998, 1.37940829};
  p.published_accuracy = 1e-7;
  return p;
}

/// HS035: a convex quadratic with one linear inequality and x ≥ 0; x* = (4/3, 7/9, 4/9).
ZooProblem Hs035() {
  ZooProblem p;
  p.name = "hs035";
  p.description =
      "min 9 - 8x1 - 6x2 - 4x3 + 2x1^2 + 2x2^2 + x3^2 + 2x1x2 + 2x1x3  s.t. x1 + x2 + 2x3 <= 3, "
      "x >= 0";
  const ExprVector x = Expr::Symbols("x", 3);
  p.spec.x = x;
  p.spec.x_lower = {0, 0, 0};
  p.spec.x_upper = {kInf, kInf, kInf};
  p.spec.x0 = {0.5, 0.5, 0.5};
  p.spec.objective = 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * square(x[0]) +
                     2.0 * square(x[1]) + square(x[2]) + 2.0 * x[0] * x[1] + 2.0 * x[0] * x[2];
  p.spec.constraints = {3.0 - x[0] - x[1] - 2.0 * x[2]};
  p.spec.g_lower = {0};
  p.spec.g_upper = {kInf};
  p.f_star = 1.0 / 9.0;
  p.x_star = {4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0};
  p.published_accuracy = 1e-12;  // exact fractions
  return p;
}

/// HS040: min −x₁x₂x₃x₄ s.t. x₁³ + x₂² = 1, x₁²x₄ = x₃, x₄² = x₂;
/// x* = (2^(−1/3), 2^(−1/2), 2^(−11/12), 2^(−1/4)), f* = −1/4.
ZooProblem Hs040() {
  ZooProblem p;
  p.name = "hs040";
  p.description = "min -x1 x2 x3 x4  s.t. x1^3 + x2^2 = 1, x1^2 x4 = x3, x4^2 = x2";
  const ExprVector x = Expr::Symbols("x", 4);
  p.spec.x = x;
  p.spec.x0 = {0.8, 0.8, 0.8, 0.8};
  p.spec.objective = -(x[0] * x[1] * x[2] * x[3]);
  p.spec.constraints = {pow(x[0], 3.0) + square(x[1]) - 1.0, square(x[0]) * x[3] - x[2],
                        square(x[3]) - x[1]};
  p.f_star = -0.25;
  p.x_star = {std::pow(2.0, -1.0 / 3.0), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12.0),
              std::pow(2.0, -0.25)};
  p.published_accuracy = 1e-12;  // closed form
  return p;
}

/// Rosenbrock's banana valley, unconstrained: min 100(x₂ − x₁²)² + (1 − x₁)², x* = (1, 1).
ZooProblem Rosenbrock() {
  ZooProblem p;
  p.name = "rosenbrock";
  p.description = "min 100 (x2 - x1^2)^2 + (1 - x1)^2, unconstrained";
  const ExprVector x = Expr::Symbols("x", 2);
  p.spec.x = x;
  p.spec.x0 = {-1.2, 1.0};
  p.spec.objective = 100.0 * square(x[1] - square(x[0])) + square(1.0 - x[0]);
  p.f_star = 0.0;
  p.x_star = {1.0, 1.0};
  p.published_accuracy = 1e-12;
  return p;
}

/// HS006: min (1 − x₁)² s.t. 10(x₂ − x₁²) = 0; x* = (1, 1), f* = 0.
ZooProblem Hs006() {
  ZooProblem p;
  p.name = "hs006";
  p.description = "min (1 - x1)^2  s.t. 10 (x2 - x1^2) = 0";
  const ExprVector x = Expr::Symbols("x", 2);
  p.spec.x = x;
  p.spec.x0 = {-1.2, 1.0};
  p.spec.objective = square(1.0 - x[0]);
  p.spec.constraints = {10.0 * (x[1] - square(x[0]))};
  p.f_star = 0.0;
  p.x_star = {1.0, 1.0};
  p.published_accuracy = 1e-12;
  return p;
}

/// HS021: min 0.01x₁² + x₂² − 100 s.t. 10x₁ − x₂ ≥ 10, 2 ≤ x₁ ≤ 50, −50 ≤ x₂ ≤ 50;
/// x* = (2, 0), f* = −99.96 (an active bound). The start (−1, −1) violates the bounds.
ZooProblem Hs021() {
  ZooProblem p;
  p.name = "hs021";
  p.description =
      "min 0.01 x1^2 + x2^2 - 100  s.t. 10 x1 - x2 >= 10, 2 <= x1 <= 50, "
      "-50 <= x2 <= 50";
  const ExprVector x = Expr::Symbols("x", 2);
  p.spec.x = x;
  p.spec.x_lower = {2, -50};
  p.spec.x_upper = {50, 50};
  p.spec.x0 = {-1, -1};
  p.spec.objective = 0.01 * square(x[0]) + square(x[1]) - 100.0;
  p.spec.constraints = {10.0 * x[0] - x[1] - 10.0};
  p.spec.g_lower = {0};
  p.spec.g_upper = {kInf};
  p.f_star = -99.96;
  p.x_star = {2.0, 0.0};
  p.published_accuracy = 1e-12;
  return p;
}

/// HS039: min −x₁ s.t. x₂ − x₁³ − x₃² = 0, x₁² − x₂ − x₄² = 0; x* = (1, 1, 0, 0), f* = −1.
ZooProblem Hs039() {
  ZooProblem p;
  p.name = "hs039";
  p.description = "min -x1  s.t. x2 - x1^3 - x3^2 = 0, x1^2 - x2 - x4^2 = 0";
  const ExprVector x = Expr::Symbols("x", 4);
  p.spec.x = x;
  p.spec.x0 = {2, 2, 2, 2};
  p.spec.objective = -x[0];
  p.spec.constraints = {x[1] - pow(x[0], 3.0) - square(x[2]), square(x[0]) - x[1] - square(x[3])};
  p.f_star = -1.0;
  p.x_star = {1.0, 1.0, 0.0, 0.0};
  p.published_accuracy = 1e-12;
  return p;
}

/// HS076: a convex quadratic with three linear inequalities and x ≥ 0;
/// x* = (3/11, 23/11, 0, 6/11), f* = −103/22 ≈ −4.681818181.
ZooProblem Hs076() {
  ZooProblem p;
  p.name = "hs076";
  p.description =
      "min x1^2 + x2^2/2 + x3^2 + x4^2/2 - x1x3 + x3x4 - x1 - 3x2 + x3 - x4  "
      "s.t. three linear inequalities, x >= 0";
  const ExprVector x = Expr::Symbols("x", 4);
  p.spec.x = x;
  p.spec.x_lower = {0, 0, 0, 0};
  p.spec.x_upper = {kInf, kInf, kInf, kInf};
  p.spec.x0 = {0.5, 0.5, 0.5, 0.5};
  p.spec.objective = square(x[0]) + 0.5 * square(x[1]) + square(x[2]) + 0.5 * square(x[3]) -
                     x[0] * x[2] + x[2] * x[3] - x[0] - 3.0 * x[1] + x[2] - x[3];
  p.spec.constraints = {5.0 - x[0] - 2.0 * x[1] - x[2] - x[3],
                        4.0 - 3.0 * x[0] - x[1] - 2.0 * x[2] + x[3], x[1] + 4.0 * x[2] - 1.5};
  p.spec.g_lower = {0, 0, 0};
  p.spec.g_upper = {kInf, kInf, kInf};
  p.f_star = -103.0 / 22.0;
  p.x_star = {3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0};
  p.published_accuracy = 1e-12;
  return p;
}

}  // namespace

std::vector<ZooProblem> HockSchittkowskiProblems() {
  return {Hs071(), Hs035(), Hs040(), Rosenbrock(), Hs006(), Hs021(), Hs039(), Hs076()};
}

ZooProblem HockSchittkowskiProblem(const std::string& name) {
  for (ZooProblem& p : HockSchittkowskiProblems())
    if (p.name == name) return p;
  throw std::invalid_argument("unknown zoo problem '" + name + "'");
}

}  // namespace invoc::solvers::zoo
