"""Run a sweep (identification from many initial weights) and plot the weights it finds.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_weights.py [OUT_FOLDER]

Sweeps examples/identify-planar.yaml (exact data of weights 0.5, 0.3, 0.2) from 10 random starts
on the simplex with 2 worker processes, prints the distinct solutions and writes
OUT_FOLDER/sweep_weights.png (final against initial weight, one panel per term) and the files of
`invoc sweep` into OUT_FOLDER/sweep/.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import invoc  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/python-sweep-weights")
out.mkdir(parents=True, exist_ok=True)

runs = []
result = invoc.sweep(here.parent / "identify-planar.yaml", inits=10, init="random", seed=1,
                     workers=2, progress=lambda e: e["kind"] == "run" and runs.append(e["status"]))
print(f"{result.status}: {result.message}")
for i, s in enumerate(result.solutions):
    weights = ", ".join(f"{n} {w:.6f}" for n, w in zip(result.terms, s["weights"]))
    print(f"solution {i}: {weights}; D {s['objective']:.3g} mm^2, {len(s['runs'])} runs")
result.write(out / "sweep")

fig, axes = plt.subplots(1, len(result.terms), figsize=(4 * len(result.terms), 4))
solved = np.array([s == "solved" for s in result.run_status])
for ax, j, term in zip(axes, range(len(result.terms)), result.terms):
    ax.plot([0, 1], [0, 1], "--", color="grey", lw=1, label="final = initial")
    ax.plot(result.initial_weights[solved, j], result.final_weights[solved, j], "o",
            label="solved")
    if (~solved).any():
        ax.plot(result.initial_weights[~solved, j], result.final_weights[~solved, j], "x",
                color="red", label="not solved")
    ax.set(xlabel="initial weight", ylabel="final weight", title=term, xlim=(0, 1), ylim=(0, 1))
    ax.legend()
fig.suptitle(f"sweep of identify-planar.yaml: {result.message}")
fig.tight_layout()
fig.savefig(out / "sweep_weights.png", dpi=100)
print(f"wrote {out / 'sweep_weights.png'} ({len(runs)} run events)")
sys.exit(0 if result.succeeded == result.total else 1)
