"""The fault-detection metrics on hand-made runs whose answers are known."""

import math

import numpy as np
import pytest

import anmpc
from anmpc import metrics

DT = 0.001


def make_result(n=10000, faults=(), flags=None, tau=1.0, v=None):
    """A synthetic run: constant torque, flags raised at the given times (joint -> t)."""
    t = np.arange(n) * DT
    fault = np.zeros((n, 2), bool)
    for joint, at in (flags or {}).items():
        fault[t >= at, joint - 1] = True
    nominal = np.tile(anmpc.ArmParams.nominal().to_array(), (n, 1))
    gains = np.ones((n, 2))
    for at, joint, gain in faults:
        gains[t >= at, joint - 1] = gain
    zeros2 = np.zeros((n, 2))
    return anmpc.SimResult(
        t=t, theta=zeros2, theta_measured=zeros2, theta_des=zeros2, velocity=zeros2,
        tau=np.broadcast_to(np.asarray(tau, float), (n, 2)).copy() if np.ndim(tau) < 2 else tau,
        tau_applied=np.zeros((n, 2)),
        estimate=nominal, true_params=nominal, gains=gains,
        v=np.zeros((n, 2)) if v is None else v, raw_p1=np.zeros((n, 4)), raw_p2=np.zeros((n, 3)), armature2=np.zeros(n), gravity=np.zeros((n, 4)), coulomb=np.zeros((n, 2)),
        fault=fault, fault_kind=fault.astype(np.uint8) * 2, statistic=(np.zeros((n, 2)) if v is None else v) / np.array([1.0, 0.5]),
        h_hat=1.0 - fault, residual=np.zeros((n, 2)), residual_spread=np.zeros((n, 2)),
        tested_gain=np.full((n, 2), np.nan), mode=np.zeros(n, np.uint8), reason=np.zeros(n, np.uint8),
        fault_events=np.array(faults, float).reshape(-1, 3), v_threshold=np.array([1.0, 0.5]))


def test_a_timely_flag_is_a_detection_with_its_delay():
    r = make_result(faults=[(5.0, 2, 0.0)], flags={2: 5.2})
    d = metrics.detection(r)
    assert d[2]["flagged"] and not d[2]["false_alarm"] and not d[2]["missed"]
    assert d[2]["delay_raw"] == pytest.approx(0.2) and d[2]["delay"] == pytest.approx(0.2)
    assert not d[1]["flagged"] and not d[1]["false_alarm"] and not d[1]["isolation_error"]


def test_delay_counts_from_the_first_driven_period():
    tau = np.zeros((10000, 2))
    tau[6000:, 1] = 0.1  # joint 2 is driven only from 6.0 s
    r = make_result(faults=[(5.0, 2, 0.0)], flags={2: 6.05}, tau=tau)
    d = metrics.detection(r)[2]
    assert d["delay_raw"] == pytest.approx(1.05) and d["delay"] == pytest.approx(0.05)


def test_flags_before_the_fault_or_without_one_are_false_alarms():
    d = metrics.detection(make_result(faults=[(5.0, 2, 0.0)], flags={2: 4.0}))
    assert d[2]["false_alarm"] and math.isnan(d[2]["delay"])
    d = metrics.detection(make_result(flags={1: 3.0}))
    assert d[1]["false_alarm"] and not d[1]["isolation_error"]


def test_the_healthy_joint_flagged_first_is_an_isolation_error():
    d = metrics.detection(make_result(faults=[(5.0, 2, 0.0)], flags={1: 5.1}))
    assert d[1]["isolation_error"] and not d[1]["false_alarm"]
    assert d[2]["missed"]


def test_an_event_that_does_not_lower_a_gain_is_not_a_fault():
    r = make_result(faults=[(0.0, 1, 1.0)], flags={1: 3.0})
    assert metrics.actuator_faults(r.fault_events) == {}
    assert metrics.detection(r)[1]["false_alarm"]
    assert r.metrics()["false_alarms"] == [1] and r.metrics()["detection_delay_s"]["joint1"] is None


def test_rest_is_where_the_desired_path_has_been_still():
    theta_des = np.zeros((1000, 2))
    theta_des[:300, 0] = np.linspace(0, 1, 300)
    theta_des[300:, 0] = 1.0
    rest = metrics.at_rest(theta_des, DT, settle=0.1)
    assert not rest[:399].any() and rest[399:].all()


