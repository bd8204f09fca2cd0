"""The momentum chain: rows against the dynamics, the kinematic filter and the
residual against closed forms, detection, fault size and compensation."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import anmpc
from anmpc import _core

NOMINAL = anmpc.ArmParams.nominal()
CHAIN = anmpc.ControllerConfig.momentum_chain()


def reference_motion(params, dt, seconds, rng, gains=(1.0, 1.0), armature2=0.0, tilt=None, coulomb=None):
    """True state samples of the arm under random piecewise-constant torques
    (held over each period), integrated by scipy at tight tolerance;
    `armature2`: joint 2's rotor inertia, on M22; `tilt`: (G1, G2, phi), the
    gravity of a base tilted toward phi, as the plant's PlantEffects holds it;
    `coulomb`: (fc1, fc2, w), Coulomb friction fc v / sqrt(v^2 + w^2)."""
    n = round(seconds / dt)
    torque = np.repeat(rng.uniform(-0.5, 0.5, (n // 50 + 1, 2)), 50, axis=0)[:n]
    h = np.asarray(gains)

    def f(t, x):
        k = min(int(t / dt), n - 1)
        return _derivative(params, x, h * torque[k], armature2, tilt, coulomb)

    x = np.array([0.2, -0.3, 0.0, 0.0])
    states = [x]
    for k in range(n - 1):
        sol = solve_ivp(f, (k * dt, (k + 1) * dt), x, method="DOP853", rtol=1e-12, atol=1e-14)
        x = sol.y[:, -1]
        states.append(x)
    return np.array(states), torque


def _derivative(params, x, tau, armature2=0.0, tilt=None, coulomb=None):
    m = anmpc.mass_matrix(params, x[1]) + np.diag([0.0, armature2])
    rhs = tau - anmpc.coriolis(params, x[1], x[2:]) - np.array([params.mu1 * x[2], params.mu2 * x[3]])
    if tilt is not None:  # -dV/dtheta of the potential V = -G1 cos(th1 - phi) - G2 cos(th1 + th2 - phi)
        g1, g2, phi = tilt
        outer = g2 * np.sin(x[0] + x[1] - phi)
        rhs = rhs - np.array([g1 * np.sin(x[0] - phi) + outer, outer])
    if coulomb is not None:
        *fc, w = coulomb
        rhs = rhs - np.asarray(fc) * x[2:] / np.sqrt(x[2:] ** 2 + w**2)
    return np.concatenate([x[2:], np.linalg.solve(m, rhs)])


@pytest.fixture(scope="module")
def motion():
    return reference_motion(NOMINAL, 1e-3, 0.6, np.random.default_rng(3))


def test_rows_hold_against_the_dynamics(motion):
    states, torque = motion
    rows1, rows2, integrals = _core.momentum_rows(states[:, :2], states[:, 2:], torque, 1e-3, span=0.2, block=0.01)
    assert len(rows1) > 300
    p = NOMINAL
    lhs1 = rows1[:, :4] @ np.array([p.c1, p.c2, p.c3, p.mu1])
    lhs2 = rows2[:, :4] @ np.array([p.c2, p.c3, p.mu2, 0.0])
    scale = np.abs(integrals).max(axis=0)
    # Row 1 has no integral of the state: exact up to round-off.
    assert np.abs(lhs1 - integrals[:, 0]).max() < 1e-9 * scale[0]
    # Row 2 integrates sin(th2) dth1 (dth1 + dth2) by the trapezoidal rule.
    assert np.abs(lhs2 - integrals[:, 1]).max() < 1e-4 * scale[1]


def test_rows_hold_with_joint_2s_rotor_inertia():
    # a2 on M22 only, in the dynamics scipy integrates and in row 2's last
    # column; joint 1's row holds as it was (its rotor inertia is in c1).
    armature2 = 0.01
    states, torque = reference_motion(NOMINAL, 1e-3, 0.6, np.random.default_rng(8), armature2=armature2)
    rows1, rows2, integrals = _core.momentum_rows(states[:, :2], states[:, 2:], torque, 1e-3)
    p = NOMINAL
    scale = np.abs(integrals).max(axis=0)
    assert np.abs(rows1[:, :4] @ np.array([p.c1, p.c2, p.c3, p.mu1]) - integrals[:, 0]).max() < 1e-9 * scale[0]
    lhs2 = rows2[:, :4] @ np.array([p.c2, p.c3, p.mu2, armature2])
    assert np.abs(lhs2 - integrals[:, 1]).max() < 1e-4 * scale[1]
    # Without a2 row 2 misses by its share of the momentum; a least-squares
    # fit of the four columns finds it.
    assert np.abs(rows2[:, :3] @ np.array([p.c2, p.c3, p.mu2]) - integrals[:, 1]).max() > 0.1 * scale[1]
    fitted, *_ = np.linalg.lstsq(rows2[:, :4], integrals[:, 1], rcond=None)
    np.testing.assert_allclose(fitted, [p.c2, p.c3, p.mu2, armature2], rtol=1e-3)


def test_rows_hold_on_a_tilted_base_with_coulomb_friction():
    # The plant's gravity (G1, G2 toward phi) and Coulomb friction in the
    # dynamics scipy integrates; in the rows, the integrals of the pose, with
    # the coefficients G = (G1 cos phi, -G1 sin phi, G2 cos phi, -G2 sin phi),
    # and of each joint's smooth sign.
    g1, g2, phi, fc, w = 0.3, 0.1, 0.7, (0.15, 0.08), 0.05
    states, torque = reference_motion(NOMINAL, 1e-3, 0.6, np.random.default_rng(9), tilt=(g1, g2, phi),
                                      coulomb=(*fc, w))
    rows1, rows2, integrals = _core.momentum_rows(states[:, :2], states[:, 2:], torque, 1e-3, coulomb_width=w)
    p = NOMINAL
    gravity = np.array([g1 * np.cos(phi), -g1 * np.sin(phi), g2 * np.cos(phi), -g2 * np.sin(phi)])
    truth1 = np.r_[p.c1, p.c2, p.c3, p.mu1, fc[0], gravity]
    truth2 = np.r_[p.c2, p.c3, p.mu2, 0.0, fc[1], gravity[2:]]
    scale = np.abs(integrals).max(axis=0)
    # Both now integrate the pose and the signs by the trapezoidal rule
    # (the sign changes fast through a velocity reversal: a looser bound).
    assert np.abs(rows1 @ truth1 - integrals[:, 0]).max() < 1e-3 * scale[0]
    assert np.abs(rows2 @ truth2 - integrals[:, 1]).max() < 1e-3 * scale[1]
    # Without those columns the rows miss by the terms' share.
    assert np.abs(rows1[:, :4] @ truth1[:4] - integrals[:, 0]).max() > 0.1 * scale[0]
    assert np.abs(rows2[:, :4] @ truth2[:4] - integrals[:, 1]).max() > 0.1 * scale[1]


def test_row_2_quadrature_error_shrinks_with_the_grid():
    rng = np.random.default_rng(5)
    errors = []
    for dt in (1e-3, 2.5e-4):
        states, torque = reference_motion(NOMINAL, dt, 0.3, rng)
        _, rows2, integrals = _core.momentum_rows(states[:, :2], states[:, 2:], torque, dt, span=0.2, block=0.01)
        lhs2 = rows2[:, :3] @ np.array([NOMINAL.c2, NOMINAL.c3, NOMINAL.mu2])
        errors.append(np.abs(lhs2 - integrals[:, 1]).max() / np.abs(integrals[:, 1]).max())
    assert errors[1] < errors[0] / 8  # second order: 16x for a 4x finer grid


def test_a_fault_scales_its_row_by_one_over_h():
    states, torque = reference_motion(NOMINAL, 1e-3, 0.6, np.random.default_rng(4), gains=(1.0, 0.5))
    rows1, rows2, integrals = _core.momentum_rows(states[:, :2], states[:, 2:], torque, 1e-3)
    p2, *_ = np.linalg.lstsq(rows2[:, :3], integrals[:, 1], rcond=None)
    np.testing.assert_allclose(p2, np.array([NOMINAL.c2, NOMINAL.c3, NOMINAL.mu2]) / 0.5, rtol=1e-3)
    p1, *_ = np.linalg.lstsq(rows1[:, :4], integrals[:, 0], rcond=None)
    np.testing.assert_allclose(p1, [NOMINAL.c1, NOMINAL.c2, NOMINAL.c3, NOMINAL.mu1], rtol=1e-6)


def test_kinematic_filter_has_no_lag_for_constant_acceleration():
    dt, a = 1e-3, np.array([2.0, -3.0])
    t = np.arange(2000) * dt
    theta = 0.5 * a * t[:, None] ** 2 + np.array([0.1, 0.2])
    out = _core.kinematic_filter(theta, 250.0, dt)
    settled = t > 0.2
    np.testing.assert_allclose(out[settled, 2:4], a * t[settled, None], atol=1e-9)
    np.testing.assert_allclose(out[settled, 4:6], np.tile(a, (settled.sum(), 1)), atol=1e-6)


def test_kinematic_filter_matches_its_matrix_form():
    # The same filter written with matrices: state x = (theta, v dt, a dt^2 / 2),
    # x <- A x, then x <- x + K (y - x0), K placing three poles at exp(-w dt).
    dt, w = 1e-3, 250.0
    p = np.exp(-w * dt)
    gain = np.array([1 - p**3, 1.5 * (1 - p) ** 2 * (1 + p), 0.5 * (1 - p) ** 3])
    a = np.array([[1.0, 1.0, 1.0], [0.0, 1.0, 2.0], [0.0, 0.0, 1.0]])
    closed = (np.eye(3) - np.outer(gain, [1.0, 0.0, 0.0])) @ a
    assert np.allclose(np.linalg.eigvals(closed), p, atol=1e-4)
    t = np.arange(3000) * dt
    theta = 0.3 * np.sin(2 * np.pi * 1.5 * t) + 0.1 * np.sin(2 * np.pi * 7 * t) + 0.2
    x = np.array([theta[0], 0.0, 0.0])
    expected = [x.copy()]
    for y in theta[1:]:
        x = a @ x
        x = x + gain * (y - x[0])
        expected.append(x.copy())
    expected = np.array(expected)
    got = _core.kinematic_filter(np.c_[theta, -theta], w, dt)
    np.testing.assert_allclose(got[:, 0], expected[:, 0], atol=1e-12)
    np.testing.assert_allclose(got[:, 2], expected[:, 1] / dt, atol=1e-8)
    np.testing.assert_allclose(got[:, 4], 2 * expected[:, 2] / dt**2, atol=1e-5)
    np.testing.assert_allclose(got[:, 3], -got[:, 2], atol=1e-12)


def run(scenario_kwargs=None, sensor=None, config=CHAIN, **changes):
    s = anmpc.scenarios.paper(controller=config, **(scenario_kwargs or {}))
    return anmpc.simulate(dataclasses.replace(s, sensor=sensor, **changes))


@pytest.mark.parametrize("sensor", [None, anmpc.Encoder(counts_per_rev=2**16)], ids=["ideal", "2^16"])
def test_paper_scenario_total_fault_flagged_fast_and_isolated(sensor):
    r = run(sensor=sensor)
    assert r.fault_time(1) is None
    delay = r.fault_time(2) - 25.0
    assert 0.0 <= delay <= 0.05
    assert r.fault_kind[-1, 1] == int(_core.FaultKind.total)
    stopped = r.t >= r.fault_time(2) + 0.01
    assert (r.mode[stopped] == int(anmpc.Mode.SAFE_STOP)).all()
    assert np.abs(r.tau[stopped, 1]).max() == 0.0  # the failed joint's torque off; joint 1 holds
    assert r.metrics()["stop"]["joint1"]["time"] is not None
    # Outside the payload phase and its switches it tracks to 1e-4 rad. In it
    # the fits restart and the law falls back to the initial estimate until
    # they are accepted again: at once with the ideal sensor (the RMS over
    # 0-25 s about 1e-3), at 2^16 counts/rev in rare windows of a few
    # rows, or not at all (about 3e-3: docs/momentum.md, "The fits solved
    # every 8 rows").
    before = r.t < 25.0
    steady = before & ~((r.t > 10.0) & (r.t < 22.0))
    assert np.sqrt(np.mean(r.error[steady] ** 2, axis=0)).max() < 1e-3
    assert np.sqrt(np.mean(r.error[before] ** 2, axis=0)).max() < (3e-3 if sensor is None else 5e-3)


@pytest.mark.parametrize("confirm_time", [2.2e6, 1e12])
def test_a_confirm_time_beyond_an_ints_periods_never_flags(confirm_time):
    # 2.2e9 periods wrapped to a negative int once, which confirmed a flag
    # after one period: the paper's total fault was flagged as fast as at 5 ms.
    config = dataclasses.replace(CHAIN, residual_confirm_time=confirm_time)
    assert not run(config=config).fault.any()


@pytest.mark.parametrize("sensor", [None, anmpc.Encoder(counts_per_rev=2**16)], ids=["ideal", "2^16"])
def test_payload_phases_raise_no_flag_and_estimates_follow(sensor):
    r = run(scenario_kwargs=dict(fault_time=None), sensor=sensor)
    assert not r.fault.any()
    for phase in r.metrics()["estimate_phases"]:
        if sensor is not None and phase["start"] == 10.0:
            # At 2^16 counts/rev the payload phase's rows pass the fits'
            # uncertainty gate in rare windows of a few rows or not at all: the
            # law keeps the initial estimate (docs/momentum.md).
            continue
        errors = phase["relative_error"]
        assert max(abs(errors[k]) for k in ("c2", "c3", "mu2")) < 0.02, phase
        assert abs(errors["c1"]) < 0.05 and abs(errors["mu1"]) < 0.05, phase


def test_the_fits_take_turns():
    """P1 and P2 are solved in turns, each every k-th row and half of k apart:
    no step changes both, each changes only on its own rows, and both
    follow the motion."""
    r = run(scenario_kwargs=dict(fault_time=None, payload_interval=None, duration=4.0))
    def changes(raw):  # the rows where a solution changed (NaN until a first one)
        before, after = raw[:-1], raw[1:]
        return np.flatnonzero(np.any((before != after) & ~(np.isnan(before) & np.isnan(after)), axis=1))

    rows1, rows2 = changes(r.raw_p1), changes(r.raw_p2)
    period = np.diff(rows1).min()
    assert period >= 2 and np.diff(rows2).min() == period
    assert np.all((rows1 - rows1[0]) % period == 0) and np.all((rows2 - rows1[0]) % period == period // 2)
    # Every turn after the first solutions (0.3 s) changes them: they follow.
    assert min(rows1.size, rows2.size) > 0.9 * (4.0 - 0.3) / r.dt / period


def test_residual_follows_h_minus_one_times_the_torque():
    h = 0.5
    r = run(scenario_kwargs=dict(fault_time=None, payload_interval=None, duration=8.0),
            events=(anmpc.ActuatorFault(5.0, 2, h),), config=CHAIN.replace(on_partial="stop"))
    window = (r.t > 5.05) & (r.t < (r.fault_time(2) or 8.0))
    # Torque through the residual's first-order lag, as the closed form says.
    decay = np.exp(-CHAIN.residual_bandwidth * r.dt)
    lagged = np.zeros(len(r.t))
    for k in range(1, len(r.t)):
        lagged[k] = decay * lagged[k - 1] + (1 - decay) * r.tau[k - 1, 1]
    expected = (h - 1) * lagged
    if window.sum() > 5:
        assert np.abs(r.residual[window, 1] - expected[window]).max() < 0.1 * np.abs(r.tau[:, 1]).max()
    assert np.abs(r.residual[(r.t > 1.0) & (r.t < 5.0), 1]).max() < 0.05 * np.abs(r.tau[:, 1]).max()


def test_partial_fault_is_sized_and_compensated():
    h = 0.5
    r = run(scenario_kwargs=dict(fault_time=None, payload_interval=None, duration=10.0),
            sensor=anmpc.Encoder(counts_per_rev=2**16), events=(anmpc.ActuatorFault(5.0, 2, h),))
    flag = r.fault_time(2)
    assert flag is not None and flag - 5.0 < 0.5 and r.fault_time(1) is None
    assert r.fault_kind[-1, 1] == int(_core.FaultKind.partial)
    k = np.searchsorted(r.t, flag + 1.0)
    assert abs(r.h_hat[k, 1] - h) <= 0.05
    assert r.mode[-1] == int(anmpc.Mode.ANMPC)  # still tracking
    after = r.t > flag + 1.0
    assert np.sqrt(np.mean(r.error[after] ** 2, axis=0)).max() < 2e-3


@pytest.mark.parametrize("dt", [0.00025, 0.0005, 0.002])
def test_other_periods_without_retuning(dt):
    # Every setting of the chain is in seconds (the horizon: 10 ms of periods).
    config = anmpc.ControllerConfig.momentum_chain(dt=dt)
    assert config.horizon * dt == pytest.approx(0.01)
    r = run(scenario_kwargs=dict(dt=dt), sensor=anmpc.Encoder(counts_per_rev=2**16), config=config)
    assert r.fault_time(1) is None
    assert 0.0 <= r.fault_time(2) - 25.0 <= 0.05


def test_controller_reports_the_chain():
    ctrl = anmpc.Controller(CHAIN)
    ctrl.step(0.0, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    np.testing.assert_array_equal(ctrl.h_hat, [1.0, 1.0])
    np.testing.assert_array_equal(ctrl.residual, [0.0, 0.0])
    assert ctrl.fault_kind == (_core.FaultKind.none, _core.FaultKind.none)


@pytest.mark.parametrize("kwargs, field", [
    (dict(chain="kalman"), "chain"),
    (dict(chain="momentum", differentiation="exact"), "differentiation"),
    (dict(momentum_velocity_bandwidth=0.0), "momentum_velocity_bandwidth"),
    (dict(momentum_span=0.001), "momentum_span"),
    (dict(residual_partial_threshold=1.0), "residual_partial_threshold"),
    (dict(residual_total_threshold=0.9), "residual_total_threshold"),
    (dict(residual_noise=(0.0, 1.0)), "residual_noise"),
    (dict(hold_horizon=-1.0), "hold_horizon"),
    (dict(on_partial="ignore"), "on_partial"),
])
def test_config_rejects(kwargs, field):
    with pytest.raises(ValueError, match=f"^{field}: "):
        anmpc.ControllerConfig(**kwargs)


def test_seeded_sweep_rates():
    """50 mixed runs at 2^16 (a benchmark runs 1,000): the rates stay near
    what the 1,000-run table reports; the issue's zero-false-alarm target is
    not met (see the README)."""
    pytest.importorskip("dask")
    runs = [anmpc.scenarios.random(s, controller=CHAIN, sensor=anmpc.Encoder(counts_per_rev=2**16, seed=s))
            for s in range(50)]
    table = anmpc.sweep(runs, progress=False)
    summary = anmpc.sweeps.summary(table)
    assert summary["failed_runs"] == 0
    assert summary["false_alarm_rate"] <= 0.1
    assert summary["isolation_errors"] == 0
    total = table[table["fault"] == "total"]
    delays = np.where(total["fault_joint"] == 1, total["j1_delay"], total["j2_delay"])
    assert np.isfinite(delays).mean() >= 0.9 and np.nanmedian(delays) < 0.06
    rest = table[["rest_torque_rms_j1", "rest_torque_rms_j2"]].to_numpy(float)
    assert np.nanmax(rest) < 0.05


@pytest.mark.parametrize("sensor", [None, anmpc.Encoder(counts_per_rev=2**16)], ids=["ideal", "2^16"])
def test_structural_test_finds_a_fault_the_fits_absorbed(sensor):
    """With the fast residual test switched off, a 50 % fault on joint 2 is
    still found once P2 has absorbed it: P2's (c2, c3) are 2x joint 1's.
    Without the fits' prior: it holds P2 near the initial estimate, so the
    fit absorbs the fault only in part and this backup does not flag it
    within 5 s (the price of adapting from a wrong model; docs/momentum.md).
    Without Coulomb friction in the model too: a partial fault on a moving
    joint also reads as more friction, and with it the fit's friction takes
    part of it, so that P2's (c2, c3) reach the fault's ratio later (flagged
    6.4 s after the fault instead of 3.1 s on the ideal sensor, and not
    within 7 s at 2^16; docs/design.md §12)."""
    config = CHAIN.replace(residual_significance=1e9, momentum_prior=0.0, momentum_coulomb_sd=0.0)
    r = run(scenario_kwargs=dict(fault_time=None, payload_interval=None, duration=12.0), sensor=sensor,
            config=config, events=(anmpc.ActuatorFault(5.0, 2, 0.5),))
    flag = r.fault_time(2)
    assert flag is not None and 5.0 < flag < 10.0 and r.fault_time(1) is None
    k = np.searchsorted(r.t, flag + 1.0)
    assert abs(r.h_hat[k, 1] - 0.5) <= 0.06
    assert r.fault_kind[-1, 1] == int(_core.FaultKind.partial)
    assert np.sqrt(np.mean(r.error[r.t > flag + 1.0] ** 2, axis=0)).max() < 1e-3


def test_the_fits_prior_adapts_c1_and_mu1_from_a_wrong_model():
    # From each parameter off by up to 30 % (2^16 counts/rev, healthy runs):
    # without the prior P1's gate vetoes the fit while one parameter is
    # poorly excited, and c1 and mu1 stay at their initial error; with it
    # the well excited directions adapt (over 1,000 runs 11.4 -> 3.6 % and
    # 11.2 -> 5.1 %, docs/momentum.md; these 20: 11.9 -> 4.2 % and 14.6 -> 11.9 %),
    # with Coulomb friction left out of the model. With it (the preset) both
    # errors are larger, fc taking part of what mu1 and c1 hold on these
    # motions, and the prior still cuts them (15.6 -> 9.7 % and 17.2 -> 15.1 %).
    def median_errors(**changes):
        rows = [anmpc.metrics.run_row(anmpc.simulate(anmpc.scenarios.random(
            seed, controller=CHAIN.replace(**changes), initial_error=0.3, fault="none",
            sensor=anmpc.Encoder(counts_per_rev=2**16, seed=seed)))) for seed in range(20)]
        return [np.median([abs(r[f"est_err_{p}"]) for r in rows]) for p in ("c1", "mu1")]

    assert CHAIN.momentum_prior == 0.2
    without, with_prior = median_errors(momentum_prior=0.0, momentum_coulomb_sd=0.0), median_errors(momentum_coulomb_sd=0.0)
    assert with_prior[0] < 0.6 * without[0] and with_prior[1] < without[1], (without, with_prior)
    without, with_prior = median_errors(momentum_prior=0.0), median_errors()
    assert with_prior[0] < without[0] and with_prior[1] < without[1], (without, with_prior)


@pytest.mark.parametrize("seed", [9, 40])
def test_the_friction_hypothesis_waits_where_friction_explains_the_residual(seed):
    """Unmodelled Coulomb friction (0.2 N m per joint; the model's friction
    left out), no fault: without the friction hypothesis these runs flag a
    joint, the friction read as a fault of a torque that follows the motion;
    with it the residual test waits."""
    flagged = {}
    for width in (0.0, CHAIN.residual_friction_width):
        config = CHAIN.replace(residual_friction_width=width, momentum_coulomb_sd=0.0)
        scenario = anmpc.scenarios.random(
            seed, fault="none", duration=15.0, controller=config,
            effects=anmpc.PlantEffects(coulomb=(0.2, 0.2)), sensor=anmpc.Encoder(counts_per_rev=2**16, seed=seed))
        flagged[width] = bool(anmpc.simulate(scenario).fault.any())
    assert CHAIN.residual_friction_width == 0.05
    assert flagged == {0.0: True, 0.05: False}
