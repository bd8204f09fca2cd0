"""The controller's lifecycle, as a robot's control framework drives it
(configure -> activate -> update -> deactivate): a deactivated controller
commands nothing, and an activated one runs bit for bit as a fresh one."""

import numpy as np
import pytest

import anmpc


def paper_loop(controller, periods, start=0):
    """Torques of `periods` closed-loop periods on the simulated arm."""
    config = controller.config
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), config.dt)
    desired = anmpc.CosineTrajectory()
    plant.reset([*desired(0.0), 0.0, 0.0])
    torques = []
    for k in range(start, start + periods):
        t = k * config.dt
        tau = controller.update(t, plant.state[:2], desired(t), desired(t + config.horizon * config.dt))
        plant.step(tau)
        torques.append(tau)
    return np.array(torques)


@pytest.mark.parametrize("config", [anmpc.ControllerConfig(), anmpc.ControllerConfig.momentum_chain()],
                         ids=["paper", "momentum"])
def test_configure_and_activate_run_as_a_fresh_controller(config):
    hosted = anmpc.Controller()
    paper_loop(hosted, 300)  # some history, to be forgotten
    hosted.configure(config)
    assert not hosted.active and hosted.reason == anmpc.StopReason.inactive
    assert hosted.config == config
    hosted.activate(anmpc.ArmParams.nominal())
    assert hosted.active and hosted.mode == anmpc.Mode.ANMPC
    np.testing.assert_array_equal(paper_loop(hosted, 500), paper_loop(anmpc.Controller(config), 500))


def test_a_deactivated_controller_commands_nothing_until_activated():
    controller = anmpc.Controller(anmpc.ControllerConfig.momentum_chain())
    assert controller.active
    paper_loop(controller, 200)
    assert tuple(controller.deactivate()) == (0.0, 0.0)
    assert not controller.active
    assert controller.mode == anmpc.Mode.SAFE_STOP and controller.reason == anmpc.StopReason.inactive
    assert not paper_loop(controller, 100, start=200).any()
    controller.activate(anmpc.ArmParams.payload())
    assert controller.active and controller.estimate == anmpc.ArmParams.payload()
    assert np.abs(paper_loop(controller, 100)).max() > 0.0


def test_deactivate_overrides_a_fault_stop_and_activate_clears_it():
    controller = anmpc.Controller()
    controller.update(0.0, [np.nan, 0.0], [0.0, 0.0], [0.0, 0.0])
    assert controller.reason == anmpc.StopReason.non_finite_measurement and controller.active
    controller.deactivate()
    assert controller.reason == anmpc.StopReason.inactive
    controller.activate(anmpc.ArmParams.nominal())
    assert controller.reason == anmpc.StopReason.none


def test_a_refused_config_names_its_field_and_keeps_the_old_one():
    controller = anmpc.Controller()
    core = anmpc.ControllerConfig().to_core()
    core.horizon = 0
    with pytest.raises(ValueError, match="^horizon: "):
        anmpc._core.Controller.configure(controller, core)
    assert not controller.active and controller.config.horizon == 10
    with pytest.raises(ValueError, match="^config: "):
        controller.configure("momentum")


def test_lost_tracking_stops_the_momentum_chain_and_excites_the_paper_chain():
    # An arm that stays at 0 while the path steps to 1 rad at 0.5 s trips
    # both (trip_error 0.5 rad): the paper's chain excites, the real-sensor
    # preset stops with its reason and leaves the torque off from then on.
    results = {}
    for name, config in (("paper", anmpc.ControllerConfig()), ("momentum", anmpc.ControllerConfig.momentum_chain())):
        controller = anmpc.Controller(config)
        modes, reasons, torques = [], [], []
        for k in range(800):
            t = k * config.dt
            desired = (1.0 if t >= 0.5 else 0.0, 0.0)
            tau = controller.update(t, (0.0, 0.0), desired, desired)
            modes.append(controller.mode.name), reasons.append(controller.reason.name), torques.append(tau)
        results[name] = (modes, reasons, np.array(torques))
    modes, reasons, _ = results["paper"]
    assert "EXCITATION" in modes and "SAFE_STOP" not in modes
    modes, reasons, torques = results["momentum"]
    first = modes.index("SAFE_STOP")
    assert 500 <= first and reasons[first] == "tracking_lost" and "EXCITATION" not in modes
    assert np.all(torques[first:] == 0.0)
