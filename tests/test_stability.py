"""docs/design.md §4: H = 1 cannot be stable with backward differences; H = 10 tracks."""

import numpy as np
import pytest

import anmpc


@pytest.mark.parametrize("lam", [0.0, 0.1, 0.5, 0.9, 0.999])
def test_h1_characteristic_roots_multiply_to_one(lam):
    roots = np.roots([1.0, -lam, 2.0 - lam, -1.0])
    assert abs(np.prod(roots) - 1.0) < 1e-12
    assert np.abs(roots).max() >= 1.0 - 1e-12


def tracking_error(horizon, duration):
    cfg = anmpc.ControllerConfig(horizon=horizon, trip_error=float("inf"))
    scenario = anmpc.scenarios.paper(horizon=horizon, duration=duration, fault_time=None,
                                     payload_interval=None, controller=cfg)
    result = anmpc.simulate(scenario)
    return result.t, np.abs(result.error).max(axis=1), result


def test_h1_diverges():
    t, err, result = tracking_error(1, 1.0)
    early = err[t < 0.01].max()
    late = err[(t >= 0.01) & np.isfinite(err)].max()
    assert late >= 10 * early
    # It blows up until the angle guard (|theta| > 1e3 rad) stops the controller.
    assert result.mode[-1] == int(anmpc.Mode.SAFE_STOP)


def test_h10_tracks():
    t, err, result = tracking_error(10, 10.0)
    assert np.sqrt(np.mean(result.error ** 2, axis=0)).max() < 1e-3
