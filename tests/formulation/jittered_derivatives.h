// Test helper: an NLP's exact derivatives against central differences (core/derivative_check.h)
// at its initial guess jittered by a uniform perturbation — off the guess's structure (zero
// velocities at the ends, equal multipliers), so that no term's derivative vanishes by chance.
#ifndef INVOC_TESTS_FORMULATION_JITTERED_DERIVATIVES_H_
#define INVOC_TESTS_FORMULATION_JITTERED_DERIVATIVES_H_

#include <random>
#include <vector>

#include "core/derivative_check.h"
#include "core/nlp.h"

namespace invoc::testing {

/// CheckDerivatives at x0 + U(−amplitude, amplitude) per variable (seeded: reproducible).
inline core::DerivativeCheckReport CheckJitteredDerivatives(core::Nlp& nlp, unsigned seed = 7,
                                                            double amplitude = 0.05) {
  std::vector<double> x(nlp.num_variables());
  nlp.InitialGuess(x.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
  for (double& v : x) v += jitter(rng);
  return core::CheckDerivatives(nlp, x.data());
}

}  // namespace invoc::testing

#endif  // INVOC_TESTS_FORMULATION_JITTERED_DERIVATIVES_H_
