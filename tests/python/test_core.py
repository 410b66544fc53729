"""subtask.Model and subtask.Controller against the C++ core (the `subtask model` command), the
physics they must obey (finite differences, energy), and bad input. Run by ctest as python_core."""
import json
import os
import subprocess

import numpy as np
import pytest

import subtask

SOURCE = os.environ["SUBTASK_SOURCE_DIR"]
URDF = os.path.join(SOURCE, "robots", "lwa4d.urdf")
CONFIG = os.path.join(SOURCE, "configs", "paper_sim3.json")  # manipulability, the paper's gains
CLI = os.path.join(os.environ["SUBTASK_BIN_DIR"], "subtask")
RNG = np.random.default_rng(7)


@pytest.fixture(scope="module")
def model():
    return subtask.Model(URDF)


def states(m, count=20):
    """Random joint states inside the limits, velocities within the velocity limits."""
    for _ in range(count):
        yield RNG.uniform(m.lower, m.upper) * 0.9, RNG.uniform(-1, 1, m.dof) * m.velocity_limits


def test_model_matches_the_cli_bit_for_bit(model):
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    out = subprocess.run([CLI, "model", URDF, "--q", ",".join(repr(v) for v in q)], check=True,
                         capture_output=True, text=True).stdout
    cli = json.loads(out)
    assert model.joint_names == cli["joints"]
    assert list(model.lower) == cli["lower"] and list(model.upper) == cli["upper"]
    assert list(model.velocity_limits) == cli["velocity"] and list(model.effort_limits) == cli["effort"]
    assert list(model.ee_position(q)) == cli["ee_position"]
    assert list(model.ee_rotation(q).ravel()) == cli["ee_rotation"]
    assert model.manipulability(q) == cli["manipulability"]


def test_jacobian_is_the_derivative_of_the_pose(model):
    h = 1e-6
    for q, _ in states(model):
        J = model.jacobian(q)
        assert J.shape == (6, model.dof)
        R = model.ee_rotation(q)
        for i in range(model.dof):
            dq = np.zeros(model.dof)
            dq[i] = h
            dp = (model.ee_position(q + dq) - model.ee_position(q - dq)) / (2 * h)
            dR = (model.ee_rotation(q + dq) - model.ee_rotation(q - dq)) / (2 * h)
            w = dR @ R.T  # skew(omega)
            np.testing.assert_allclose(J[:3, i], dp, atol=1e-8)
            np.testing.assert_allclose(J[3:, i], [w[2, 1], w[0, 2], w[1, 0]], atol=1e-8)


def test_jacobian_dot_is_the_time_derivative_of_the_jacobian(model):
    h = 1e-6
    for q, qd in states(model):
        fd = (model.jacobian(q + h * qd) - model.jacobian(q - h * qd)) / (2 * h)
        np.testing.assert_allclose(model.jacobian_dot(q, qd), fd, atol=1e-7)


def test_dynamics_obey_the_energy_identities(model):
    h = 1e-6
    for q, qd in states(model):
        M = model.mass_matrix(q)
        np.testing.assert_allclose(M, M.T, atol=1e-12)
        assert np.linalg.eigvalsh(M).min() > 0
        # qd^T (Mdot - 2 C) qd = 0: the power of C qd is half that of Mdot qd.
        Mdot = (model.mass_matrix(q + h * qd) - model.mass_matrix(q - h * qd)) / (2 * h)
        assert abs(qd @ Mdot @ qd - 2 * qd @ model.coriolis(q, qd)) < 1e-6 * (1 + abs(qd @ Mdot @ qd))
        # C(q, s qd) s qd is quadratic in the velocity.
        np.testing.assert_allclose(model.coriolis(q, 2 * qd), 4 * model.coriolis(q, qd), atol=1e-10)


def test_gravity_is_the_torque_that_holds_the_arm(model):
    # At rest on its own setpoint, with no subtask, the controller outputs G(q) alone.
    controller = subtask.Controller(model, subtask="none")
    for q, _ in states(model, 5):
        x = model.ee_position(q)
        tau, status = controller.update(q, np.zeros(model.dof), x, np.zeros(3), np.zeros(3))
        np.testing.assert_allclose(tau, model.gravity(q), atol=1e-9)
        assert np.abs(status["e"]).max() == 0.0 and not status["damped"]


def test_null_space_law_is_the_configs(model):
    # The keyword gives the controller a config's controller.null_space_law gives, to the bit;
    # the two laws differ while the arm moves.
    _, configured = subtask.Controller.from_config(CONFIG, {"controller.null_space_law": "exact"})
    exact = subtask.Controller(model, subtask="manipulability", null_space_law="exact")
    paper = subtask.Controller(model, subtask="manipulability")
    for q, qd in states(model, 5):
        x = model.ee_position(q)
        args = (q, qd, x + 0.01, np.full(3, 0.02), np.zeros(3))
        assert np.array_equal(exact.update(*args)[0], configured.update(*args)[0])
        assert np.abs(exact.update(*args)[0] - paper.update(*args)[0]).max() > 1e-9


