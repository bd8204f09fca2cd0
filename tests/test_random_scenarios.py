"""scenarios.random: a pure function of its arguments, drawing within the stated ranges."""

import dataclasses
import math

import numpy as np
import pytest

import anmpc
from anmpc import scenarios

SEEDS = range(60)


def draws(**kwargs):
    return [scenarios.random(seed, **kwargs) for seed in SEEDS]


def test_same_arguments_same_scenario():
    a, b = scenarios.random(42), scenarios.random(42)
    assert a.meta == b.meta and a.events == b.events
    t = np.linspace(0, 30, 3001)
    np.testing.assert_array_equal(a.desired.sample(t), b.desired.sample(t))
    assert scenarios.random(43).meta != a.meta


def test_cosine_family_ranges():
    for s in draws(family="cosine"):
        assert s.meta["family"] == "cosine"
        assert np.all((0.2 <= s.desired.amplitude) & (s.desired.amplitude <= 1.0))
        assert np.all((0.2 <= s.desired.frequency) & (s.desired.frequency <= 1.0))


def test_sines_family_starts_at_rest_and_sums_three_sines():
    for s in draws(family="sines")[:20]:
        assert s.desired.amplitude.shape == (3, 2)
        h = 1e-4
        assert np.abs(s.desired(h) - s.desired(0.0)).max() / h < 1e-6


def test_point_to_point_moves_and_rests():
    for s in draws(family="point_to_point"):
        t, q = s.desired.t, s.desired.theta
        assert t[0] == 0.0 and t[-1] >= s.duration
        assert np.abs(q).max() <= 1.0
        spans = np.diff(t)
        rests, moves = spans[0::2], spans[1::2]
        assert np.all(q[0::2][:len(rests)] == q[1::2][:len(rests)])  # rests hold the target
        assert np.all((0.2 <= rests) & (rests <= 2.0)) and np.all((0.4 <= moves) & (moves <= 2.0))


def test_mixed_draws_every_family_and_fault_kind_about_equally():
    metas = [scenarios.random(seed).meta for seed in range(600)]
    for key, options in (("family", scenarios.FAMILIES), ("fault", scenarios.FAULT_KINDS),
                         ("payload", scenarios.PAYLOAD_KINDS)):
        counts = np.array([sum(m[key] == o for m in metas) for o in options])
        assert np.all(np.abs(counts - 200) < 4 * math.sqrt(600 * (1 / 3) * (2 / 3))), (key, counts)


def test_faults_within_their_window_and_ranges():
    for s in draws(fault="any"):
        m = s.meta
        faults = [e for e in s.events if isinstance(e, anmpc.ActuatorFault)]
        if m["fault"] == "none":
            assert not faults
            continue
        (f,) = faults
        assert 5.0 <= f.t <= s.duration - 2.0 and f.joint in (1, 2)
        assert (f.t, f.joint, f.gain) == (m["fault_time"], m["fault_joint"], m["fault_gain"])
        assert f.gain == 0.0 if m["fault"] == "total" else 0.1 <= f.gain <= 0.9


def test_point_mass_payload_matches_the_closed_form():
    # A point mass m at r on link 2 adds m (l1^2 + r^2), m r^2 and m l1 r to c1, c2, c3.
    l1 = scenarios.TABLE_II["l1"]
    nominal = anmpc.ArmParams.nominal().to_array()
    for m, r in [(0.2, 0.1), (1.5, 0.266), (0.7, 0.18)]:
        got = scenarios.with_point_mass(m, r).to_array()
        expected = nominal + np.array([m * (l1**2 + r**2), m * r**2, m * l1 * r, 0.0, 0.0])
        np.testing.assert_allclose(got, expected, rtol=5e-3)  # Table II's values are rounded
    for s in draws():
        m = s.meta
        changes = [e for e in s.events if isinstance(e, anmpc.ParamChange)]
        if m["payload"] == "none":
            assert not changes
        else:
            assert changes[0].t == m["payload_start"]
        if m["payload"] == "point_mass":
            assert 0.2 <= m["payload_mass"] <= 1.5
            assert changes[0].params == scenarios.with_point_mass(m["payload_mass"], m["payload_position"])


