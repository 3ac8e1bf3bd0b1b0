// The initial guess of a problem file (`initial_guess: FILE`, or the CLI's --warm-start RESULT;
// docs/dsl.md, "Initial guesses"), read for one lower-level problem. MakeReachingSpec calls it
// for the file's key; `invoc identify --warm-start` for the identification's lower level, whose
// start, goal and duration come from the recording.
#ifndef INVOC_DSL_INITIAL_GUESS_H_
#define INVOC_DSL_INITIAL_GUESS_H_

#include <memory>

#include "dsl/problem_spec.h"
#include "formulation/reaching_problem.h"

namespace invoc::dsl {

/// spec.initial_guess read (a folder: its trajectory.csv) for the model and grid of `r`, its
/// times checked against [0, r.duration]. Throws InputError at spec.initial_guess_where (or, at
/// line 0, naming spec.initial_guess_from) with the data file's FILE:LINE inside.
std::shared_ptr<const formulation::Motion> LoadInitialGuess(const ProblemSpec& spec,
                                                            const formulation::ReachingSpec& r);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_INITIAL_GUESS_H_