def test_run_row_roc_columns_follow_the_statistic():
    n = 10000
    v = np.zeros((n, 2))
    v[:, 0] = 0.4                                # joint 1 healthy peak: 0.4 of its threshold 1.0
    v[5100:, 1] = 0.5 * np.linspace(0, 8, n - 5100)  # joint 2's statistic ramps up after its fault
    r = make_result(faults=[(5.0, 2, 0.0)], flags={2: 5.2}, v=v)
    row = metrics.run_row(r)
    assert row["stat_peak_j1"] == pytest.approx(0.4)
    for scale in metrics.ROC_SCALES:
        delay = row[f"roc_delay_x{scale:.3g}"]
        if scale < 0.4:
            assert math.isnan(delay)  # the healthy joint 1 would have been flagged first
        else:
            crossing = 5.1 + scale / 8 * (n - 5100) * DT
            assert delay == pytest.approx(crossing - 5.0, abs=2 * DT)


@pytest.mark.parametrize("on_lost_tracking", ["stop", "excite"])
def test_a_healthy_run_that_loses_its_path_is_counted_and_stopped_or_excited(on_lost_tracking):
    # A base tilted 3 degrees whose gravity the momentum chain does not model:
    # this seed's point-to-point run drifts off its path at 13.5 s.
    config = anmpc.ControllerConfig.momentum_chain(on_lost_tracking=on_lost_tracking)
    effects = anmpc.PlantEffects.tilted(math.radians(3.0), -2.1)
    scenario = anmpc.scenarios.random(3, controller=config, effects=effects, fault="none",
                                      sensor=anmpc.Encoder(seed=3, counts_per_rev=2**16))
    result = anmpc.simulate(scenario)
    row = metrics.run_row(result)
    assert row["max_error_healthy"] > metrics.LOST_PATH
    assert row["max_error_healthy"] == pytest.approx(np.abs(result.theta - result.theta_des).max())
    assert row["stopped_lost"] == (on_lost_tracking == "stop")
    assert ((result.mode == anmpc.Mode.EXCITATION).any()) == (on_lost_tracking == "excite")


def test_a_grip_s_recovery_and_the_late_tracking_rms():
    # The paper scenario grips its payload at 10 s and drops it at 20 s,
    # before its fault at 25 s: the recovery is read from the scenario's own
    # times here, the metric finds the grip in the logged parameters.
    result = anmpc.simulate(anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain()))
    row = metrics.run_row(result)
    error = np.abs(result.error).max(axis=1)
    held = (result.t >= 10.0 - 1e-9) & (result.t < 20.0 - 1e-9)
    peak = np.flatnonzero(held)[np.argmax(error[held])]
    back = peak + np.flatnonzero(error[peak:] < metrics.TRACKED)[0]
    assert row["grip_recovery_s"] == pytest.approx(result.t[back] - 10.0, abs=1e-9)
    assert 0.0 < row["grip_recovery_s"] < 2.0
    late = (result.t >= 2.0) & (result.t < 25.0)
    assert row["rms_error_late_j2"] == pytest.approx(np.sqrt(np.mean(result.error[late, 1] ** 2)), rel=1e-12)


def test_the_roc_counts_false_alarms_per_hour_of_healthy_operation():
    """Two healthy runs of 10 s (one whose statistic peaks at 2 of its
    threshold from 3 s on) and one of 10 s whose joint 2 fails at 5 s: 25 s
    of healthy operation, so one false alarm is 144 per hour below the scale
    2 (none above); the fault's delay is where its ramp crosses the scale."""
    pandas = pytest.importorskip("pandas")
    n = 10000
    peak = np.zeros((n, 2))
    peak[3000:, 0] = 2.0
    ramp = np.zeros((n, 2))
    ramp[5100:, 1] = 0.5 * np.linspace(0, 8, n - 5100)
    runs = [make_result(), make_result(v=peak), make_result(faults=[(5.0, 2, 0.0)], flags={2: 5.2}, v=ramp)]
    table = pandas.DataFrame([metrics.run_row(r) for r in runs])
    table["fault"] = ["none", "none", "total"]
    assert table["healthy_time"].tolist() == pytest.approx([10.0, 10.0, 5.0])
    for point in metrics.roc(table):
        expected = 3600.0 / 25.0 if point["scale"] < 2.0 else 0.0
        assert point["false_alarms_per_hour"] == pytest.approx(expected)
        if point["scale"] > 2.0:
            crossing = 5.1 + point["scale"] / 8 * (n - 5100) * DT - 5.0
            assert point["median_delay"] == pytest.approx(crossing, abs=2 * DT)
            assert point["p95_delay"] == pytest.approx(crossing, abs=2 * DT)
