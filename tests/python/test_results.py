"""A result's arrays have the documented shapes and units (docs/python.md)."""

import numpy as np
import pytest

import invoc


@pytest.fixture(scope="module")
def planar(examples):
    return invoc.solve(examples / "planar-reach.yaml")


def test_motion_shapes(planar):
    m = planar.motion
    # 50 trapezoidal intervals: 51 nodes; the planar arm has 2 joints.
    assert m.time.shape == (51,)
    assert m.q.shape == (51, 2)
    assert m.hand.shape == (51, 3)
    assert m.joint_names == planar.joint_names and len(m) == 51
    assert m.time.dtype == np.float64
    # Time from 0 to the file's duration (1 s), the nodes equally spaced.
    np.testing.assert_allclose(m.time, np.linspace(0.0, 1.0, 51), rtol=0, atol=1e-14)
    # The end postures are the task's (rad).
    np.testing.assert_allclose(m.q[0], [0.3, 1.9], atol=1e-9)
    np.testing.assert_allclose(m.q[-1], [0.9, 1.2], atol=1e-9)
    assert set(m.points) >= {"hand"}


def test_hand_path_is_the_models_forward_kinematics(planar):
    # Independent of the solve: the model's compiled FK of the solved joint angles (m).
    model = invoc.Model("planar-2link")
    fk = model.forward_kinematics(planar.motion.q)
    np.testing.assert_allclose(fk["hand"], planar.motion.hand, rtol=0, atol=1e-12)


def test_solve_attributes(planar):
    assert planar.terms == ["hand_jerk", "joint_jerk", "torque_change"]
    assert planar.weights.shape == (3,) and planar.weights.sum() == pytest.approx(1.0)
    assert planar.term_values.shape == (3,)
    assert planar.start_q.shape == planar.goal_q.shape == (2,)
    assert planar.stopped_by is None
    # The objective is the weighted sum of the normalised term values (no regularisation).
    assert planar.objective == pytest.approx(float(planar.weights @ planar.term_values), rel=1e-9)
    assert planar.report["nlp"]["variables"] > 0


def test_identify_shapes(examples):
    r = invoc.identify(examples / "identify-planar.yaml")
    k = len(r.terms)
    assert r.weights.shape == r.initial_weights.shape == r.single_term_rmsd_mm.shape == (k,)
    assert r.initial_weights == pytest.approx([1 / 3] * 3)  # initial_weights: equal
    assert r.recording.hand.shape == (len(r.recording), 3)
    assert r.motion.hand.shape == (len(r.motion), 3)
    ident = r.identifiability
    assert ident["weak_direction"].shape == (k,)
    assert ident["weak_direction"].sum() == pytest.approx(0.0, abs=1e-9)  # on the simplex
    assert ident["cosines"].shape == (k, k)


def test_cluster_shapes(examples, tmp_path):
    r = invoc.cluster(examples.parent / "data" / "synthetic-kitchen" / "cluster.yaml")
    n = len(r.names)
    assert r.distances.shape == (n, n)
    np.testing.assert_array_equal(r.distances, r.distances.T)
    np.testing.assert_array_equal(np.diag(r.distances), 0.0)
    assert len(r.labels) == n and sum(r.sizes) == n and len(r.representatives) == r.k
    r.write(tmp_path)
    assert (tmp_path / "clusters.csv").read_text().count("\n") == n + 1


def test_sparsity_cases(examples):
    cases = [(10, "trapezoidal"), (20, "trapezoidal"), (30, "trapezoidal")]
    r = invoc.sparsity(examples / "identify-planar.yaml", cases=cases, orderings=False)
    assert [c["intervals"] for c in r.cases] == [10, 20, 30]
    # A node-structured transcription: every interval adds the same variables and constraints,
    # so the sizes are affine in the number of intervals.
    for problem in ("forward", "kkt"):
        for key in ("variables", "constraints"):
            v = [c[problem][key] for c in r.cases]
            assert v[2] - v[1] == v[1] - v[0] > 0, (problem, key, v)


def test_resample_matches_the_nodes_and_refuses_a_bad_step(planar):
    # 1 s at 5 ms: 201 samples; every 4th is a node (20 ms spacing), where the interpolant is
    # the node's value.
    u = planar.motion.resample(0.005)
    assert u.time.shape == (201,) and u.q.shape == (201, 2) and u.qd.shape == (201, 2)
    np.testing.assert_allclose(u.q[::4], planar.motion.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(u.hand[::4], planar.motion.hand, rtol=0, atol=1e-12)
    with pytest.raises(ValueError):
        planar.motion.resample(0.0)


def test_identify_uncertainty_and_bootstrap(examples):
    r = invoc.identify(examples / "identify-planar.yaml", bootstrap=3, bootstrap_workers=2)
    assert r.weight_uncertainty["status"] == "ok"
    b = r.weight_bootstrap
    assert b["replicas"] == 3 and b["converged"] == 3 and b["jobs"] == 2
    assert r.bootstrap_weights.shape == (3, len(r.terms))
    # Each replica's weights are on the simplex.
    np.testing.assert_allclose(r.bootstrap_weights.sum(axis=1), 1.0, atol=1e-9)
    assert invoc.identify(examples / "identify-planar.yaml").weight_bootstrap is None
