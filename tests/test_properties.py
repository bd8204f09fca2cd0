"""Property tests (hypothesis) on Controller.step: whatever the measurements and
times, the torque is finite, saturation holds, the law's reference keeps to
the position limits, and SAFE_STOP latches until reset (with zero torque
unless a powered stop drives a joint).
Each property runs 10^3 generated sequences in the default tier and 10^4 in
the long tier (`python -m pytest -m long`)."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import anmpc

WILD = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-2.0, 2.0),
    st.sampled_from([0.0, 1e3, -1e3, 1000.000001, 1e300, -1e-300, math.nan, math.inf]),
)
PAIR = st.tuples(WILD, WILD)
# Mostly a regular clock, sometimes repeated, backwards, jumping or not a number.
DT = st.one_of(st.just(1e-3), st.just(1e-3), st.floats(-1.0, 1.0), st.sampled_from([0.0, math.nan, math.inf, 1e9]))
STEP = st.tuples(DT, PAIR, PAIR, PAIR)
SEQUENCE = st.lists(STEP, min_size=1, max_size=40)

CONFIGS = [
    anmpc.ControllerConfig(),
    anmpc.ControllerConfig(tau_max=(0.3, 0.1)),
    # Small windows so that short sequences reach the estimators and filters.
    anmpc.ControllerConfig(mode_window=8, mode_min_fill=4, tau_max=1.0, trip_velocity=50.0),
    anmpc.ControllerConfig(mode_window=8, mode_min_fill=4, mode_stride=3, on_fault="stop_faulted", horizon=1,
                           mode_method="grid"),
    # A powered stop within limits: its torque may be nonzero in SAFE_STOP.
    anmpc.ControllerConfig(mode_window=8, mode_min_fill=4, tau_max=(0.5, 0.3), theta_min=(-1.0, -1.0),
                           theta_max=(1.0, 1.0), velocity_max=2.0, stop="hold"),
]
POWERED = (anmpc.StopPhase.braking, anmpc.StopPhase.holding)


def powered(controller) -> bool:
    """A stop under way with a joint still driven (docs/design.md §7, "Stops")."""
    return any(phase in POWERED for phase in controller.info.stop_phase)
EXAMPLES = [pytest.param(1000, id="10^3"), pytest.param(10_000, id="10^4", marks=pytest.mark.long)]


def check(prop, examples, **strategies):
    """Run the property `prop` on `examples` generated inputs."""
    settings(max_examples=examples, deadline=None, database=None,
             suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])(given(**strategies)(prop))()


def drive(controller, sequence):
    t = 0.0
    for dt, theta, des, ahead in sequence:
        t += dt
        yield t, controller.step(t, theta, des, ahead), controller.mode


@pytest.mark.parametrize("examples", EXAMPLES)
def test_torque_is_finite_and_saturated(examples):
    check(torque_is_finite_and_saturated, examples, config=st.sampled_from(CONFIGS), sequence=SEQUENCE)


@pytest.mark.parametrize("examples", EXAMPLES)
def test_safe_stop_latches_until_reset(examples):
    check(safe_stop_latches_until_reset, examples, config=st.sampled_from(CONFIGS), sequence=SEQUENCE,
          after=SEQUENCE)


def torque_is_finite_and_saturated(config, sequence):
    controller = anmpc.Controller(config)
    limit = np.inf if config.tau_max is None else np.broadcast_to(config.tau_max, 2)
    for _, tau, mode in drive(controller, sequence):
        assert np.all(np.isfinite(tau))
        assert np.all(np.abs(tau) <= limit)
        if mode == anmpc.Mode.SAFE_STOP and not powered(controller):
            assert np.all(tau == 0.0)
        reference = np.asarray(controller.info.reference)
        if np.all(np.isfinite(reference)):
            assert np.all((reference >= config.theta_min) & (reference <= config.theta_max))


def safe_stop_latches_until_reset(config, sequence, after):
    controller = anmpc.Controller(config)
    stopped = False
    for _, tau, mode in drive(controller, sequence + after):
        stopped = stopped or mode == anmpc.Mode.SAFE_STOP
        if stopped:
            assert mode == anmpc.Mode.SAFE_STOP and controller.reason != anmpc.StopReason.none
            assert powered(controller) or np.all(tau == 0.0)
    controller.reset()
    assert controller.mode == anmpc.Mode.ANMPC and controller.reason == anmpc.StopReason.none
    assert not any(controller.fault)
    tau = controller.step(0.0, [0.1, 0.2], [0.1, 0.2], [0.1, 0.2])
    assert controller.mode == anmpc.Mode.ANMPC and np.all(np.isfinite(tau))
