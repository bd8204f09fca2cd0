"""docs/design.md §5-§8 in closed loop (a plain Python loop over Plant and Controller)."""

import numpy as np
import pytest

import anmpc
import closed_loop


@pytest.fixture(scope="module")
def run():
    scenario = anmpc.scenarios.paper(payload_interval=(4.0, 20.0), fault_time=8.0, duration=9.0)
    return scenario, closed_loop.run(scenario, record_filtered=True)


def test_filtered_estimates_reach_payload_within_two_seconds(run):
    """The law's sources (docs/design.md §5): c1 from P1, c2 and c3 from P2."""
    _, out = run
    t = np.arange(len(out["mode"])) * 1e-3
    pay = anmpc.ArmParams.payload()
    series = {"c1": out["filtered_p1"][:, 0], "c2": out["filtered_p2"][:, 0],
              "c3": out["filtered_p2"][:, 1]}
    for name, values in series.items():
        rel = np.abs(values / getattr(pay, name) - 1)
        after = t >= 4.0
        reached = t[after][np.argmax(rel[after] <= 0.01)]
        assert rel[after].min() <= 0.01 and reached <= 6.0, name
        settled = (t >= 6.0) & (t < 8.0)
        assert np.median(rel[settled]) <= 0.01, name
        # The mode can hop between neighbouring bins for a few steps.
        assert np.mean(rel[settled] <= 0.01) >= 0.85, name


def test_fault_flagged_quickly_then_zero_torque(run):
    _, out = run
    t = np.arange(len(out["mode"])) * 1e-3
    flagged = np.flatnonzero(out["fault"][:, 1])
    assert flagged.size and 8.0 <= t[flagged[0]] <= 8.25
    assert not out["fault"][:, 0].any()
    assert np.all(out["tau"][flagged[0]:] == 0.0)
    assert np.all(out["mode"][flagged[0]:] == int(anmpc.Mode.SAFE_STOP))
    assert np.all(out["mode"][:flagged[0]] == int(anmpc.Mode.ANMPC))


def test_stop_faulted_keeps_the_healthy_joint():
    cfg = anmpc.ControllerConfig(on_fault="stop_faulted")
    scenario = anmpc.scenarios.paper(payload_interval=None, fault_time=3.0, duration=4.0, controller=cfg)
    out = closed_loop.run(scenario)
    flagged = np.flatnonzero(out["fault"][:, 1])[0]
    assert np.all(out["tau"][flagged:, 1] == 0.0)
    assert np.abs(out["tau"][flagged:, 0]).max() > 0.0