def test_sensor_and_controller_are_passed_through():
    sensor = anmpc.Encoder(counts_per_rev=2**14, seed=5)
    config = anmpc.ControllerConfig(mode_window=100)
    s = scenarios.random(5, sensor=sensor, controller=config, duration=10.0)
    assert s.sensor == sensor and s.controller == config and s.duration == 10.0


@pytest.mark.parametrize("kwargs, field", [
    (dict(family="circles"), "family"),
    (dict(fault="some"), "fault"),
    (dict(duration=6.0), "duration"),
    (dict(seed=-1), "seed"),
    (dict(seed=1.5), "seed"),
])
def test_random_rejects(kwargs, field):
    kwargs.setdefault("seed", 0)
    with pytest.raises(ValueError, match=f"^{field}: "):
        scenarios.random(**kwargs)


def test_short_runs_without_a_fault_are_allowed():
    s = scenarios.random(3, fault="none", duration=2.0)
    assert s.meta["fault"] == "none" and anmpc.simulate(s).t.shape == (2000,)


def test_an_initial_error_draws_a_wrong_but_physical_model_and_nothing_else():
    exact = anmpc.scenarios.random(11)
    assert exact.initial_estimate == anmpc.ArmParams.nominal() and exact.meta["initial_error"] == 0.0
    nominal = anmpc.ArmParams.nominal().to_array()
    for seed in range(40):
        wrong = anmpc.scenarios.random(seed, initial_error=0.3)
        ratio = wrong.initial_estimate.to_array() / nominal
        assert np.all(np.abs(ratio - 1.0) <= 0.3) and np.abs(ratio - 1.0).max() > 0.01
        c1, c2, c3, mu1, mu2 = wrong.initial_estimate.to_array()
        assert min(c1, c2, mu1, mu2) > 0 and c1 * c2 - c2**2 - c3**2 > 0  # M positive definite for every theta2
        same = anmpc.scenarios.random(seed)
        assert wrong.events == same.events  # the scenario's own draws are those of e = 0
        assert {k: v for k, v in wrong.meta.items() if not k.startswith("initial")} == \
               {k: v for k, v in same.meta.items() if not k.startswith("initial")}
        assert [wrong.meta[f"initial_{p}"] for p in ("c1", "c2", "c3", "mu1", "mu2")] == \
               list(wrong.initial_estimate.to_array())
    with pytest.raises(ValueError, match="^initial_error: "):
        anmpc.scenarios.random(0, initial_error=1.5)


def test_realistic_effects_are_drawn_in_their_ranges_and_recorded():
    for seed in range(30):
        real = anmpc.scenarios.random(seed, effects="realistic")
        e = real.effects
        assert all(0.0 <= c <= 0.2 for c in e.coulomb) and all(0.0 <= a <= 0.02 for a in e.armature)
        assert 0.0 <= e.actuator_lag <= 0.003 and e.torque_delay in (0, 1) and 0.0 <= e.torque_noise <= 0.02
        most = 9.81 * math.sin(math.radians(3.0)) * (0.990 * 0.0404 + 0.687 * 0.243)
        assert 0.0 <= e.gravity[0] <= most
        assert real.meta["effects"] == "realistic" and real.meta["effect_torque_delay"] == e.torque_delay
        assert real.meta["effect_coulomb_j2"] == e.coulomb[1]
        ideal = anmpc.scenarios.random(seed)
        # A stream apart: the same events, a payload's weight in the plant's gravity aside.
        without_weight = [dataclasses.replace(e, gravity=None) if isinstance(e, anmpc.ParamChange) else e
                          for e in real.events]
        assert ideal.effects is None and tuple(without_weight) == ideal.events
        assert anmpc.scenarios.random(seed, effects="realistic").effects == e  # a pure function
    with pytest.raises(ValueError, match="^effects: "):
        anmpc.scenarios.random(0, effects="rough")
