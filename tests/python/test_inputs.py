"""Problems from files and dicts go through the same loader: the same schema, the same located
errors (invoc.InputError with file, line, column, message)."""

import subprocess

import numpy as np
import pytest

import invoc
from invoc import _yaml

from conftest import CLI

PLANAR = {
    "model": "planar-2link",
    "discretization": {"intervals": 50, "scheme": "trapezoidal", "duration": 1.0},
    "task": {"start": {"q": [0.3, 1.9]}, "goal": {"q": [0.9, 1.2]}},
    "costs": {
        "hand_jerk": {"weight": 0.5, "reference": 25.0},
        "joint_jerk": {"weight": 0.3, "reference": 666.666666666666667},
        "torque_change": {"weight": 0.2, "reference": 11.9047619047619048},
    },
    "regularization": 0,
    "bounds": {"joints": False, "velocities": False},
    "solver": {"ipopt": {"tol": 1.0e-8}},
}


def test_dict_is_the_file(examples):
    # PLANAR is examples/planar-reach.yaml key for key: the same motion.
    from_dict = invoc.solve(PLANAR)
    from_file = invoc.solve(examples / "planar-reach.yaml")
    assert from_dict.iterations == from_file.iterations
    assert from_dict.objective == pytest.approx(from_file.objective, rel=1e-12)
    np.testing.assert_allclose(from_dict.motion.q, from_file.motion.q, rtol=0, atol=1e-12)


def test_problem_object():
    p = invoc.problem_from_dict(PLANAR)
    assert p.file == "<dict>"
    assert p.terms == ["hand_jerk", "joint_jerk", "torque_change"]
    assert p.weights == pytest.approx([0.5, 0.3, 0.2])
    assert p.yaml.splitlines()[0] == 'model: "planar-2link"'
    assert invoc.solve(p).solved


def test_unknown_key_in_a_file_is_located(tmp_path):
    text = (tmp_path / "x.yaml")
    lines = ["model: planar-2link",
             "discretization: { intervals: 10, duration: 1.0 }",
             "task: { start: { q: [0.3, 1.9] }, goal: { q: [0.9, 1.2] } }",
             "costs:",
             "  hand_jerk: {}",
             "  regularisation: 0"]           # line 6, column 3: not a cost term
    text.write_text("\n".join(lines) + "\n")
    with pytest.raises(invoc.InputError) as info:
        invoc.load_problem(text)
    e = info.value
    assert (e.file, e.line, e.column) == (str(text), 6, 3)
    assert "regularisation" in e.message
    assert (e.code, e.key) == ("unknown-name", "costs.regularisation")
    assert str(e) == f"{text}:6:3: {e.message}"
    # The command line reports the same error, word for word.
    proc = subprocess.run([str(CLI), "validate", str(text)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert str(e) in proc.stderr


def test_unknown_key_in_a_dict_is_located_in_its_yaml():
    bad = dict(PLANAR, discretisation={"intervals": 10})
    expected_line = _yaml.dump(bad).splitlines().index("discretisation:") + 1
    with pytest.raises(invoc.InputError) as info:
        invoc.solve(bad)
    e = info.value
    assert e.file == "<dict>"
    assert (e.line, e.column) == (expected_line, 1)
    assert "did you mean 'discretization'" in e.message
    assert (e.code, e.key) == ("unknown-key", "discretisation")


def test_wrong_type_in_a_dict():
    bad = dict(PLANAR, discretization={"intervals": "many", "duration": 1.0})
    with pytest.raises(invoc.InputError) as info:
        invoc.problem_from_dict(bad)
    assert info.value.line == _yaml.dump(bad).splitlines().index("discretization:") + 2
    assert (info.value.code, info.value.key) == ("bad-type", "discretization.intervals")
    assert isinstance(info.value, ValueError)


def test_unreachable_goal_is_located():
    # The planar arm's links are 0.31 m and 0.34 m (models/data/planar-2link.yaml): 2 m is out of reach.
    bad = dict(PLANAR, task={"start": {"q": [0.3, 1.9]}, "goal": {"hand": [2.0, 0.0, 0.0]}})
    with pytest.raises(invoc.InputError) as info:
        invoc.solve(bad)
    assert info.value.file == "<dict>" and info.value.line > 0
    assert "reach" in info.value.message
    assert (info.value.code, info.value.key) == ("build", "task.goal")


def test_missing_file():
    with pytest.raises(invoc.InputError) as info:
        invoc.load_problem("/nonexistent/problem.yaml")
    assert info.value.file == "/nonexistent/problem.yaml"


def test_recording_shapes_are_checked():
    with pytest.raises(ValueError, match="hand"):
        invoc.Recording(np.linspace(0, 1, 5), np.zeros((5, 2)))
    with pytest.raises(ValueError, match="rows"):
        invoc.Recording(np.linspace(0, 1, 5), np.zeros((4, 3)))
    r = invoc.Recording(np.linspace(0, 1, 5), np.zeros((5, 3)))
    assert len(r) == 5 and r.elbow is None and r.hand.shape == (5, 3)


def test_numpy_recording_as_the_source(examples):
    # data/planar-reach.csv is the solve of examples/planar-reach.yaml (weights 0.5, 0.3, 0.2):
    # its time and hand columns as numpy arrays in place of the file's `source:`. Start and goal
    # then come from inverse kinematics of the first and last hand positions instead of the
    # q columns: the end postures carry the inverse kinematics' error, and the weights move by
    # 2.3e-5 (measured) from the file's — the file's own ~1e-5 recovery (identify-planar.yaml).
    data = np.genfromtxt(examples.parent / "data" / "planar-reach.csv", delimiter=",", names=True)
    recording = invoc.Recording(data["t"], np.stack([data["hand_x"], data["hand_y"],
                                                     data["hand_z"]], axis=1))
    problem = {
        "model": "planar-2link",
        "discretization": {"intervals": 50, "scheme": "trapezoidal"},
        "costs": {"hand_jerk": {"reference": 25.0},
                  "joint_jerk": {"reference": 666.666666666666667},
                  "torque_change": {"reference": 11.9047619047619048}},
        "regularization": 0,
        "identify": {"method": "kkt", "distance": "time", "initial_weights": "equal",
                     "smoothing": 0},
        "solver": {"ipopt": {"tol": 1.0e-10}},
    }
    r = invoc.identify(problem, recording=recording)
    assert r.converged
    from_file = invoc.identify(examples / "identify-planar.yaml")
    np.testing.assert_allclose(r.weights, from_file.weights, atol=1e-4)
    np.testing.assert_allclose(r.weights, [0.5, 0.3, 0.2], atol=1e-4)
    np.testing.assert_allclose(r.recording.hand, recording.hand, rtol=0, atol=0)
    # Without a source and without a recording: a located error.
    with pytest.raises(invoc.InputError, match="source"):
        invoc.identify(problem)
