"""The closed loop written as a plain Python loop over Plant.step and
Controller.step: a second implementation of anmpc.simulate's loop."""

import math

import numpy as np

import anmpc


def run(scenario, record_filtered=False):
    cfg = scenario.controller
    plant = anmpc.Plant(scenario.plant_params, scenario.dt, scenario.substeps)
    ctrl = anmpc.Controller(cfg, scenario.initial_estimate)
    desired = scenario.desired
    plant.reset([*desired(0.0), 0.0, 0.0])
    events = list(scenario.events)
    n = scenario.steps
    out = {k: np.zeros((n, 2)) for k in ("theta", "tau", "v")}
    out["estimate"] = np.zeros((n, 5))
    out["fault"] = np.zeros((n, 2), bool)
    out["mode"] = np.zeros(n, int)
    if record_filtered:
        out["filtered_p1"] = np.zeros((n, 4))
        out["filtered_p2"] = np.zeros((n, 3))
    gains = [1.0, 1.0]
    for k in range(n):
        while events and math.ceil(events[0].t / scenario.dt - 1e-9) <= k:
            e = events.pop(0)
            if isinstance(e, anmpc.ParamChange):
                plant.set_params(e.params)
            else:
                gains[e.joint - 1] = e.gain
                plant.set_fault_gains(*gains)
        t = k * scenario.dt
        theta = plant.state[:2]
        tau = ctrl.step(t, theta, desired(t), desired(t + cfg.horizon * cfg.dt))
        out["theta"][k], out["tau"][k], out["v"][k] = theta, tau, ctrl.v
        out["estimate"][k] = ctrl.estimate.to_array()
        out["fault"][k] = ctrl.fault
        out["mode"][k] = int(ctrl.mode)
        if record_filtered:
            out["filtered_p1"][k], out["filtered_p2"][k] = ctrl.filtered_estimate
        plant.step(tau)
    return out
