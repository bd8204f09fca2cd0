"""ControllerConfig: every parameter of the controller, validated at construction."""

from __future__ import annotations

import dataclasses
import functools
import math
import numbers
import warnings
from typing import Any, Dict, Mapping, Optional, Tuple, Union

import numpy as np

from . import _core

Pair = Tuple[float, float]
_CORE = _core.CoreConfig()  # the core's defaults

# The choices and their names are the core's enums.
_CORE_ENUMS = {
    "pairing": _core.Pairing,
    "differentiation": _core.Differentiation,
    "sigmoid": _core.Sigmoid,
    "on_fault": _core.OnFault,
    "chain": _core.ChainKind,
    "on_partial": _core.OnPartial,
    "law_actuator": _core.LawActuator,
    "on_lost_tracking": _core.OnLostTracking,
    "mode_method": _core.ModeMethod,
    "stop": _core.StopCategory,
}
# Each named setting's names, as the core's enum has them.
CHOICES = {name: tuple(enum.__members__) for name, enum in _CORE_ENUMS.items()}
_PAIRS = ("t_max", "t_min", "beta", "v_threshold", "excitation_amplitude", "theta_min", "theta_max",
          "residual_noise", "residual_static_torque")
# Bounds per joint that None leaves off (the core's inf) and a number sets for both joints.
_BOUNDS = ("tau_max", "velocity_max")
_INTS = ("horizon", "mode_window", "mode_min_fill", "mode_bins", "mode_levels", "mode_stride",
         "confirm_steps")


# Settings renamed on 2026-12-18 so that each name says its stage (mode_*,
# momentum_*, residual_*): until the next release the old keywords, attributes
# and scenario-file keys still work, with a DeprecationWarning naming the new one.
RENAMED = {
    "window": "mode_window",
    "min_fill": "mode_min_fill",
    "velocity_bandwidth": "momentum_velocity_bandwidth",
    "max_relative_error": "momentum_max_relative_error",
    "change_window": "momentum_change_window",
    "change_threshold": "momentum_change_threshold",
    "change_floor": "momentum_change_floor",
    "change_ratio": "momentum_change_ratio",
    "change_history": "momentum_change_history",
    "confirm_time": "residual_confirm_time",
    "partial_threshold": "residual_partial_threshold",
    "total_threshold": "residual_total_threshold",
    "noise_time": "residual_noise_time",
    "model_error": "residual_model_error",
    "payload_margin": "residual_payload_margin",
    "friction_width": "residual_friction_width",
    "refine_time": "residual_refine_time",
    "refit_wait": "residual_refit_wait",
    "ratio_agreement": "residual_ratio_agreement",
}


# The chain was chosen by two settings that had to agree; it is `chain` now.
# Their values, and the chain each chose:
CHAIN_SETTINGS = {"estimator": {"paper": "paper", "momentum": "momentum"},
                  "detector": {"paper": "paper", "residual": "momentum"}}


def _chain_from(key: str, value, settings: Mapping[str, Any], chosen: Dict[str, Any], where: str) -> None:
    """An old chain setting into `chosen["chain"]`, checked against the chain given otherwise."""
    warnings.warn(f"{where}{key} is now {where}chain; the old name goes in the next release",
                  DeprecationWarning, stacklevel=4)
    if value not in CHAIN_SETTINGS[key]:
        raise ValueError(f"{where}{key}: must be one of {tuple(CHAIN_SETTINGS[key])}, got {value!r}")
    chain = CHAIN_SETTINGS[key][value]
    if chosen.get("chain", settings.get("chain", chain)) != chain:
        raise ValueError(f"{where}{key}: {value!r} does not go with chain {chosen.get('chain', settings.get('chain'))!r}")
    chosen["chain"] = chain


def renamed(settings: Mapping[str, Any], where: str = "") -> Dict[str, Any]:
    """`settings` with every old name replaced by its new one (a DeprecationWarning
    each); an old name given with its new one too is a ValueError."""
    out: Dict[str, Any] = {}
    for key, value in settings.items():
        if key in CHAIN_SETTINGS:
            _chain_from(key, value, settings, out, where)
            continue
        new = RENAMED.get(key)
        if new is not None:
            warnings.warn(f"{where}{key} is now {where}{new}; the old name goes in the next release",
                          DeprecationWarning, stacklevel=3)
            if new in settings:
                raise ValueError(f"{where}{key}: given with its new name {new} too")
            key = new
        out[key] = value
    return out


