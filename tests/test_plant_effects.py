"""A real arm's effects in the simulated plant (anmpc.PlantEffects), against a
second physics engine (MuJoCo: rotor inertia, gravity, damping, the lag as a
filter actuator) and closed forms (friction, which MuJoCo models as a soft
constraint); the actuator's delay, limit and noise exactly."""

import dataclasses
import math

import numpy as np
import pytest

import anmpc
from conftest import TABLE_II

DT, SUBSTEPS = 1e-3, 4
PHYSICAL = anmpc.ArmParams.from_physical(**TABLE_II)


def torques(periods, seed=7):
    """A smooth, joint-exciting open-loop torque sequence, N m."""
    t = np.arange(periods) * DT
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0, 2 * np.pi, 4)
    return np.column_stack([0.3 * np.sin(2 * np.pi * 0.8 * t + phase[0]) + 0.1 * np.sin(2 * np.pi * 2.3 * t + phase[1]),
                            0.12 * np.sin(2 * np.pi * 1.1 * t + phase[2]) + 0.05 * np.sin(2 * np.pi * 3.1 * t + phase[3])])


def run_plant(effects, tau, start=(0.3, -0.4, 0.0, 0.0), params=PHYSICAL):
    plant = anmpc.Plant(params, DT, SUBSTEPS, effects=effects)
    plant.reset(np.array(start, float))
    states, applied = [], []
    for row in tau:
        states.append(plant.step(row).copy())
        applied.append(plant.applied_torque.copy())
    return np.array(states), np.array(applied)


# ------------------------------------------------------------------- MuJoCo

def mjcf(armature=(0.0, 0.0), gravity=False, lag=0.0):
    t = TABLE_II
    actuator = (f'<general joint="j{j}" dyntype="filter" dynprm="{lag}" gainprm="1" biasprm="0 0 0"/>'
                if lag > 0 else f'<motor joint="j{j}" gear="1"/>' for j in (1, 2))
    return f"""
<mujoco>
  <option gravity="0 {-9.81 if gravity else 0} 0" integrator="RK4" timestep="{DT / SUBSTEPS}"/>
  <worldbody>
    <body name="link1">
      <joint name="j1" type="hinge" axis="0 0 1" damping="{t['mu1']}" armature="{armature[0]}"/>
      <inertial pos="{t['lc1']} 0 0" mass="{t['m1']}" diaginertia="{t['I1']/2} {t['I1']/2} {t['I1']}"/>
      <body name="link2" pos="{t['l1']} 0 0">
        <joint name="j2" type="hinge" axis="0 0 1" damping="{t['mu2']}" armature="{armature[1]}"/>
        <inertial pos="{t['lc2']} 0 0" mass="{t['m2']}" diaginertia="{t['I2']/2} {t['I2']/2} {t['I2']}"/>
      </body>
    </body>
  </worldbody>
  <actuator>{''.join(actuator)}</actuator>
</mujoco>"""


def run_mujoco(tau, start=(0.3, -0.4, 0.0, 0.0), **model):
    mujoco = pytest.importorskip("mujoco")
    m = mujoco.MjModel.from_xml_string(mjcf(**model))
    d = mujoco.MjData(m)
    d.qpos[:], d.qvel[:] = start[:2], start[2:]
    states = []
    for row in tau:
        d.ctrl[:] = row
        for _ in range(SUBSTEPS):
            mujoco.mj_step(m, d)
        states.append(np.concatenate([d.qpos, d.qvel]))
    return np.array(states)


MUJOCO_CASES = {
    "damping only": (dict(), anmpc.PlantEffects(torque_limit=1e300)),  # the physical path, no effect
    "armature": (dict(armature=(0.01, 0.02)), anmpc.PlantEffects(armature=(0.01, 0.02))),
    "gravity": (dict(gravity=True), anmpc.PlantEffects.tilted(math.pi / 2, -math.pi / 2)),
    "actuator lag": (dict(lag=0.002), anmpc.PlantEffects(actuator_lag=0.002)),
    "all of them": (dict(armature=(0.01, 0.02), gravity=True, lag=0.002),
                    anmpc.PlantEffects.tilted(math.pi / 2, -math.pi / 2, armature=(0.01, 0.02), actuator_lag=0.002)),
}


