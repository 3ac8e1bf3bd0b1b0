"""Identify the cost weights of a recording made in numpy, and plot recorded vs identified paths.

The recording is Flash and Hogan's minimum-jerk reach: a straight hand path with a bell-shaped
speed, p(t) = p0 + (p1 - p0) (10 s^3 - 15 s^4 + 6 s^5), s = t / T, between two hand positions of
the planar 2-link arm (found with invoc.Model's forward kinematics). Of hand jerk, joint jerk and
torque change, the identification should put (nearly) all the weight on hand jerk.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/identify_numpy.py [OUT_FOLDER]

Writes OUT_FOLDER/identify_numpy.png and the files of `invoc identify` into OUT_FOLDER/identify/.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import invoc  # noqa: E402

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/python-identify-numpy")
out.mkdir(parents=True, exist_ok=True)

# The recording: 51 samples over 1 s, between the hands of two postures (rad).
arm = invoc.Model("planar-2link")
p0 = arm.forward_kinematics([0.3, 1.9])["hand"]
p1 = arm.forward_kinematics([0.9, 1.2])["hand"]
t = np.linspace(0.0, 1.0, 51)
s = t / t[-1]
hand = p0 + np.outer(10 * s**3 - 15 * s**4 + 6 * s**5, p1 - p0)
recording = invoc.Recording(t, hand)

# The identify problem as a dict with the keys of a problem file (no `source:`: the recording
# is passed instead). Term scales as in examples/identify-planar.yaml.
problem = {
    "model": "planar-2link",
    "discretization": {"intervals": 50, "scheme": "trapezoidal"},
    "costs": {
        "hand_jerk": {"reference": 25.0},
        "joint_jerk": {"reference": 666.666666666666667},
        "torque_change": {"reference": 11.9047619047619048},
    },
    "regularization": 0,
    "identify": {"method": "kkt", "distance": "time", "initial_weights": "equal", "smoothing": 0},
    "solver": {"ipopt": {"tol": 1.0e-10}},
}
result = invoc.identify(problem, recording=recording)
print(f"status {result.status}")
for term, w in zip(result.terms, result.weights):
    print(f"{term} {w:.6f}")
print(f"RMSD {result.rmsd_mm:.4g} mm")
result.write(out / "identify")

fig, (ax_path, ax_speed) = plt.subplots(1, 2, figsize=(10, 4))
ax_path.plot(hand[:, 0], hand[:, 1], "o", ms=3, label="recorded (numpy)")
ax_path.plot(result.motion.hand[:, 0], result.motion.hand[:, 1], "-", label="identified")
ax_path.set(xlabel="x (m)", ylabel="y (m)", title="hand path", aspect="equal")
ax_path.legend()
speed = lambda path, time: np.linalg.norm(np.gradient(path, time, axis=0), axis=1)  # noqa: E731
ax_speed.plot(t, speed(hand, t), "o", ms=3, label="recorded")
ax_speed.plot(result.motion.time, speed(result.motion.hand, result.motion.time), "-",
              label="identified")
ax_speed.set(xlabel="t (s)", ylabel="hand speed (m/s)", title="speed")
ax_speed.legend()
weights = ", ".join(f"{n} {w:.3f}" for n, w in zip(result.terms, result.weights))
fig.suptitle(f"identified weights: {weights}; RMSD {result.rmsd_mm:.3g} mm")
fig.tight_layout()
fig.savefig(out / "identify_numpy.png", dpi=100)
print(f"wrote {out / 'identify_numpy.png'}")
sys.exit(0 if result.converged else 1)
