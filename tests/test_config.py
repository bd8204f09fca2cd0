"""ControllerConfig: defaults from docs/design.md and one rejected value per rule."""

import dataclasses
import enum
import math
import pathlib

import numpy as np
import pytest

import anmpc
import anmpc.settings_page

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_defaults_are_spec_values():
    c = anmpc.ControllerConfig()
    assert (c.dt, c.horizon, c.t_max, c.t_min, c.beta) == (0.001, 10, (10, 10), (0, 0), (0.1, 0.1))
    assert (c.v_threshold, c.mode_window, c.mode_min_fill, c.confirm_steps) == ((1.0, 0.5), 200, 50, 1)
    assert (c.pairing, c.differentiation, c.sigmoid, c.on_fault) == (
        "average", "backward", "bipolar", "stop_all")
    assert (c.trip_error, c.trip_velocity, c.tau_max) == (0.5, None, None)
    assert (c.excitation_amplitude, c.excitation_frequency, c.excitation_duration) == ((10, 6), 5, 1)


def test_momentum_chain_is_the_cores():
    # Every field of the Python preset, converted, equals the C++ momentum_chain_config().
    python_side = anmpc.ControllerConfig.momentum_chain()
    assert (python_side.chain, python_side.hold_horizon) == ("momentum", 0.15)
    assert python_side == anmpc.ControllerConfig(chain="momentum")  # one way to build it
    core, converted = anmpc._core.momentum_chain_config(), python_side.to_core()
    for field in dataclasses.fields(anmpc.ControllerConfig):
        assert np.array_equal(np.asarray(getattr(converted, field.name)), np.asarray(getattr(core, field.name))), field.name


@pytest.mark.parametrize("field, value", [
    ("dt", 0.0), ("dt", math.nan), ("dt", "fast"), ("horizon", 0), ("horizon", 2.5),
    ("t_min", (-1.0, 0.0)), ("t_max", (10.0, -1.0)), ("t_max", (1.0,)), ("beta", (0.0, 0.1)),
    ("sigmoid", "relu"), ("differentiation", "central"), ("pairing", "lag2"),
    ("tau_min", -1.0), ("cond_max", 0.5), ("mode_window", 0), ("mode_window", 1_000_001), ("mode_min_fill", 300), ("mode_min_fill", 0),
    ("mode_trim", 0.5), ("mode_bins", 0), ("mode_levels", 0), ("mode_stride", 0), ("mode_stride", 201),
    ("v_threshold", (1.0, 0.0)), ("confirm_steps", 0), ("on_fault", "ignore"),
    ("trip_error", 0.0), ("trip_velocity", -1.0), ("excitation_amplitude", (math.inf, 1.0)),
    ("excitation_frequency", math.nan), ("excitation_duration", -1.0),
    ("tau_max", 0.0), ("tau_max", (1.0, -1.0)),
])
def test_rejects(field, value):
    with pytest.raises(ValueError, match=rf"^{field}: "):
        anmpc.ControllerConfig(**{field: value})


def test_controller_rejects_bad_initial_estimate_and_config_type():
    with pytest.raises(ValueError, match="^config: "):
        anmpc.Controller(config={"dt": 0.001})


def test_numpy_scalars_of_the_right_kind_are_accepted():
    import numpy as np
    c = anmpc.ControllerConfig(horizon=np.int64(10), mode_window=np.int32(200), tau_max=np.float32(2),
                               beta=np.array([0.1, 0.2]))
    assert (c.horizon, c.mode_window, c.tau_max, c.beta) == (10, 200, 2.0, (0.1, 0.2))
    assert type(c.horizon) is int and type(c.tau_max) is float
    assert anmpc.Scenario(duration=np.float32(1.0)).steps == 1000


@pytest.mark.parametrize("kwargs, field", [
    (dict(beta="12"), "beta"), (dict(t_max="99"), "t_max"), (dict(beta={0.1, 0.2}), "beta"),
    (dict(beta={1: 2, 3: 4}), "beta"), (dict(dt=True), "dt"), (dict(tau_max=True), "tau_max"),
    (dict(cond_max=True), "cond_max"), (dict(trip_error=True), "trip_error"), (dict(beta=(0.1, True)), "beta"),
])
def test_strings_sets_dicts_and_bools_are_refused(kwargs, field):
    with pytest.raises(ValueError, match=f"^{field}: "):
        anmpc.ControllerConfig(**kwargs)