@pytest.mark.long
@pytest.mark.parametrize("case", sorted(MUJOCO_CASES))
def test_the_arm_with_effects_follows_mujoco_open_loop(case):
    model, effects = MUJOCO_CASES[case]
    tau = torques(2000) * (4.0 if model.get("gravity") else 1.0)  # against gravity, more torque
    ours, _ = run_plant(effects, tau)
    theirs = run_mujoco(tau, **model)
    # MuJoCo integrates the filter actuator by RK4, the plant solves the lag
    # exactly: with a lag, the gap is RK4's error at h / lag = 1/8.
    assert np.abs(ours[:, :2] - theirs[:, :2]).max() <= (1e-8 if model.get("lag") else 1e-9)
    assert np.abs(ours[:, :2] - ours[0, :2]).max() > 0.05  # the arm moved


def test_a_lag_shorter_than_the_substep_is_stable():
    """An explicit step on the lag diverges for lag < h / 2.8 (here h / 3; it
    did, to NaN in a realistic sweep): solved exactly, the arm moves nearly as
    with no lag (an 83 us lag shifts 2 s of motion by a few 1e-4 rad)."""
    tau = torques(2000)
    lagged, _ = run_plant(anmpc.PlantEffects(actuator_lag=DT / SUBSTEPS / 3), tau)
    instant, _ = run_plant(None, tau)
    assert np.abs(lagged[:, :2] - instant[:, :2]).max() < 1e-3


