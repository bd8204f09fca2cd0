"""docs/design.md §7: excitation when tracking is lost, return by time and data."""

import numpy as np

import anmpc


def test_large_error_enters_excitation_and_returns():
    cfg = anmpc.ControllerConfig(excitation_duration=0.3, mode_min_fill=50)
    ctrl = anmpc.Controller(cfg)
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), cfg.dt)
    plant.reset([0.0, 0.0, 0.0, 0.0])
    desired = np.array([1.0, 0.0])  # a 1 rad error at once: beyond trip_error = 0.5
    modes, taus, ts = [], [], []
    for k in range(600):
        t = k * cfg.dt
        tau = ctrl.step(t, plant.state[:2], desired, desired)
        modes.append(ctrl.mode), taus.append(tau), ts.append(t)
        plant.step(tau)
    modes, taus, ts = np.array([int(m) for m in modes]), np.array(taus), np.array(ts)
    exc = modes == int(anmpc.Mode.EXCITATION)
    assert exc[0]
    np.testing.assert_allclose(taus[exc], np.column_stack([-10 * np.sin(5 * ts[exc]),
                                                            -6 * np.sin(5 * ts[exc])]), rtol=1e-15)
    back = np.flatnonzero(~exc)[0]
    assert 0.3 <= ts[back] < 0.35  # duration elapsed and the estimators produced min_fill estimates
    assert np.all(modes[back:] == int(anmpc.Mode.ANMPC))  # no immediate re-trip


def test_stays_in_excitation_without_new_estimates():
    cfg = anmpc.ControllerConfig(excitation_duration=0.1, excitation_amplitude=(0.0, 0.0))
    ctrl = anmpc.Controller(cfg)
    for k in range(500):
        ctrl.step(k * cfg.dt, [0.0, 0.0], [1.0, 0.0], [1.0, 0.0])
        assert ctrl.mode == anmpc.Mode.EXCITATION  # zero torque: every window is skipped


def test_velocity_trip():
    cfg = anmpc.ControllerConfig(trip_velocity=1.0)
    ctrl = anmpc.Controller(cfg)
    ctrl.step(0.0, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    ctrl.step(0.001, [0.002, 0.0], [0.002, 0.0], [0.002, 0.0])  # 2 rad/s
    assert ctrl.mode == anmpc.Mode.EXCITATION


def test_the_momentum_chain_excites_for_its_own_estimates_not_the_mode_filters():
    """The excitation waits for the chain's estimates (estimates_needed):
    the mode filters' fill is the paper chain's, and the momentum chain has
    no mode filter, so mode_min_fill changes nothing of its run (it made the
    excitation wait for 10^6 estimates, past the run's end, before)."""
    effects = anmpc.PlantEffects.tilted(np.radians(3.0), -2.1)  # drifts off its path at 13.5 s
    results = []
    for fill in (50, 10**6):
        config = anmpc.ControllerConfig.momentum_chain(on_lost_tracking="excite", mode_window=10**6,
                                                       mode_min_fill=fill)
        scenario = anmpc.scenarios.random(3, controller=config, effects=effects, fault="none",
                                          sensor=anmpc.Encoder(seed=3, counts_per_rev=2**16))
        results.append(anmpc.simulate(scenario))
    excited = results[0].mode == anmpc.Mode.EXCITATION
    assert excited.any() and not excited[-1]  # it left the excitation again
    np.testing.assert_array_equal(results[0].tau, results[1].tau)