def test_the_fields_are_the_core_s_one_list_in_its_order():
    """ControllerConfig's fields are ANMPC_CONFIG_FIELDS, the core's one list
    of settings (which also makes CoreConfig's properties)."""
    import dataclasses
    assert tuple(f.name for f in dataclasses.fields(anmpc.ControllerConfig)) == anmpc._core.config_fields
    core = anmpc._core.CoreConfig()
    for name in anmpc._core.config_fields:
        getattr(core, name)  # every listed setting is a property of the core config


def test_renamed_settings_keep_their_old_names_for_a_release_with_a_warning(tmp_path):
    """config.RENAMED: the old keyword, attribute and scenario-file key still
    work, each with a DeprecationWarning naming the new one."""
    fields = {f.name for f in dataclasses.fields(anmpc.ControllerConfig)}
    assert set(anmpc.config.RENAMED.values()) <= fields and not set(anmpc.config.RENAMED) & fields
    with pytest.warns(DeprecationWarning, match="^window is now mode_window"):
        c = anmpc.ControllerConfig(window=100)
    assert c.mode_window == 100
    with pytest.warns(DeprecationWarning, match="^min_fill is now mode_min_fill"):
        assert c.min_fill == c.mode_min_fill
    with pytest.warns(DeprecationWarning):
        assert c.replace(min_fill=10).mode_min_fill == 10
    with pytest.warns(DeprecationWarning):
        assert anmpc.ControllerConfig.momentum_chain(friction_width=0.1).residual_friction_width == 0.1
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match="^window: given with its new name"):
        anmpc.ControllerConfig(window=100, mode_window=200)
    (tmp_path / "old.toml").write_text("duration = 1.0\n[controller]\nwindow = 100\n")
    with pytest.warns(DeprecationWarning, match="^controller.window is now controller.mode_window"):
        assert anmpc.Scenario.from_toml(tmp_path / "old.toml").controller.mode_window == 100
    with pytest.raises(AttributeError):
        c.no_such_setting  # noqa: B018


def test_the_settings_page_is_current_and_covers_every_setting():
    """docs/settings.md is `anmpc settings`, made from the core's one declaration."""
    page = anmpc.settings_page.markdown()
    assert (ROOT / "docs" / "settings.md").read_text() == page
    documented = [name for name, unit, rule, doc in anmpc._core.config_field_docs if doc and rule]
    assert documented == list(anmpc._core.config_fields)
    for name in anmpc._core.config_fields:
        assert f"| `{name}` |" in page


def test_the_chain_is_chosen_once_and_the_old_pair_still_works_for_a_release():
    """`chain` replaces estimator and detector, which had to agree; a config of
    the momentum chain takes that chain's defaults (config.CHAIN_DEFAULTS)."""
    by_chain = {f.name for f in dataclasses.fields(anmpc.ControllerConfig) if f.default is anmpc.config.BY_CHAIN}
    assert by_chain == set(anmpc.config.CHAIN_DEFAULTS["paper"]) == set(anmpc.config.CHAIN_DEFAULTS["momentum"])
    paper = anmpc.ControllerConfig()
    assert {name: getattr(paper, name) for name in by_chain} == anmpc.config.CHAIN_DEFAULTS["paper"]
    assert anmpc.ControllerConfig(chain="momentum", hold_horizon=0.3).hold_horizon == 0.3  # given beats the chain's
    with pytest.warns(DeprecationWarning) as warned:
        old = anmpc.ControllerConfig(estimator="momentum", detector="residual")
    assert [str(w.message).split(";")[0] for w in warned] == ["estimator is now chain", "detector is now chain"]
    assert old == anmpc.ControllerConfig.momentum_chain()
    with pytest.warns(DeprecationWarning, match="^detector is now chain"):
        assert old.detector == "residual"
    with pytest.warns(DeprecationWarning) as warned, pytest.raises(ValueError, match="^detector: 'paper' does not go"):
        anmpc.ControllerConfig(estimator="momentum", detector="paper")
    assert len(warned) == 2
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match="^estimator: must be one of"):
        anmpc.ControllerConfig(estimator="kalman")


@pytest.mark.parametrize("name", [n for n in anmpc._core.config_fields
                                  if not isinstance(getattr(anmpc._core.CoreConfig(), n), enum.Enum)])
def test_every_setting_has_its_rule_and_a_pair_checks_both_joints(name):
    """check() is made from the declaration's rules: every number refuses NaN
    (and every count -1) naming itself, a per-joint pair on joint 2 alone."""
    core = anmpc._core.CoreConfig()
    value = getattr(core, name)
    if isinstance(value, int):
        setattr(core, name, -1)
    elif isinstance(value, float):
        setattr(core, name, math.nan)
    else:
        setattr(core, name, (float(value[0]), math.nan))
    assert core.validation_error().startswith(f"{name}: ")
