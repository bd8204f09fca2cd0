"""Stops that stop and limits that hold (docs/design.md §7, "Stops" and
"Limits"): the bounds are closed forms of the stop path (v0^2 / (2 a) and
|v0| / a) with the margins docs/design.md states, and the torque limit."""

import dataclasses

import numpy as np
import pytest

import anmpc

ENCODER = anmpc.Encoder(counts_per_rev=2**16)
DECELERATION = anmpc.ControllerConfig().stop_deceleration
# What docs/design.md states a working joint's stop takes beyond its path:
# the law settles onto the held pose within a second, and gets no further
# from where the stop began than three times the path's braking distance
# plus 20 mrad.
SETTLE_S, DISTANCE_FACTOR, DISTANCE_MARGIN = 1.0, 3.0, 0.02


def stop_index(result) -> int:
    return int(np.flatnonzero(result.mode == int(anmpc.Mode.SAFE_STOP))[0])


def true_velocity(result, k: int) -> np.ndarray:
    return (result.theta[k] - result.theta[k - 1]) / result.dt


def assert_stopped_within_bound(result, joint: int) -> None:
    k = stop_index(result)
    v0 = true_velocity(result, k)[joint - 1]
    stop = result.metrics()["stop"][f"joint{joint}"]
    assert stop["time"] is not None, "still moving at the end"
    assert stop["time"] <= abs(v0) / DECELERATION + SETTLE_S
    assert stop["distance"] <= DISTANCE_FACTOR * v0**2 / (2 * DECELERATION) + DISTANCE_MARGIN


def paper_run(config, sensor=None, duration=12.0):
    scenario = anmpc.scenarios.paper(controller=config, fault_time=5.0, duration=duration, payload_interval=None)
    return anmpc.simulate(dataclasses.replace(scenario, sensor=sensor))


CONFIGS = {
    "paper": lambda **c: anmpc.ControllerConfig(tau_max=(10.0, 6.0), **c),
    "momentum": lambda **c: anmpc.ControllerConfig.momentum_chain(**c),
}


@pytest.mark.parametrize("chain", CONFIGS)
@pytest.mark.parametrize("settings", [dict(stop="controlled"), dict(stop="hold"), dict(on_fault="stop_faulted")],
                         ids=["controlled", "hold", "stop_faulted"])
def test_the_working_joint_of_the_paper_scenario_stops_within_its_bound(chain, settings):
    """Joint 2 fails at 5 s; joint 1, whose actuator works, comes to rest."""
    config = CONFIGS[chain](**settings)
    r = paper_run(config)
    k = stop_index(r)
    assert r.reason[k] == anmpc.StopReason.actuator_fault and r.fault[k, 1] and not r.fault[k, 0]
    assert_stopped_within_bound(r, 1)
    assert np.all(np.abs(r.tau[k:]) <= np.array(config.tau_max))
    np.testing.assert_array_equal(r.tau[k:, 1], 0.0)  # the flagged joint's torque is off
    if settings.get("stop") == "controlled":
        np.testing.assert_array_equal(r.tau[-1000:, 0], 0.0)  # at rest, its torque goes off too
    else:
        assert np.abs(r.tau[-1000:, 0]).max() > 0.0  # holding


@pytest.mark.parametrize("settings", [dict(stop="hold"), dict(on_fault="stop_faulted")], ids=["hold", "stop_faulted"])
def test_hold_keeps_the_pose_within_a_milliradian_for_five_seconds(settings):
    """At 2^16 counts/rev, from the end of the stop on."""
    r = paper_run(anmpc.ControllerConfig.momentum_chain(**settings), sensor=ENCODER, duration=12.0)
    k = stop_index(r)
    rested = k + int(round((abs(true_velocity(r, k)[0]) / DECELERATION + SETTLE_S) / r.dt))
    held = (r.t >= r.t[rested]) & (r.t < r.t[rested] + 5.0)
    assert r.t[-1] - r.t[rested] >= 5.0
    assert np.abs(r.theta[held, 0] - r.theta[rested, 0]).max() <= 1e-3


def test_stop_faulted_stops_the_healthy_joint_instead_of_tracking_a_path_it_cannot_follow():
    """The issue's measurement: the healthy joint went on tracking, lost the
    path and coasted for seconds; now it is at rest within its bound and stays."""
    r = paper_run(anmpc.ControllerConfig(on_fault="stop_faulted"), duration=15.0)
    k = stop_index(r)
    assert not (r.mode[k:] == int(anmpc.Mode.EXCITATION)).any()
    assert_stopped_within_bound(r, 1)
    assert np.ptp(r.theta[r.t >= r.t[-1] - 5.0, 0]) <= 1e-3


RANDOM_STOPS = (0, 3, 4, 5, 8, 10)  # seeds whose run stops on a flagged fault


