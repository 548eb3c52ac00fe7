# biped9.Robot: its terms at random states equal biped9 model's (which prints every double so
# that it reads back exactly), H_T is symmetric positive definite, h = C_T q̇ + g_T is the inverse
# dynamics at q̈ = 0, forward_dynamics solves (49) with the held feet's constraints, the CoM's
# Jacobian is its derivative, and the terms' arrays are views, not copies.
import os

import numpy as np
import pytest

import biped9
from conftest import ASSETS, cli_error, cli_model

# Double precision's unit roundoff, the scale of every tolerance below.
EPS = np.finfo(float).eps


def random_states(count, seed=30):
    """COUNT states (q, q̇) of a standing-to-crouched biped in m, rad, m/s, rad/s."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = np.concatenate([rng.uniform(-1, 1, 2) + [0, 1], rng.uniform(-0.5, 0.5, 7)])
        q[4] = rng.uniform(-1.5, -0.2)  # knee 1 bent (away from J_c's singular straight knee)
        q[7] = rng.uniform(-1.5, -0.2)  # knee 2
        yield q, rng.uniform(-2, 2, 9)


@pytest.mark.parametrize("robot_file", [None, "table2.json"])
def test_terms_equal_biped9_model_exactly(robot_file):
    robot = biped9.Robot() if robot_file is None else biped9.Robot.load(
        os.path.join(ASSETS, "robots", robot_file))
    extra = [] if robot_file is None else ["--robot", os.path.join(ASSETS, "robots", robot_file)]
    for q, qd in random_states(5):
        t = robot.terms(q, qd)
        m = cli_model(q, qd, *extra)
        for key in ["q", "qd", "H", "C_qd", "g", "Jc", "Jcdot_qd", "toes", "com"]:
            np.testing.assert_array_equal(getattr(t, key), np.array(m[key]), err_msg=key)
        assert t.kinetic_energy == m["kinetic_energy"]
        assert t.potential_energy == m["potential_energy"]
        np.testing.assert_array_equal(t.h, np.array(m["C_qd"]) + np.array(m["g"]))


def test_mass_matrix_is_symmetric_positive_definite():
    for q, qd in random_states(20):
        H = biped9.Robot().terms(q, qd).H
        # The two triangles are summed in different orders (40): symmetric to the last bits.
        assert np.abs(H - H.T).max() <= 4 * EPS * np.abs(H).max()
        assert np.linalg.eigvalsh(H).min() > 0


def test_h_is_the_inverse_dynamics_at_zero_acceleration():
    robot = biped9.Robot()
    for q, qd in random_states(20):
        t = robot.terms(q, qd)
        qdd = robot.forward_dynamics(q, qd, t.h).qdd
        # τ − C_T q̇ − g_T with τ = h is zero but for the rounding of the sum (a few eps |h|), which
        # H_T⁻¹ amplifies by at most its norm.
        tol = 8 * EPS * np.linalg.norm(np.linalg.inv(t.H), 2) * np.linalg.norm(t.h)
        assert np.abs(qdd).max() <= tol


@pytest.mark.parametrize("held", [(False, False), (True, False), (False, True), (True, True)])
def test_forward_dynamics_solves_49_with_the_held_feet(held):
    robot = biped9.Robot()
    rng = np.random.default_rng(49)
    for q, qd in random_states(10):
        tau_joints = rng.uniform(-100, 100, 6)  # N·m
        fd = robot.forward_dynamics(q, qd, tau_joints, held)
        t = robot.terms(q, qd)
        tau = np.concatenate([np.zeros(3), tau_joints])
        residual = t.H @ fd.qdd + t.h - tau - t.Jc.T @ fd.F_c
        # A backward-stable solve of a system of this size and conditioning: residuals within
        # 1e3 eps of the equation's terms' magnitude (N, N·m).
        scale = np.abs(t.H).max() * np.abs(fd.qdd).max() + np.abs(t.h).max() + np.abs(tau).max()
        assert np.abs(residual).max() <= 1e3 * EPS * scale
        rows = [r for foot in (0, 1) if held[foot] for r in range(3 * foot, 3 * foot + 3)]
        free = [r for r in range(6) if r not in rows]
        accel = t.Jc[rows] @ fd.qdd + t.Jcdot_qd[rows]
        assert np.abs(accel).max(initial=0) <= 1e3 * EPS * (np.abs(t.Jc).max() * np.abs(fd.qdd).max()
                                                           + np.abs(t.Jcdot_qd).max())
        np.testing.assert_array_equal(fd.F_c[free], 0)


def test_com_jacobian_is_the_com_derivative():
    robot = biped9.Robot()
    step = 1e-6  # s: central differences, truncation O(step²) ~ 1e-12, rounding eps/step ~ 1e-10
    for q, qd in random_states(10):
        t = robot.terms(q, qd)
        ahead, behind = robot.terms(q + step * qd).com, robot.terms(q - step * qd).com
        np.testing.assert_allclose(t.J_com @ qd, (ahead - behind) / (2 * step), rtol=0, atol=1e-8)
        # A_G's linear rows are M J_G (the momentum of the whole mass at the CoM).
        np.testing.assert_allclose(t.A_G[:2], t.mass * t.J_com, rtol=0, atol=1e3 * EPS * t.mass)


def test_terms_are_read_only_views_of_one_object():
    q, qd = next(random_states(1))
    t = biped9.Robot().terms(q, qd)
    for key in ["H", "h", "g", "Jc", "Jcdot_qd", "com", "J_com"]:
        first, second = getattr(t, key), getattr(t, key)
        assert np.shares_memory(first, second), key
        assert not first.flags.owndata and not first.flags.writeable, key
    H = t.H
    expected = H.copy()
    del t  # the view keeps the terms alive
    np.testing.assert_array_equal(H, expected)


def test_bad_input_names_the_argument():
    robot = biped9.Robot()
    with pytest.raises(biped9.InputError, match=r"^q: expected 9 values, got shape \(3,\)$"):
        robot.terms([1, 2, 3])
    with pytest.raises(ValueError, match=r"^qd: value 4 is not finite$"):
        robot.terms(np.zeros(9), [0, 0, 0, np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(biped9.InputError, match=r"^tau: expected 9 values"):
        robot.forward_dynamics(np.zeros(9), np.zeros(9), np.zeros(7))
    with pytest.raises(biped9.InputError, match=r"^held: expected 2 numbers, got str$"):
        robot.forward_dynamics(np.zeros(9), np.zeros(9), np.zeros(6), "left")


def test_a_bad_robot_file_raises_the_command_lines_message(tmp_path):
    text = open(os.path.join(ASSETS, "robots", "table2.json")).read()
    bad = tmp_path / "bad.json"
    bad.write_text(text.replace('"gravity": 9.81', '"gravity": -1', 1))
    assert text != bad.read_text()
    line = cli_error("model", "--q", "0,1,0,0,-0.5,0,0,-0.5,0", "--robot", str(bad))
    with pytest.raises(biped9.InputError) as error:
        biped9.Robot.load(bad)
    assert line == "biped9: " + str(error.value)
    assert "gravity" in str(error.value) and str(bad) in str(error.value)


def test_robot_from_dict_is_the_robot_of_its_file():
    robot = biped9.Robot.from_dict(biped9.Robot().to_dict())
    q, qd = next(random_states(1))
    np.testing.assert_array_equal(robot.terms(q, qd).H, biped9.Robot().terms(q, qd).H)
    assert robot.mass == biped9.Robot().mass