def _is_number(value) -> bool:
    """A real number, numpy's included; not a bool."""
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def _as_pair(name: str, value) -> Pair:
    """Two numbers from a sequence (tuple, list, array); strings, sets and dicts are refused."""
    ordered = isinstance(value, (tuple, list, np.ndarray))
    if not ordered or not all(_is_number(v) for v in np.asarray(value, dtype=object).ravel()):
        raise ValueError(f"{name}: needs two numbers (joint 1, joint 2), got {value!r}")
    items = tuple(float(v) for v in np.asarray(value, dtype=object).ravel())
    if len(items) != 2:
        raise ValueError(f"{name}: needs two numbers (joint 1, joint 2), got {len(items)}")
    return items  # type: ignore[return-value]


def _as_int(name: str, value) -> int:
    """A whole number: an int (numpy's too) or a float with no fraction; not a bool."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) and not (
        isinstance(value, numbers.Real) and float(value).is_integer()
    ):
        raise ValueError(f"{name}: needs a whole number, got {value!r}")
    return int(value)


class _ByChain:
    """The default of a setting whose default is the chain's (CHAIN_DEFAULTS)."""

    def __repr__(self) -> str:
        return "<the chain's default>"


BY_CHAIN: Any = _ByChain()


@dataclasses.dataclass(frozen=True)
class ControllerConfig:
    """Controller parameters (docs/design.md §2-§9, Table III; each with its unit
    and meaning in docs/settings.md). Keyword-constructed, immutable.
    Every default is the C++ core's (`anmpc._core.CoreConfig()`).

    `horizon=None` is the core's 10 periods of 1 ms as periods of this `dt`
    (the horizon is a time: at dt = 0.1 ms, 10 periods made the paper's law
    flag a healthy arm within 1.5 s). `trip_velocity=None` disables the velocity trip; `tau_max=None` means no
    saturation, a number bounds both joints, a pair bounds each; `velocity_max` the same. `theta_min`,
    `theta_max` are pairs, -inf and inf for none (docs/design.md §7, "Limits"); `stop` is how a safe stop
    stops the joints that still work (docs/design.md §7, "Stops").
    """

    dt: float = _CORE.dt
    horizon: Optional[int] = None  # None: the core's horizon time (10 ms) in periods of dt
    t_min: Pair = tuple(_CORE.t_min)  # type: ignore[assignment]
    t_max: Pair = tuple(_CORE.t_max)  # type: ignore[assignment]
    beta: Pair = tuple(_CORE.beta)  # type: ignore[assignment]
    sigmoid: str = _CORE.sigmoid.name
    differentiation: str = _CORE.differentiation.name
    pairing: str = _CORE.pairing.name
    tau_min: float = _CORE.tau_min
    cond_max: float = _CORE.cond_max
    mode_window: int = _CORE.mode_window
    mode_min_fill: int = _CORE.mode_min_fill
    mode_trim: float = _CORE.mode_trim
    mode_bins: int = _CORE.mode_bins
    mode_levels: int = _CORE.mode_levels
    mode_stride: int = _CORE.mode_stride
    mode_method: str = _CORE.mode_method.name
    v_threshold: Pair = tuple(_CORE.v_threshold)  # type: ignore[assignment]
    confirm_steps: int = _CORE.confirm_steps
    on_fault: str = _CORE.on_fault.name
    trip_error: float = _CORE.trip_error
    trip_velocity: Optional[float] = None  # the core's inf
    excitation_amplitude: Pair = tuple(_CORE.excitation_amplitude)  # type: ignore[assignment]
    excitation_frequency: float = _CORE.excitation_frequency
    excitation_duration: float = _CORE.excitation_duration
    on_lost_tracking: str = BY_CHAIN  # type: ignore[assignment]
    tau_max: Union[None, float, Pair] = BY_CHAIN  # type: ignore[assignment]
    theta_min: Pair = BY_CHAIN  # type: ignore[assignment]
    theta_max: Pair = BY_CHAIN  # type: ignore[assignment]
    velocity_max: Union[None, float, Pair] = BY_CHAIN  # type: ignore[assignment]
    stop: str = BY_CHAIN  # type: ignore[assignment]
    stop_deceleration: float = _CORE.stop_deceleration

    # The estimation and detection chain: ("paper", "paper") or ("momentum",
    # "residual"); docs/design.md describes both. The momentum chain's times
    # are in seconds, so they hold for any dt.
    hold_horizon: float = BY_CHAIN  # type: ignore[assignment]
    law_actuator: str = _CORE.law_actuator.name
    chain: str = _CORE.chain.name
    on_partial: str = _CORE.on_partial.name
    momentum_velocity_bandwidth: float = _CORE.momentum_velocity_bandwidth
    momentum_block: float = _CORE.momentum_block
    momentum_span: float = _CORE.momentum_span
    momentum_memory: float = _CORE.momentum_memory
    momentum_min_pivot: float = _CORE.momentum_min_pivot
    momentum_max_relative_error: float = _CORE.momentum_max_relative_error
    momentum_min_speed: float = _CORE.momentum_min_speed
    momentum_min_rows: float = _CORE.momentum_min_rows
    momentum_change_window: float = _CORE.momentum_change_window
    momentum_change_threshold: float = _CORE.momentum_change_threshold
    momentum_change_floor: float = _CORE.momentum_change_floor
    momentum_change_ratio: float = _CORE.momentum_change_ratio
    momentum_change_history: float = _CORE.momentum_change_history
    momentum_prior: float = BY_CHAIN  # type: ignore[assignment]
    momentum_armature_sd: float = _CORE.momentum_armature_sd
    momentum_gravity_sd: float = _CORE.momentum_gravity_sd
    momentum_coulomb_sd: float = BY_CHAIN  # type: ignore[assignment]
    momentum_coulomb_width: float = _CORE.momentum_coulomb_width
    residual_bandwidth: float = _CORE.residual_bandwidth
    residual_window: float = _CORE.residual_window
    residual_confirm_time: float = _CORE.residual_confirm_time
    residual_partial_threshold: float = _CORE.residual_partial_threshold
    residual_total_threshold: float = _CORE.residual_total_threshold
    residual_min_torque: float = _CORE.residual_min_torque
    residual_noise: Pair = tuple(_CORE.residual_noise)  # type: ignore[assignment]
    residual_noise_time: float = _CORE.residual_noise_time
    residual_model_error: float = _CORE.residual_model_error
    residual_significance: float = _CORE.residual_significance
    residual_explained: float = _CORE.residual_explained
    residual_quiet: float = _CORE.residual_quiet
    residual_payload_margin: float = _CORE.residual_payload_margin
    residual_friction_width: float = BY_CHAIN  # type: ignore[assignment]
    residual_static_torque: Pair = BY_CHAIN  # type: ignore[assignment]
    residual_static_speed: float = _CORE.residual_static_speed
    residual_refine_time: float = _CORE.residual_refine_time
    residual_refit_wait: float = _CORE.residual_refit_wait
    residual_ratio_agreement: float = _CORE.residual_ratio_agreement

    def __post_init__(self) -> None:
        if self.chain not in CHOICES["chain"]:
            raise ValueError(f"chain: must be one of {CHOICES['chain']}, got {self.chain!r}")
        for name, value in CHAIN_DEFAULTS[self.chain].items():
            if getattr(self, name) is BY_CHAIN:
                object.__setattr__(self, name, value)
        if self.horizon is None:
            # What scales with the period: the law looks as far ahead in time at any dt.
            horizon_time = _CORE.horizon * _CORE.dt
            dt_ok = _is_number(self.dt) and math.isfinite(self.dt) and self.dt > 0
            object.__setattr__(self, "horizon", max(1, round(horizon_time / self.dt)) if dt_ok else 1)
        for name in _PAIRS:
            object.__setattr__(self, name, _as_pair(name, getattr(self, name)))
        for name in _INTS:
            object.__setattr__(self, name, _as_int(name, getattr(self, name)))
        for name, options in CHOICES.items():
            if getattr(self, name) not in options:
                raise ValueError(f"{name}: must be one of {options}, got {getattr(self, name)!r}")
        for name in _BOUNDS:
            if getattr(self, name) is not None and not _is_number(getattr(self, name)):
                object.__setattr__(self, name, _as_pair(name, getattr(self, name)))
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name not in CHOICES and field.name not in _PAIRS and value is not None and not isinstance(value, tuple):
                if not _is_number(value):
                    raise ValueError(f"{field.name}: needs a number, got {value!r}")
                object.__setattr__(self, field.name, int(value) if field.name in _INTS else float(value))
        error = self.to_core().validation_error()
        if error:
            raise ValueError(error)

    def to_core(self) -> _core.CoreConfig:
        """The plain C++ struct the controller and simulator take."""
        core = _core.CoreConfig()
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name in _CORE_ENUMS:
                value = getattr(_CORE_ENUMS[field.name], value)
            elif field.name == "trip_velocity":
                value = math.inf if value is None else float(value)
            elif field.name in _BOUNDS:
                value = (math.inf, math.inf) if value is None else value
                value = (float(value), float(value)) if isinstance(value, (int, float)) else value
            try:
                setattr(core, field.name, value)
            except TypeError:
                raise ValueError(f"{field.name}: needs a number, got {value!r}") from None
        return core

    def __getattr__(self, name: str):
        # Only for names that are not fields: the renamed ones, for one release.
        if name in CHAIN_SETTINGS:
            warnings.warn(f"{name} is now chain; the old name goes in the next release",
                          DeprecationWarning, stacklevel=2)
            return next(v for v, chain in CHAIN_SETTINGS[name].items() if chain == self.chain)
        if name not in RENAMED:
            raise AttributeError(f"'ControllerConfig' has no attribute {name!r}")
        warnings.warn(f"{name} is now {RENAMED[name]}; the old name goes in the next release",
                      DeprecationWarning, stacklevel=2)
        return getattr(self, RENAMED[name])

    def replace(self, **changes) -> "ControllerConfig":
        return dataclasses.replace(self, **renamed(changes))

    @classmethod
    def momentum_chain(cls, **changes) -> "ControllerConfig":
        """`ControllerConfig(chain="momentum", **changes)`: the momentum chain
        for real encoders, with its own defaults (CHAIN_DEFAULTS; docs/design.md).
        Every setting is in seconds, the horizon too (unless given), so it holds at any `dt`."""
        return cls(**{"chain": "momentum", **renamed(changes)})


