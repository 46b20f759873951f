"""Physics of ``quad_gym.Sim`` against closed forms and ``tests/reference_model.py``.

Every expected value comes from docs/conventions.md, either by hand (closed forms, sign
tables) or through the independent NumPy/SciPy reference model. Measured figures are
printed (``pytest -s``) so that the bounds asserted here can be re-derived.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference_model as ref

import quad_gym

PRESETS = ("generic", "crazyflie")
MODELS = ("rigid", "seed")
INTEGRATORS = ("euler", "rk4")
SIGN = ref.THRUST_SIGN
KEYS = ("position", "velocity", "rotation", "body_rates", "motor_speeds")
#: Distinct principal moments (kg m^2) so that the gyroscopic term matters.
I_DISTINCT = (0.010, 0.016, 0.025)
#: An attitude far from the identity, body -> world.
R_TILTED = ref.exp_so3([0.4, -0.3, 0.8])


def make_sim(params="generic", *, n=1, dt=0.002, model="rigid", integrator="euler", threads=1):
    """A ``quad_gym.Sim`` with the test defaults (one thread unless asked)."""
    return quad_gym.Sim(
        params=params,
        n=n,
        dt=dt,
        model=model,
        integrator=integrator,
        num_threads=threads,
    )


def ideal(preset, **overrides):
    """Params dict: ``preset`` without drag or motor lag, then ``overrides``."""
    return {
        "preset": preset,
        "drag": (0.0, 0.0, 0.0),
        "motor_time_constant": 0.0,
        **overrides,
    }


def rows(sim, row):
    """One (4,) command repeated for every env: shape (n, 4)."""
    return np.tile(np.asarray(row, dtype=np.float64), (sim.n, 1))


def hover_row(sim):
    """Signed hover command (+wh, -wh, +wh, -wh)."""
    return sim.params.hover_speed() * SIGN


def rel_err(a, b):
    """Relative distance ``|a - b| / |b|``."""
    return float(np.linalg.norm(np.asarray(a) - b) / np.linalg.norm(b))


# --- equilibria and closed forms ----------------------------------------------------


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("preset", PRESETS)
def test_hover_equilibrium_holds_for_10_s(preset, model, integrator):
    sim = make_sim(preset, model=model, integrator=integrator)
    sim.reset()
    wh = sim.params.hover_speed()
    np.testing.assert_allclose(sim.motor_speeds, [wh * SIGN], rtol=1e-15)
    sim.step(rows(sim, wh * SIGN), substeps=5000)
    assert sim.time == pytest.approx(10.0, rel=1e-12)
    st = sim.get_state()
    print(f"hover {preset}/{model}/{integrator}: drift {np.abs(st['position']).max():.1e} m")
    # The net force is zero up to rounding of wh^2 (~1e-16 g), i.e. ~1e-13 m over 10 s.
    assert np.abs(st["position"]).max() < 1e-9
    assert np.abs(st["velocity"]).max() < 1e-10
    assert np.abs(st["rotation"][0] - np.eye(3)).max() < 1e-12
    assert np.abs(st["body_rates"]).max() < 1e-12


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("preset", PRESETS)
def test_vertical_climb_matches_closed_form(preset, model, integrator):
    sim = make_sim(ideal(preset), model=model, integrator=integrator)
    sim.reset()
    p = sim.params
    w = 1.05 * p.hover_speed()
    assert w < p.max_motor_speed
    a = (4.0 * p.k2 * w * w - p.mass * p.gravity) / p.mass
    for k in range(1, 5):
        sim.step(rows(sim, w * SIGN), substeps=250)
        t = k * 250 * sim.dt
        # Constant acceleration: any scheme of order >= 2 is exact up to rounding.
        assert sim.position[0, 2] == pytest.approx(0.5 * a * t * t, rel=1e-9)
        assert sim.velocity[0, 2] == pytest.approx(a * t, rel=1e-9)
    st = sim.get_state()
    np.testing.assert_array_equal(st["position"][0, :2], 0.0)
    np.testing.assert_array_equal(st["body_rates"][0], 0.0)
    np.testing.assert_array_equal(st["rotation"][0], np.eye(3))


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("preset", PRESETS)
def test_pure_yaw_matches_closed_form(preset, model, integrator):
    sim = make_sim(ideal(preset), model=model, integrator=integrator)
    p = sim.params
    wh, d = p.hover_speed(), 0.05
    # Motors 1, 3 faster and 2, 4 slower with the same total thrust Mg.
    wa, wb = wh * math.sqrt(1.0 + d), wh * math.sqrt(1.0 - d)
    cmd = np.array([wa, -wb, wa, -wb])
    tau_z = -p.k1 * 2.0 * (wa * wa - wb * wb)  # eq. 42: negative (clockwise)
    alpha0 = 0.5
    sim.set_state(
        position=np.zeros(3),
        body_rates=[0.0, 0.0, alpha0],
        motor_speeds=cmd,
        rotation=np.eye(3),
    )
    acc = tau_z / p.inertia[2]
    worst = 0.0
    for k in range(1, 5):
        sim.step(rows(sim, cmd), substeps=125)
        t = k * 125 * sim.dt
        st = sim.get_state()
        yaw = alpha0 * t + 0.5 * acc * t * t
        assert st["body_rates"][0, 2] == pytest.approx(alpha0 + acc * t, rel=1e-12, abs=1e-12)
        # Roll and pitch torques cancel up to rounding (~1e-16 of l k2 wh^2 / I).
        np.testing.assert_allclose(st["body_rates"][0, :2], 0.0, atol=1e-10)
        worst = max(worst, np.abs(st["rotation"][0] - ref.rot_z(yaw)).max())
        np.testing.assert_allclose(st["position"][0], 0.0, atol=1e-9)
    print(f"pure yaw {preset}/{model}/{integrator}: max |R - Rz(yaw)| = {worst:.2e}")
    # Rotation about a fixed axis: the exponential updates commute and the yaw angle is
    # quadratic in t, which a second-order (and a fourth-order) scheme integrates exactly.
    assert worst < 1e-10


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_seed_model_without_torque_follows_exponential(integrator):
    sim = make_sim(ideal("generic", inertia=I_DISTINCT), model="seed", integrator=integrator)
    omega0 = np.array([1.5, -2.0, 2.5])
    # Hover speeds: thrust, but zero torque exactly (s2 = -s1, s4 = -s3).
    sim.set_state(rotation=R_TILTED, body_rates=omega0, motor_speeds=hover_row(sim))
    worst = 0.0
    for k in range(1, 5):
        sim.step(rows(sim, hover_row(sim)), substeps=125)
        t = k * 125 * sim.dt
        np.testing.assert_array_equal(sim.body_rates[0], omega0)
        expected = R_TILTED @ ref.exp_so3(omega0 * t)
        worst = max(worst, np.abs(sim.rotation[0] - expected).max())
    print(f"seed zero torque {integrator}: max |R - R0 exp(hat(Omega0) t)| = {worst:.2e}")
    # 500 exactly representable exponential steps: only rounding (~500 x 1e-16) remains.
    assert worst < 1e-12


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_rigid_equals_seed_with_isotropic_inertia(integrator):
    params = ideal("generic", inertia=(0.02, 0.02, 0.02))
    rng = np.random.default_rng(7)
    sims = [make_sim(params, model=m, integrator=integrator) for m in MODELS]
    cmds = hover_row(sims[0]) * (1.0 + 0.02 * rng.standard_normal((10, 4)))
    for sim in sims:
        sim.set_state(rotation=R_TILTED, body_rates=[1.0, -0.5, 2.0])
        for c in cmds:
            sim.step(c[None, :], substeps=50)
    a, b = (s.get_state() for s in sims)
    for key in KEYS:
        # The gyroscopic term I w x w is zero up to rounding of the products (~1e-16).
        np.testing.assert_allclose(a[key], b[key], rtol=0, atol=1e-10, err_msg=key)


# --- conservation laws --------------------------------------------------------------

#: Bounds on the relative drift after 10 s at dt = 2 ms in the torque-free test below:
#: measured 9.5e-8 / 7.9e-7 (euler) and 6.5e-13 / 6.3e-12 (rk4), times about 10. A wrong
#: sign of the gyroscopic term conserves the energy but changes the world angular
#: momentum by O(1) (0.7 here, checked below with the reference model).
DRIFT_BOUNDS = {
    "euler": {"energy": 1e-6, "momentum": 1e-5},
    "rk4": {"energy": 1e-11, "momentum": 1e-10},
}
OMEGA_TUMBLE = np.array([3.0, 0.5, -2.0])


def energy_and_momentum(rot, omega, inertia):
    """Rotational kinetic energy 0.5 W.I.W and world angular momentum R I W."""
    inertia = np.asarray(inertia)
    return 0.5 * omega @ (inertia * omega), rot @ (inertia * omega)


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_rigid_torque_free_conserves_energy_and_momentum(integrator):
    sim = make_sim(ideal("generic", inertia=I_DISTINCT), integrator=integrator)
    # Thrust only: equal speeds give zero torque; translation does not feed back.
    sim.set_state(rotation=R_TILTED, body_rates=OMEGA_TUMBLE, motor_speeds=hover_row(sim))
    e0, l0 = energy_and_momentum(R_TILTED, OMEGA_TUMBLE, I_DISTINCT)
    sim.step(rows(sim, hover_row(sim)), substeps=5000)
    e1, l1 = energy_and_momentum(sim.rotation[0], sim.body_rates[0], I_DISTINCT)
    de, dl = abs(e1 - e0) / e0, rel_err(l1, l0)
    print(f"torque free {integrator}, 10 s: energy drift {de:.2e}, momentum drift {dl:.2e}")
    assert de < DRIFT_BOUNDS[integrator]["energy"]
    assert dl < DRIFT_BOUNDS[integrator]["momentum"]


def test_momentum_bound_catches_wrong_gyroscopic_sign():
    params = ideal("generic", inertia=I_DISTINCT)
    p = make_sim(params).params
    y0 = ref.state_vector(rotation=R_TILTED, body_rates=OMEGA_TUMBLE)
    l0 = energy_and_momentum(R_TILTED, OMEGA_TUMBLE, I_DISTINCT)[1]
    drift = {}
    for sign in (-1.0, 1.0):
        y = ref.simulate_reference(p, y0, np.zeros(4), 10.0, gyroscopic_sign=sign).final
        rot = y[ref.R].reshape(3, 3)
        drift[sign] = rel_err(energy_and_momentum(rot, y[ref.OMEGA], I_DISTINCT)[1], l0)
    print(f"reference momentum drift: right sign {drift[-1.0]:.1e}, wrong {drift[1.0]:.1e}")
    assert drift[-1.0] < 1e-10
    assert drift[1.0] > 100 * max(b["momentum"] for b in DRIFT_BOUNDS.values())


# --- agreement with the reference model ---------------------------------------------

REFERENCE_CASES = {
    "generic-plus": ({"preset": "generic", "layout": "plus"}, (0.0, 0.0, 0.0), 0.02),
    "crazyflie-x": ({"preset": "crazyflie", "layout": "x"}, (0.0, 0.0, 0.0), 0.005),
    "generic-x-drag-lag-wind": (
        {
            "preset": "generic",
            "layout": "x",
            "drag": (0.1, 0.15, 0.3),
            "motor_time_constant": 0.02,
        },
        (0.3, -0.2, 0.1),
        0.02,
    ),
    # From the ground (the clamp) up through the ground effect, with rotor drag and lag.
    "crazyflie-air-lag-wind": (
        {"preset": "crazyflie_aero", "motor_time_constant": 0.02},
        (3e-3, -2e-3, 0.0),
        0.005,
    ),
}
#: Bounds on the position error (m) after 2 s at dt = 2 ms: the measured figure (see the
#: printout; euler 8e-6, 6e-6, 2.8e-4 m and rk4 2.2e-11, 4.6e-11, 3.3e-8 m) times about 10.
#: With air effects, rk4 is held near euler's error by the ground-effect clamp at z = R / 2,
#: a kink in the force that no fixed step resolves (euler 1.5e-4 m, rk4 3e-5 m).
REFERENCE_BOUNDS = {
    "crazyflie-x": {"euler": 1e-4, "rk4": 3e-10},
    "generic-plus": {"euler": 6e-5, "rk4": 5e-10},
    "generic-x-drag-lag-wind": {"euler": 3e-3, "rk4": 3e-7},
    "crazyflie-air-lag-wind": {"euler": 1.5e-3, "rk4": 3e-4},
}
#: Motor speeds relative to hover: the lag has a closed form over a step (measured 7e-14).
MOTOR_BOUND = 1e-9


@pytest.mark.parametrize("case", sorted(REFERENCE_CASES))
@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("model", MODELS)
def test_matches_reference_under_random_commands(model, integrator, case):
    params, wind, spread = REFERENCE_CASES[case]
    sim = make_sim(params, model=model, integrator=integrator)
    sim.reset()
    sim.set_external_force(np.asarray(wind))
    state0 = ref.state_from_sim(sim.get_state())
    rng = np.random.default_rng(sorted(REFERENCE_CASES).index(case))
    cmds = hover_row(sim) * (1.0 + spread * rng.standard_normal((40, 4)))
    for c in cmds:
        sim.step(c[None, :], substeps=25)
    assert sim.time == pytest.approx(2.0, rel=1e-12)
    r = ref.simulate_reference(
        sim.params,
        state0,
        ref.PiecewiseConstant.uniform(cmds, 25 * sim.dt),
        2.0,
        model=model,
        external_force=wind,
    )
    got = ref.state_from_sim(sim.get_state())
    err_p = float(np.linalg.norm(got[ref.P] - r.final[ref.P]))
    err_r = float(np.abs(got[ref.R] - r.final[ref.R]).max())
    err_w = float(np.abs(got[ref.W] - r.final[ref.W]).max() / sim.params.hover_speed())
    travel = float(np.linalg.norm(r.final[ref.P]))
    print(
        f"reference {case}/{model}/{integrator}: |dp| {err_p:.2e} m (travel {travel:.2f} m), "
        f"|dR| {err_r:.2e}, |dw|/wh {err_w:.2e}, reference orth err "
        f"{r.orthonormality_error:.1e}"
    )
    assert err_p < REFERENCE_BOUNDS[case][integrator]
    assert err_w < MOTOR_BOUND


# --- order of accuracy --------------------------------------------------------------

ORDER_CASES = {
    "ideal": (ideal("generic", inertia=I_DISTINCT), (0.0, 0.0, 0.0)),
    "x-drag-lag-wind": (
        {
            "preset": "generic",
            "layout": "x",
            "inertia": I_DISTINCT,
            "drag": (0.1, 0.15, 0.3),
            "motor_time_constant": 0.05,
        },
        (0.3, -0.2, 0.1),
    ),
}
ORDER_DTS = (0.04, 0.02, 0.01, 0.005)


@pytest.mark.parametrize("case", sorted(ORDER_CASES))
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize(("integrator", "order"), [("euler", 2.0), ("rk4", 4.0)])
def test_observed_order_of_accuracy(integrator, order, model, case):
    params, wind = ORDER_CASES[case]
    hold, t_final = 0.2, 1.0
    p = make_sim(params).params
    rng = np.random.default_rng(11)
    cmds = p.hover_speed() * SIGN * (1.0 + 0.03 * rng.standard_normal((5, 4)))
    y0 = ref.hover_state(p)
    y0[ref.R] = R_TILTED.reshape(9)
    y0[ref.OMEGA] = (5.0, -4.0, 3.0)
    y0[ref.V] = (1.0, 0.5, -0.5)
    fine = ref.simulate_reference(
        p,
        y0,
        ref.PiecewiseConstant.uniform(cmds, hold),
        t_final,
        model=model,
        external_force=wind,
    ).final
    errors = []
    for dt in ORDER_DTS:
        sim = make_sim(params, dt=dt, model=model, integrator=integrator)
        sim.set_state(
            position=y0[ref.P],
            velocity=y0[ref.V],
            rotation=R_TILTED,
            body_rates=y0[ref.OMEGA],
            motor_speeds=y0[ref.W],
        )
        sim.set_external_force(np.asarray(wind))
        for c in cmds:
            sim.step(c[None, :], substeps=round(hold / dt))
        got = ref.state_from_sim(sim.get_state())
        scale = np.ones(ref.STATE_SIZE)
        scale[ref.W] = 1.0 / p.hover_speed()
        errors.append(float(np.abs((got - fine) * scale).max()))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    print(
        f"order {case}/{model}/{integrator}: errors "
        + ", ".join(f"{e:.2e}" for e in errors)
        + " -> orders "
        + ", ".join(f"{o:.2f}" for o in orders)
    )
    # The reference is good to ~1e-12 here (rtol 1e-12 vs 1e-13); stay well above it.
    assert errors[-1] > 1e-10
    np.testing.assert_allclose(orders, order, atol=0.5)


# --- motor signs ----------------------------------------------------------------------

#: Sign of (tau_x, tau_y, tau_z) when one motor spins 1% faster than hover, from the
#: motor positions and eqs. 3-14, 42 (conventions.md). E.g. plus layout, motor 1 (front)
#: pushes the nose up, a negative rotation about b2; its CCW spin-up yaws the frame CW.
EXPECTED_TORQUE_SIGNS = {
    ("plus", 0): (0, -1, -1),
    ("plus", 1): (1, 0, 1),
    ("plus", 2): (0, 1, -1),
    ("plus", 3): (-1, 0, 1),
    ("x", 0): (1, -1, -1),
    ("x", 1): (1, 1, 1),
    ("x", 2): (-1, 1, -1),
    ("x", 3): (-1, -1, 1),
}


@pytest.mark.parametrize(("layout", "motor"), sorted(EXPECTED_TORQUE_SIGNS))
def test_each_motor_thrust_and_torque_sign(layout, motor):
    sim = make_sim(ideal("generic", layout=layout))
    sim.reset()
    cmd = hover_row(sim)
    cmd[motor] *= 1.01
    sim.step(rows(sim, cmd), substeps=10)
    omega = sim.body_rates[0]
    assert sim.velocity[0, 2] > 0.0, "more thrust must accelerate upwards"
    expected = EXPECTED_TORQUE_SIGNS[(layout, motor)]
    big = np.abs(omega).max()
    for axis, sign in enumerate(expected):
        if sign == 0:
            # Only the second-order gyroscopic coupling may appear on this axis.
            assert abs(omega[axis]) < 1e-3 * big, (axis, omega)
        else:
            assert np.sign(omega[axis]) == sign, (axis, omega)
            assert abs(omega[axis]) > 1e-3 * big


# --- numerical hygiene ----------------------------------------------------------------


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_rotation_stays_orthonormal_after_1e5_steps_at_high_spin(integrator):
    sim = make_sim(ideal("generic", inertia=I_DISTINCT), integrator=integrator)
    sim.set_state(body_rates=[20.0, -15.0, 30.0], motor_speeds=np.zeros(4))
    off = np.zeros((1, 4))
    for _ in range(100):
        sim.step(off, substeps=1000)
    rot = sim.rotation[0]
    err = ref.orthonormality_error(rot)
    det_err = np.linalg.det(rot) - 1.0
    print(f"orthonormality {integrator} after 1e5 steps: {err:.2e}, det - 1 {det_err:.1e}")
    assert err < 1e-10
    assert abs(np.linalg.det(rot) - 1.0) < 1e-10


def random_batch(params, n, seed):
    """Random but flyable states, winds and 10 command blocks for ``n`` envs."""
    rng = np.random.default_rng(seed)
    wh = make_sim(params).params.hover_speed()
    states = {
        "position": rng.uniform(-5.0, 5.0, (n, 3)),
        "velocity": rng.uniform(-2.0, 2.0, (n, 3)),
        "rotation": np.stack([ref.exp_so3(v) for v in rng.uniform(-2.0, 2.0, (n, 3))]),
        "body_rates": rng.uniform(-3.0, 3.0, (n, 3)),
        "motor_speeds": wh * SIGN * rng.uniform(0.9, 1.1, (n, 4)),
    }
    wind = rng.uniform(-0.5, 0.5, (n, 3))
    cmds = wh * SIGN * rng.uniform(0.9, 1.1, (10, n, 4))
    return states, wind, cmds


DETERMINISM_PARAMS = {
    "preset": "generic",
    "drag": (0.1, 0.1, 0.2),
    "motor_time_constant": 0.02,
}


def run_batch(sim, states, wind, cmds):
    sim.set_state(**states)
    sim.set_external_force(wind)
    for c in cmds:
        sim.step(c, substeps=10)
    return sim.get_state()


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("model", MODELS)
def test_batch_size_does_not_change_env_0(model, integrator):
    states, wind, cmds = random_batch(DETERMINISM_PARAMS, 1000, seed=3)
    kw = {"model": model, "integrator": integrator}
    big = run_batch(make_sim(DETERMINISM_PARAMS, n=1000, threads=2, **kw), states, wind, cmds)
    one = {k: v[:1] for k, v in states.items()}
    small = run_batch(make_sim(DETERMINISM_PARAMS, n=1, **kw), one, wind[:1], cmds[:, :1])
    for key in KEYS:
        assert np.array_equal(big[key][0], small[key][0]), key


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_thread_count_does_not_change_results(integrator):
    states, wind, cmds = random_batch(DETERMINISM_PARAMS, 1000, seed=4)
    a, b = (
        run_batch(
            make_sim(DETERMINISM_PARAMS, n=1000, integrator=integrator, threads=t),
            states,
            wind,
            cmds,
        )
        for t in (1, 2)
    )
    for key in KEYS:
        assert np.array_equal(a[key], b[key]), key
    assert not np.array_equal(a["position"], states["position"])


# --- presets ------------------------------------------------------------------------


def test_crazyflie_hover_speed_is_about_14468_rpm():
    p = quad_gym.QuadParams.preset("crazyflie")
    rpm = p.hover_speed() * 60.0 / (2.0 * math.pi)
    print(f"crazyflie hover speed {rpm:.1f} RPM")
    assert rpm == pytest.approx(14468.0, rel=1e-3)
    assert p.hover_speed() == pytest.approx(math.sqrt(p.mass * p.gravity / (4.0 * p.k2)), rel=1e-14)
    assert p.hover_thrust() == pytest.approx(p.mass * p.gravity, rel=1e-14)
    sim = make_sim("crazyflie")
    sim.reset()
    np.testing.assert_allclose(sim.motor_speeds[0], p.hover_speed() * SIGN, rtol=1e-15)
