"""The trajectory families against their closed forms, and pickling of every value type."""

import pickle

import numpy as np
import pytest

import anmpc


def minimum_jerk(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def test_waypoints_move_by_minimum_jerk_and_rest_at_knots():
    t = np.array([0.0, 0.5, 1.5, 2.0])
    q = np.array([[0.0, 1.0], [0.0, 1.0], [1.0, -1.0], [1.0, -1.0]])
    w = anmpc.WaypointTrajectory(t, q)
    probe = np.linspace(-1.0, 3.0, 4001)
    got = w.sample(probe)
    s = np.clip((probe - 0.5) / 1.0, 0, 1)
    expected = q[1] + minimum_jerk(s)[:, None] * (q[2] - q[1])
    np.testing.assert_allclose(got, expected, atol=1e-15)
    # At rest at the knots: zero velocity and acceleration by central differences.
    h = 1e-4
    for knot in t:
        v = (w(knot + h) - w(knot - h)) / (2 * h)
        a = (w(knot + h) - 2 * w(knot) + w(knot - h)) / h**2
        assert np.abs(v).max() < 1e-6 and np.abs(a).max() < 1e-2
    np.testing.assert_array_equal(w.t, t)
    np.testing.assert_array_equal(w.theta, q)


def test_sine_sum_ramps_in_from_rest_then_follows_the_sum():
    amp = np.array([[0.1, 0.2], [0.05, 0.1], [0.3, 0.02]])
    freq = np.array([[0.3, 0.5], [0.9, 0.2], [0.1, 0.7]])
    phase = np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])
    offset = np.array([0.2, -0.3])
    s = anmpc.SineSumTrajectory(offset, amp, freq, phase, ramp_time=1.0)
    t = np.linspace(0, 5, 501)
    bracket = (amp[None] * (np.sin(2 * np.pi * freq[None] * t[:, None, None] + phase[None])
                            - np.sin(phase)[None])).sum(axis=1)
    ramp = np.where(t < 1.0, minimum_jerk(np.clip(t, 0, 1)), 1.0)
    np.testing.assert_allclose(s.sample(t), offset + ramp[:, None] * bracket, atol=1e-14)
    h = 1e-4
    np.testing.assert_array_equal(s(0.0), offset)
    assert np.abs((s(h) - s(0.0)) / h).max() < 1e-6  # starts at rest


@pytest.mark.parametrize("args, match", [
    (dict(offset=(0, 0), amplitude=np.ones((0, 2)), frequency=np.ones((0, 2)), phase=np.ones((0, 2))), "^amplitude: "),
    (dict(offset=(0, 0), amplitude=np.ones((2, 2)), frequency=np.ones((3, 2)), phase=np.ones((2, 2))), "^frequency: "),
    (dict(offset=(0, 0), amplitude=np.ones((1, 2)), frequency=-np.ones((1, 2)), phase=np.ones((1, 2))), "^frequency: "),
    (dict(offset=(0, np.nan), amplitude=np.ones((1, 2)), frequency=np.ones((1, 2)), phase=np.ones((1, 2))), "^offset: "),
    (dict(offset=(0, 0), amplitude=np.ones((1, 3)), frequency=np.ones((1, 2)), phase=np.ones((1, 2))), "^amplitude: needs shape"),
    (dict(offset=(0, 0), amplitude=np.ones((1, 2)), frequency=np.ones((1, 2)), phase=np.ones((1, 2)), ramp_time=-1.0), "^ramp_time: "),
])
def test_sine_sum_rejects(args, match):
    with pytest.raises(ValueError, match=match):
        anmpc.SineSumTrajectory(**args)


def test_waypoints_reject_like_samples():
    with pytest.raises(ValueError, match="^t: .*increasing"):
        anmpc.WaypointTrajectory(np.array([0.0, 0.0]), np.zeros((2, 2)))


VALUES = [
    anmpc.ArmParams.nominal(),
    anmpc.CosineTrajectory((0.3, 0.2), (0.4, 0.6), (0.1, 0.0)),
    anmpc.SampledTrajectory(np.array([0.0, 1.0, 2.0]), np.array([[0.0, 0.0], [1.0, 0.5], [0.0, 1.0]])),
    anmpc.WaypointTrajectory(np.array([0.0, 1.0]), np.array([[0.0, 0.0], [1.0, 0.5]])),
    anmpc.SineSumTrajectory((0.1, 0.2), np.ones((3, 2)), np.ones((3, 2)), np.zeros((3, 2)), 0.5),
    anmpc.Encoder(counts_per_rev=4096, noise_std=1e-6, delay_periods=1, seed=9),
    anmpc.ControllerConfig(horizon=5),
    anmpc.scenarios.random(11, sensor=anmpc.Encoder(counts_per_rev=4096)),
]


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
@pytest.mark.parametrize("value", VALUES, ids=lambda v: type(v).__name__)
def test_value_types_pickle_with_every_protocol(value, protocol):
    back = pickle.loads(pickle.dumps(value, protocol=protocol))
    assert type(back) is type(value)
    if isinstance(value, anmpc.Trajectory):
        t = np.linspace(-0.5, 3.0, 71)
        np.testing.assert_array_equal(back.sample(t), value.sample(t))
    elif isinstance(value, anmpc.Scenario):
        assert back.meta == value.meta and back.events == value.events and back.sensor == value.sensor
        np.testing.assert_array_equal(back.desired.sample(np.r_[0.0, 1.0]), value.desired.sample(np.r_[0.0, 1.0]))
    else:
        assert back == value


def test_sim_result_pickles(paper_result):
    back = pickle.loads(pickle.dumps(paper_result, protocol=0))
    np.testing.assert_array_equal(back.theta, paper_result.theta)