@pytest.mark.parametrize("seed", RANDOM_STOPS)
def test_random_runs_bring_every_working_joint_to_rest_within_its_bound(seed):
    config = anmpc.ControllerConfig.momentum_chain()
    r = anmpc.simulate(anmpc.scenarios.random(seed, controller=config, sensor=ENCODER))
    k = stop_index(r)
    assert r.reason[k] == anmpc.StopReason.actuator_fault
    working = [j for j in (1, 2) if r.fault_kind[k, j - 1] == int(anmpc.FaultKind.none)]
    assert working
    for joint in working:
        assert_stopped_within_bound(r, joint)
    assert np.all(np.abs(r.tau[k:]) <= np.array(config.tau_max))


def test_the_paper_scenario_keeps_the_papers_torque_off():
    """stop='torque_off' (the default): every torque zero from the flag on."""
    r = paper_run(anmpc.ControllerConfig())
    k = stop_index(r)
    np.testing.assert_array_equal(r.tau[k:], 0.0)
    assert abs(true_velocity(r, k + 1000)[0]) > 0.1  # a second on, it still coasts


def test_a_step_in_the_desired_path_is_followed_at_the_velocity_limit():
    """A 1.4 rad step (a user's mistake): without limits the law commands
    thousands of N m; with velocity_max = 2 rad/s the arm moves at 2 rad/s
    and arrives 0.7 s later, without losing the path."""
    t = np.array([0.0, 1.0, 1.001, 4.0])
    step = anmpc.SampledTrajectory(t, np.array([[0.0, 0.0], [0.0, 0.0], [1.4, 0.0], [1.4, 0.0]]))
    unlimited = anmpc.simulate(anmpc.Scenario(duration=4.0, desired=step))
    assert np.abs(unlimited.tau).max() > 1000.0
    config = anmpc.ControllerConfig(velocity_max=2.0)
    r = anmpc.simulate(anmpc.Scenario(duration=4.0, controller=config, desired=step))
    assert (r.mode == int(anmpc.Mode.ANMPC)).all()
    speed = np.abs(np.diff(r.theta[:, 0])) / r.dt
    assert speed.max() <= 2.0 * 1.001
    arrived = r.t[np.flatnonzero(np.abs(r.theta[:, 0] - 1.4) < 0.01)[0]]
    assert 1.0 + 1.39 / 2.0 <= arrived <= 1.0 + 1.4 / 2.0 + 0.1
    assert np.abs(r.tau).max() < 100.0


def test_a_desired_path_beyond_the_position_limits_is_refused_before_any_work():
    with pytest.raises(ValueError, match=r"^desired: leaves the controller's position limits .* at t=0\.5"):
        anmpc.Scenario(duration=2.0, controller=anmpc.ControllerConfig(theta_max=(0.5, 5.0)))


def test_the_real_time_step_clips_a_desired_angle_beyond_the_limits_and_stops():
    config = anmpc.ControllerConfig(theta_min=(-1.0, -1.0), theta_max=(1.0, 1.0), stop="hold")
    controller = anmpc.Controller(config)
    for k in range(50):
        controller.step(k * 1e-3, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    controller.step(0.05, [0.0, 0.0], [2.0, 0.0], [2.0, 0.0])
    assert controller.mode == anmpc.Mode.SAFE_STOP
    assert controller.reason == anmpc.StopReason.desired_beyond_limits
    assert np.all(np.abs(controller.info.reference) <= 1.0)
    assert controller.info.stop_phase[0] in (anmpc.StopPhase.braking, anmpc.StopPhase.holding)


@pytest.mark.parametrize("settings, match", [
    (dict(theta_min=(0.0, 0.0), theta_max=(1.0, -2.0)), "theta_max: must be > theta_min"),
    (dict(theta_min=(float("nan"), 0.0)), "theta_min: must be a number or -inf"),
    (dict(velocity_max=0.0), "velocity_max: must be > 0"),
    (dict(stop_deceleration=float("inf")), "stop_deceleration: must be finite and > 0"),
    (dict(stop="brake"), "stop: must be one of"),
])
def test_bad_limits_are_refused_naming_the_field(settings, match):
    with pytest.raises(ValueError, match=f"^{match}"):
        anmpc.ControllerConfig(**settings)


def test_deactivate_ends_a_powered_stop():
    """The host takes the arm: a hold under way gives zero torque from there on."""
    controller = anmpc.Controller(anmpc.ControllerConfig(theta_min=(-1.0, -1.0), theta_max=(1.0, 1.0), stop="hold"))
    for k in range(50):
        controller.step(k * 1e-3, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    controller.step(0.05, [0.01, 0.0], [2.0, 0.0], [2.0, 0.0])  # beyond the limits: a held stop
    assert controller.info.stop_phase[0] in (anmpc.StopPhase.braking, anmpc.StopPhase.holding)
    np.testing.assert_array_equal(controller.deactivate(), 0.0)
    np.testing.assert_array_equal(controller.step(0.051, [0.02, 0.0], [0.0, 0.0], [0.0, 0.0]), 0.0)
    assert controller.reason == anmpc.StopReason.inactive