def test_set_gain_reaches_every_gain_of_the_config(model):
    # Gain by gain, the controller a config with those values makes, to the bit; refusals name
    # the key and change nothing.
    sets = {"controller.subtask": "joint_limits", "controller.joint_limit_gain": 3, "controller.sigma_threshold": 0.3,
            "controller.lambda_max": 0.05, "controller.K_N": list(range(10, 80, 10))}
    config_model, configured = subtask.Controller.from_config(CONFIG, sets)
    controller = subtask.Controller(model, subtask="joint_limits")
    controller.set_gain("joint_limit_gain", 3)
    controller.set_gain("sigma_threshold", 0.3)
    controller.set_gain("lambda_max", 0.05)
    controller.set_gain("K_N", np.arange(10.0, 80.0, 10.0))
    for name, value, message in [("kp", 2e6, r"controller.kp: 2e\+06 is outside the allowed range \[0, 1e\+06\]"),
                                 ("kq", 1.0, "controller.kq: not a config key"),
                                 ("subtask", 1.0, "controller.subtask: not a gain"),
                                 ("K_N", [1.0, 2.0], r"K_N must have shape \(7,\)")]:
        with pytest.raises(ValueError, match=message):
            controller.set_gain(name, value)
    damped = 0
    for q, qd in states(model, 50):
        x = model.ee_position(q)
        args = (q, qd, x + 0.01, np.full(3, 0.02), np.zeros(3))
        tau, status = controller.update(*args)
        assert np.array_equal(tau, configured.update(*args)[0])
        damped += status["damped"]
    assert damped > 0  # sigma_threshold acts


def test_controller_status_and_subtasks(model):
    assert subtask.subtasks() == ["none", "min_motion", "manipulability", "joint_limits"]
    controller = subtask.Controller(model, kp=225, kv=20, K_N=[100.0] * 7, k=50)
    q, qd = next(states(model, 1))
    x = model.ee_position(q)
    tau, status = controller.update(q, qd, x + 0.01, np.zeros(3), np.zeros(3))
    assert tau.shape == (7,) and np.isfinite(tau).all()
    np.testing.assert_allclose(status["e"], [0.01] * 3, atol=1e-15)
    np.testing.assert_allclose(status["ed"], -model.jacobian(q)[:3] @ qd, atol=1e-12)
    assert status["manipulability"] == pytest.approx(model.manipulability(q), rel=1e-12)
    for name in subtask.subtasks():
        controller.set_subtask(name)
        assert controller.subtask == name
        assert np.isfinite(controller.update(q, qd, x, np.zeros(3), np.zeros(3))[0]).all()


@pytest.mark.parametrize("call, message", [
    (lambda m, c: m.jacobian(np.zeros(3)), r"q must have shape \(7,\), got \(3,\)"),
    (lambda m, c: m.mass_matrix(np.zeros((7, 1))), r"q must have shape \(7,\), got \(7, 1\)"),
    (lambda m, c: m.gravity([np.nan] * 7), "q is not finite"),
    (lambda m, c: m.coriolis(np.zeros(7), [np.inf] * 7), "qd is not finite"),
    (lambda m, c: c.update(np.zeros(7), np.zeros(7), [0, 0], np.zeros(3), np.zeros(3)), "x_d must have shape"),
    (lambda m, c: c.set_subtask("no_such"), "unknown subtask 'no_such' \\(known: none, min_motion"),
    (lambda m, c: subtask.Controller(m, subtask="no_such"), "unknown subtask"),
    (lambda m, c: subtask.Controller(m, kp=-1), r"controller.kp: -1 is outside the allowed range \[0, 1e\+06\]"),
    (lambda m, c: subtask.Controller(m, K_N=[1.0] * 6 + [-1.0]), r"controller.K_N: -1 is outside the allowed range"),
    (lambda m, c: subtask.Controller(m, null_space_law="fast"), "null_space_law must be 'paper' or 'exact', got 'fast'"),
    (lambda m, c: setattr(c, "kv", float("nan")), r"controller.kv: nan is outside the allowed range"),
    (lambda m, c: subtask.Model("/no/such.urdf"), "/no/such.urdf: cannot open"),
    (lambda m, c: subtask.Model(URDF, tip_link="no_link"), "no_link"),
    (lambda m, c: subtask.Model(URDF, tool_offset=np.eye(3)), "tool_offset must be"),
])
def test_bad_input_raises_value_error(model, call, message):
    with pytest.raises(ValueError, match=message):
        call(model, subtask.Controller(model))


def test_tool_offset_moves_the_end_effector(model):
    q = np.full(7, 0.3)
    shifted = subtask.Model(URDF, tool_offset=[0, 0, 0.1])
    T = np.eye(4)
    T[2, 3] = 0.1
    expected = model.ee_position(q) + model.ee_rotation(q) @ [0, 0, 0.1]
    np.testing.assert_allclose(shifted.ee_position(q), expected, atol=1e-15)
    np.testing.assert_allclose(subtask.Model(URDF, tool_offset=T).ee_position(q), expected, atol=1e-15)


def test_version_and_reprs_say_what_they_are(model):
    # The version is the programs' (`subtask --version`: "subtask 0.1.0 (git ...)").
    printed = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
    assert printed.split()[1] == subtask.__version__
    assert repr(model) == "<subtask.Model 'lwa4d': 7 joints, arm_base_link to arm_flange_link>"
    # A Controller's defaults are a run config's: no subtask, the paper's gains.
    assert repr(subtask.Controller(model)) == "<subtask.Controller subtask='none', task='position', kp=100, kv=100>"
