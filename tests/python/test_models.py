"""invoc.Model: forward kinematics and inverse dynamics on numpy arrays."""

import numpy as np
import pytest

import invoc


def test_planar_forward_kinematics_closed_form():
    # Two links in the x-y plane, l1 = 0.31 m, l2 = 0.34 m (models/data/planar-2link.yaml):
    # hand = (l1 cos q1 + l2 cos(q1 + q2), l1 sin q1 + l2 sin(q1 + q2), 0).
    m = invoc.Model("planar-2link")
    assert m.dof == 2 and "hand" in m.points
    q = np.array([[0.0, 0.0], [0.3, 1.9], [np.pi / 2, -np.pi / 2]])
    hand = m.forward_kinematics(q)["hand"]
    l1, l2 = 0.31, 0.34
    expected = np.stack([l1 * np.cos(q[:, 0]) + l2 * np.cos(q.sum(1)),
                         l1 * np.sin(q[:, 0]) + l2 * np.sin(q.sum(1)),
                         np.zeros(3)], axis=1)
    np.testing.assert_allclose(hand, expected, rtol=0, atol=1e-12)
    # One sample: (dof,) in, (3,) out.
    assert m.forward_kinematics(q[1])["hand"].shape == (3,)


def test_inverse_dynamics_is_mass_matrix_times_acceleration_plus_bias():
    # ID comes from recursive Newton-Euler, M from the body Jacobians (models/dynamics.h): two
    # independent computations, so ID(q, qd, qdd) - ID(q, qd, 0) = M(q) qdd checks both.
    m = invoc.Model("human-arm")
    rng = np.random.default_rng(7)
    q = rng.uniform(-0.5, 0.5, (4, m.dof))
    qd = rng.uniform(-1, 1, (4, m.dof))
    qdd = rng.uniform(-2, 2, (4, m.dof))
    tau = m.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (4, m.dof)
    bias = m.inverse_dynamics(q, qd, np.zeros_like(qdd))
    for k in range(4):
        np.testing.assert_allclose(tau[k] - bias[k], m.mass_matrix(q[k]) @ qdd[k],
                                   rtol=1e-10, atol=1e-12)
    M = m.mass_matrix(q[0])
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_bad_shapes():
    m = invoc.Model("planar-2link")
    with pytest.raises(ValueError):
        m.forward_kinematics(np.zeros((3, 5)))
    with pytest.raises(ValueError):
        m.inverse_dynamics(np.zeros(2), np.zeros(2), np.zeros((1, 2)))
    with pytest.raises(invoc.InputError):
        invoc.Model("no-such-arm")


def test_model_of_a_problem(examples):
    m = invoc.Model.of(examples / "reach-minjerk.yaml")
    r = invoc.solve(examples / "reach-minjerk.yaml")
    assert m.joint_names == r.joint_names
    # The solved motion's torques are the model's inverse dynamics of its q, qd, qdd (N m).
    motion = r.motion
    np.testing.assert_allclose(m.inverse_dynamics(motion.q, motion.qd, motion.qdd), motion.tau,
                               rtol=1e-9, atol=1e-9)
