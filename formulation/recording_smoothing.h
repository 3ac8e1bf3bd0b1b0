// Smoothing a recorded reach before it is compared with computed motions (docs/method.md,
// "Noisy recordings").
//
// Each coordinate of the hand (and elbow) is fitted, by least squares over the samples, with a
// polynomial in the normalised time s = (t − t₀)/(t_end − t₀) ∈ [0, 1],
//
//   p(s) = Σ_{j=0..d} c_j T_j(2s − 1)        (Chebyshev basis: well conditioned for d ≤ 20),
//
// optionally subject to p′(0) = p″(0) = p′(1) = p″(1) = 0 — the lower level's own boundary
// conditions (q̇ = q̈ = 0 at start and goal), which pin the fit down where an unconstrained
// polynomial is worst determined (the ends) — and the recording is replaced by the fit at its
// own sample times. The recording's rest samples (Recording::hand_before/after) enter as further
// rows p(0) = y and p(1) = y: start and goal are then estimated from the still frames around the
// motion too, not from its first and last samples alone. The constrained problem min ‖A c − y‖² s.t. C c = 0 is solved in the null
// space of C: c = Z (A Z)⁺ y, Z an orthonormal basis of ker C (QR of Cᵀ).
//
// Why: white tracker noise of σ per axis makes every chord of the recorded path longer (by the
// mean length of a 3-D difference of two noise samples, 2√(2/π)·√2 σ ≈ 2.3σ, where the hand is
// still), so the path distance's arc-length parametrisation is distorted, most at the slow ends;
// and single noisy end frames would give the start and goal postures.
// With p = d − 3 free coefficients per axis (rest ends) over n samples the fit keeps ≈ σ√(p/n)
// of the noise, smoothly.
#ifndef INVOC_FORMULATION_RECORDING_SMOOTHING_H_
#define INVOC_FORMULATION_RECORDING_SMOOTHING_H_

#include "formulation/identify_problem.h"

namespace invoc::formulation {

struct SmoothingOptions {
  int degree = 0;          ///< d; 0: no smoothing
  bool rest_ends = true;   ///< zero first and second derivatives at both ends
};

struct SmoothingReport {
  int degree = 0;            ///< the degree used (clipped to the samples available)
  double residual_mm = 0.0;  ///< RMS per coordinate of recording − fit (hand): ≈ the noise σ
};

/// The smoothed recording (same times). Unchanged when options.degree == 0. Throws
/// std::invalid_argument for fewer samples than free coefficients + 1 or non-increasing times.
Recording SmoothRecording(const Recording& r, const SmoothingOptions& options,
                          SmoothingReport* report = nullptr);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_RECORDING_SMOOTHING_H_