def _accepting_old_names(init):
    """The dataclass's __init__, taking the renamed settings' old keywords too."""
    @functools.wraps(init)
    def __init__(self, *args, **kwargs):
        init(self, *args, **renamed(kwargs))
    return __init__


ControllerConfig.__init__ = _accepting_old_names(ControllerConfig.__init__)  # type: ignore[method-assign]


def _python_value(name: str, value):
    """A core setting's value as ControllerConfig holds it."""
    if name in _CORE_ENUMS:
        return value.name
    if name in _BOUNDS:
        return None if np.isinf(value).all() else tuple(float(v) for v in value)
    if name in _PAIRS:
        return tuple(float(v) for v in value)
    return value


def _chain_defaults() -> Dict[str, Dict[str, Any]]:
    """Per chain, the defaults of the settings the core's momentum_chain_config()
    sets apart from the paper's: the real-sensor chain's own defaults."""
    momentum = _core.momentum_chain_config()
    apart = [name for name in _core.config_fields if name != "chain"
             and not np.array_equal(np.asarray(getattr(momentum, name)), np.asarray(getattr(_CORE, name)))]
    return {"paper": {name: _python_value(name, getattr(_CORE, name)) for name in apart},
            "momentum": {name: _python_value(name, getattr(momentum, name)) for name in apart}}


# The settings whose default is the chain's (their fields default to BY_CHAIN):
# ControllerConfig(chain="momentum") is the real-sensor preset, and so is
# ControllerConfig.momentum_chain().
CHAIN_DEFAULTS = _chain_defaults()
# What the momentum chain sets apart from the paper's defaults.
MOMENTUM_CHAIN = {"chain": "momentum", **CHAIN_DEFAULTS["momentum"]}