def test_the_physical_path_without_an_effect_is_the_ideal_plant():
    """A torque limit no torque reaches runs the effects' integrator, which
    must then agree with the ideal plant's to round-off."""
    tau = torques(2000)
    ideal, applied = run_plant(None, tau)
    physical, applied_physical = run_plant(anmpc.PlantEffects(torque_limit=1e300), tau)
    np.testing.assert_allclose(physical, ideal, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(applied, tau)
    np.testing.assert_array_equal(applied_physical, tau)


# ------------------------------------------------------ friction, closed forms

FRICTION = (0.2, 0.1)


def test_a_joint_held_by_friction_does_not_move():
    tau = np.tile([0.19, -0.09], (1000, 1))  # below (0.2, 0.1): and the still arm's coupling is nil
    states, _ = run_plant(anmpc.PlantEffects(coulomb=FRICTION), tau, start=(0.3, -0.4, 0.0, 0.0))
    assert np.abs(states[:, :2] - [0.3, -0.4]).max() <= 1e-9
    assert not states[:, 2:].any()


def test_a_still_arm_released_just_above_friction_moves():
    tau = np.tile([0.202, 0.0], (200, 1))  # 1 % above joint 1's friction
    states, _ = run_plant(anmpc.PlantEffects(coulomb=FRICTION), tau, start=(0.3, -0.4, 0.0, 0.0))
    assert states[-1, 0] - 0.3 > 1e-6 and states[-1, 2] > 0.0


def kinetic_energy(params, armature, state):
    m = anmpc.mass_matrix(params, state[1]) + np.diag(armature)
    return 0.5 * state[2:] @ m @ state[2:]


def test_a_sliding_arm_s_power_balance_holds():
    """dE/dt = tau . w - mu w^2 - f |w| per joint, while neither joint stops."""
    effects = anmpc.PlantEffects(coulomb=FRICTION, armature=(0.01, 0.005))
    plant = anmpc.Plant(PHYSICAL, DT, 16, effects=effects)
    plant.reset(np.array([0.3, -0.4, 3.0, -2.0]))
    tau = np.array([0.4, -0.15])
    mu, f = np.array([PHYSICAL.mu1, PHYSICAL.mu2]), np.array(FRICTION)
    states = [plant.state.copy()]
    for _ in range(100):  # 0.1 s, both joints slide all along
        states.append(plant.step(tau).copy())
    states = np.array(states)
    assert np.all(np.sign(states[:, 2:]) == np.sign(states[0, 2:]))
    w = states[:, 2:]
    power = w @ tau - (mu * w**2).sum(axis=1) - (f * np.abs(w)).sum(axis=1)
    work = np.trapezoid(power, dx=DT)
    change = kinetic_energy(PHYSICAL, effects.armature, states[-1]) - kinetic_energy(PHYSICAL, effects.armature, states[0])
    assert change == pytest.approx(work, rel=1e-5)


@pytest.mark.parametrize("coulomb, periods", [((0.2, 1.0), 500), ((0.05, 0.05), 3000)])
def test_a_joint_that_stops_sticks(coulomb, periods):
    """A joint coasting against friction with no torque comes to rest and
    stays. With the friction's direction taken at each RK4 stage, the small
    friction's joint crept at 1.4e-5 rad/s for good instead (until 2026-12-25)."""
    states, _ = run_plant(anmpc.PlantEffects(coulomb=coulomb), np.zeros((periods, 2)), start=(0.0, 0.0, 1.0, 0.0))
    stopped = np.flatnonzero(states[:, 2] == 0.0)
    assert stopped.size and np.all(states[stopped[0]:, 2] == 0.0)
    assert np.ptp(states[stopped[0]:, 0]) == 0.0


# --------------------------------------------------- the actuator, exactly

def test_delay_limit_and_gain_act_on_the_command_exactly():
    tau = torques(300)
    effects = anmpc.PlantEffects(torque_delay=3, torque_limit=(0.25, 0.1))
    plant = anmpc.Plant(PHYSICAL, DT, SUBSTEPS, effects=effects)
    plant.reset(np.array([0.3, -0.4, 0.0, 0.0]))
    plant.set_fault_gains(1.0, 0.5)
    applied = []
    for row in tau:
        plant.step(row)
        applied.append(plant.applied_torque.copy())
    delayed = np.vstack([np.zeros((3, 2)), tau[:-3]])
    expected = np.clip(delayed, [-0.25, -0.1], [0.25, 0.1]) * [1.0, 0.5]
    np.testing.assert_array_equal(np.array(applied), expected)


def test_torque_noise_is_a_pure_function_of_its_seed():
    tau = np.zeros((20000, 2))
    _, a = run_plant(anmpc.PlantEffects(torque_noise=0.02, seed=5), tau)
    _, b = run_plant(anmpc.PlantEffects(torque_noise=0.02, seed=5), tau)
    _, c = run_plant(anmpc.PlantEffects(torque_noise=0.02, seed=6), tau)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    np.testing.assert_allclose(a.std(axis=0), 0.02, rtol=0.03)  # 20,000 draws per joint
    assert abs(np.corrcoef(a[:, 0], a[:, 1])[0, 1]) < 0.03


def test_tilted_computes_gravity_from_the_arm():
    effects = anmpc.PlantEffects.tilted(math.radians(2.0), 0.3)
    pull = 9.81 * math.sin(math.radians(2.0))
    assert effects.gravity == pytest.approx((pull * (0.990 * 0.0404 + 0.687 * 0.243), pull * 0.687 * 0.0911))
    assert effects.gravity_direction == 0.3


@pytest.mark.parametrize("kwargs, match", [
    (dict(coulomb=(-0.1, 0.0)), r"^coulomb: must be finite and >= 0"),
    (dict(armature=(0.0, math.nan)), r"^armature: "),
    (dict(actuator_lag=-1e-3), r"^actuator_lag: "),
    (dict(torque_delay=65), r"^torque_delay: must be in \[0, 64\]"),
    (dict(torque_delay=1.5), r"^torque_delay: needs a whole number"),
    (dict(torque_noise=math.inf), r"^torque_noise: "),
    (dict(torque_limit=0.0), r"^torque_limit: must be > 0"),
    (dict(gravity="up"), r"^gravity: needs two numbers"),
])
def test_bad_effects_are_refused_by_name(kwargs, match):
    with pytest.raises(ValueError, match=match):
        anmpc.PlantEffects(**kwargs)


# ------------------------------------------------------------ in a scenario

def test_a_scenario_with_effects_runs_logs_what_the_arm_received_and_round_trips(tmp_path):
    effects = anmpc.PlantEffects(coulomb=(0.05, 0.02), actuator_lag=0.001, torque_limit=5.0)
    scenario = dataclasses.replace(anmpc.scenarios.paper(duration=3.0, fault_time=None), effects=effects)
    result = anmpc.simulate(scenario)
    assert np.abs(result.tau_applied).max() <= 5.0
    # The lag's closed form: over a period of constant command u, from d0,
    # d(t) = u + (d0 - u) e^(-t / lag), whose mean is u + (d0 - u) lag/dt (1 - e^(-dt/lag)).
    lag, decay = effects.actuator_lag, math.exp(-DT / effects.actuator_lag)
    u = np.clip(result.tau, -5.0, 5.0)
    d0, expected = np.zeros(2), []
    for row in u:
        expected.append(row + (d0 - row) * lag / DT * (1 - decay))
        d0 = row + (d0 - row) * decay
    np.testing.assert_allclose(result.tau_applied, np.array(expected), rtol=0, atol=1e-12)
    scenario.to_toml(tmp_path / "s.toml")
    again = anmpc.Scenario.from_toml(tmp_path / "s.toml")
    assert again.effects == effects and again.to_dict() == scenario.to_dict()
    np.testing.assert_array_equal(anmpc.simulate(again).tau, result.tau)
    ideal = anmpc.simulate(anmpc.scenarios.paper(duration=3.0, fault_time=None))
    np.testing.assert_array_equal(ideal.tau_applied, ideal.tau)


def test_a_drawn_tilt_carries_a_point_mass_payload_s_weight_while_it_is_held():
    # Some seed's run holds a point mass; the plant's gravity with it is the
    # tilt's on the arm whose link 2 holds the mass (its combined mass and
    # centre of mass, as with_point_mass combines them), and back after.
    for seed in range(200):
        scenario = anmpc.scenarios.random(seed, effects="realistic")
        if scenario.meta["payload"] == "point_mass" and scenario.meta["payload_end"] < scenario.duration:
            break
    meta, t = scenario.meta, TABLE_II
    mass, position = meta["payload_mass"], meta["payload_position"]
    pull = scenario.effects.gravity[1] / (t["m2"] * t["lc2"])
    m2 = t["m2"] + mass
    holding = anmpc.PlantEffects.tilted(math.asin(pull / 9.81), 0.0, m2=m2,
                                        lc2=(t["m2"] * t["lc2"] + mass * position) / m2)
    grip, release = [e for e in scenario.events if isinstance(e, anmpc.ParamChange)]
    # rel 1e-9: the mass is recovered from differences of the lumped parameters.
    assert grip.gravity == pytest.approx(holding.gravity, rel=1e-9)
    assert release.gravity == pytest.approx(scenario.effects.gravity, rel=1e-12)
    none = anmpc.scenarios.random(seed, effects="none")
    assert all(e.gravity is None for e in none.events if isinstance(e, anmpc.ParamChange))


def test_gravity_set_by_an_event_is_the_plant_s_gravity_from_then_on():
    # An ideal plant given gravity by an event at t = 0 runs as one built with it.
    gravity = (0.12, 0.03)
    base = anmpc.scenarios.paper(duration=1.0, fault_time=None, payload_interval=None)
    built = dataclasses.replace(base, effects=anmpc.PlantEffects(gravity=gravity))
    by_event = dataclasses.replace(base, events=(anmpc.ParamChange(0.0, anmpc.ArmParams.nominal(), gravity),))
    np.testing.assert_array_equal(anmpc.simulate(by_event).theta, anmpc.simulate(built).theta)
    with pytest.raises(ValueError, match=r"^events: ParamChange.gravity must be finite"):
        anmpc.ParamChange(0.0, anmpc.ArmParams.nominal(), (math.nan, 0.0))
