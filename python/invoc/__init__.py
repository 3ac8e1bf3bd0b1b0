"""invoc: inverse optimal control of human reaching motions, from Python.

The use cases of the C++ library (pipeline/) as functions that return result objects with numpy
arrays and a write(folder) that writes the same files as the command line. See docs/python.md.

    import invoc
    r = invoc.identify("examples/identify-planar.yaml")
    r.weights, r.rmsd_mm, r.motion.hand      # (terms,), float, (N, 3)
    r.write("results/identify-planar")       # result.json, trajectory.csv, paths.svg, ...
"""

from ._invoc import (  # noqa: F401
    ClusterResult,
    IdentifyResult,
    InputError,
    KitchenPipelineResult,
    Model,
    Motion,
    Problem,
    Recording,
    SolveResult,
    SparsityResult,
    SweepResult,
    SynthesizeResult,
    TransferResult,
    cluster,
    identify,
    kitchen_pipeline,
    load_problem,
    method_names,
    problem_from_dict,
    solve,
    sparsity,
    sweep,
    synthesize,
    transfer,
)

__all__ = [
    "ClusterResult", "IdentifyResult", "InputError", "KitchenPipelineResult", "Model", "Motion",
    "Problem", "Recording", "SolveResult", "SparsityResult", "SweepResult", "SynthesizeResult",
    "TransferResult", "cluster", "identify", "kitchen_pipeline", "load_problem", "method_names",
    "problem_from_dict", "solve", "sparsity", "sweep", "synthesize", "transfer",
]
