"""Scenarios as plain dicts and TOML files: `Scenario.to_dict()`,
`Scenario.from_dict()`, `load()` and `dumps()`.

The dict holds only numbers, strings, lists and tables, so it is TOML, JSON
and a npz attribute alike. A written file records every controller setting,
so a run can be repeated from its own folder; a user's file may give any
subset (the rest take their defaults). Unknown keys and bad values raise
ValueError naming the key, e.g. "controller.horizn: unknown key".
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
import re
import sys
from typing import Any, Dict, Mapping

import numpy as np

from . import _core
from .arm_model import ArmModel
from .config import ControllerConfig, renamed
from .events import ActuatorFault, ParamChange, SensorFault
from .plant import PlantEffects
from .sensor import Encoder

PARAM_KEYS = ("c1", "c2", "c3", "mu1", "mu2")
# Trajectory kind -> class and the names of its constructor's arguments, in order.
TRAJECTORIES = {
    "cosine": (_core.CosineTrajectory, ("amplitude", "frequency", "offset")),
    "sampled": (_core.SampledTrajectory, ("t", "theta")),
    "waypoint": (_core.WaypointTrajectory, ("t", "theta")),
    "sine_sum": (_core.SineSumTrajectory, ("offset", "amplitude", "frequency", "phase", "ramp_time")),
}
# Event kind -> class; the fields are the dataclass's.
EVENTS = {"param_change": ParamChange, "actuator_fault": ActuatorFault, "sensor_fault": SensorFault}
# Named parameter sets a file may give instead of a table.
NAMED_PARAMS = {"nominal": _core.ArmParams.nominal, "payload": _core.ArmParams.payload}
SCENARIO_KEYS = ("duration", "dt", "substeps", "plant_params", "initial_estimate", "desired",
                 "controller", "sensor", "effects", "model", "events", "meta")
# The scenario's optional parts that are a dataclass each, a table of its fields.
OPTIONAL_TABLES = {"sensor": Encoder, "effects": PlantEffects, "model": ArmModel}


# ---------------------------------------------------------------- to a dict

def _plain(value: Any) -> Any:
    """numpy arrays and scalars, tuples -> lists and Python numbers."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items() if v is not None}
    if isinstance(value, np.generic):
        return value.item()
    return value


def params_to_dict(params: _core.ArmParams) -> Dict[str, float]:
    return dict(zip(PARAM_KEYS, (float(v) for v in params.to_array())))


def trajectory_to_dict(trajectory: _core.Trajectory) -> Dict[str, Any]:
    for kind, (cls, names) in TRAJECTORIES.items():
        if type(trajectory) is cls:
            _, args = trajectory.__reduce__()
            return {"type": kind, **{name: _plain(arg) for name, arg in zip(names, args)}}
    raise ValueError(f"desired: {type(trajectory).__name__} cannot be written to a scenario file")


def event_to_dict(event) -> Dict[str, Any]:
    (kind,) = [k for k, cls in EVENTS.items() if type(event) is cls]
    fields = {f.name: getattr(event, f.name) for f in dataclasses.fields(event)}
    if "params" in fields:
        fields["params"] = params_to_dict(fields["params"])
    return {"type": kind, **_plain(fields)}


def to_dict(scenario) -> Dict[str, Any]:
    """Everything the run depends on (None values are left out: they are the defaults)."""
    out: Dict[str, Any] = {
        "duration": scenario.duration, "dt": scenario.dt, "substeps": scenario.substeps,
        "plant_params": params_to_dict(scenario.plant_params),
        "initial_estimate": params_to_dict(scenario.initial_estimate),
        "desired": trajectory_to_dict(scenario.desired),
        "controller": _plain(dataclasses.asdict(scenario.controller)),
    }
    for key in OPTIONAL_TABLES:
        if getattr(scenario, key) is not None:
            out[key] = _plain(dataclasses.asdict(getattr(scenario, key)))
    if scenario.events:
        out["events"] = [event_to_dict(e) for e in scenario.events]
    if scenario.meta:
        out["meta"] = _plain(scenario.meta)
    return out


# -------------------------------------------------------------- from a dict

def _table(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise ValueError(f"{where}: needs a table, got {value!r}")
    return value


def _known(table: Mapping[str, Any], allowed, where: str) -> None:
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), list(allowed), n=1)
            hint = f"did you mean {close[0]}?" if close else f"known: {', '.join(allowed)}"
            raise ValueError(f"{where}.{key}: unknown key ({hint})".lstrip("."))


def _build(where: str, build, **kwargs):
    """Call `build`; its ValueError (or TypeError for a bad type) is prefixed with `where`."""
    try:
        return build(**kwargs)
    except (ValueError, TypeError) as error:
        raise ValueError(f"{where}: {error}") from None


def params_from_dict(value: Any, where: str) -> _core.ArmParams:
    if isinstance(value, str):
        if value not in NAMED_PARAMS:
            raise ValueError(f"{where}: must be a table of {', '.join(PARAM_KEYS)} or one of "
                             f"{tuple(NAMED_PARAMS)}, got {value!r}")
        return NAMED_PARAMS[value]()
    table = _table(value, where)
    _known(table, PARAM_KEYS, where)
    missing = [k for k in PARAM_KEYS if k not in table]
    if missing:
        raise ValueError(f"{where}: missing {', '.join(missing)}")
    return _build(where, _core.ArmParams, **{k: table[k] for k in PARAM_KEYS})


def trajectory_from_dict(value: Any, where: str = "desired") -> _core.Trajectory:
    table = _table(value, where)
    kind = table.get("type")
    if kind not in TRAJECTORIES:
        raise ValueError(f"{where}.type: must be one of {tuple(TRAJECTORIES)}, got {kind!r}")
    cls, names = TRAJECTORIES[kind]
    _known(table, ("type", *names), where)
    args = {k: np.asarray(v, dtype=float) if isinstance(v, list) else v
            for k, v in table.items() if k != "type"}
    return _build(where, cls, **args)


def event_from_dict(value: Any, where: str):
    table = dict(_table(value, where))
    kind = table.pop("type", None)
    if kind not in EVENTS:
        raise ValueError(f"{where}.type: must be one of {tuple(EVENTS)}, got {kind!r}")
    cls = EVENTS[kind]
    _known(table, [f.name for f in dataclasses.fields(cls)], where)
    if "params" in table:
        table["params"] = params_from_dict(table["params"], f"{where}.params")
    return _build(where, cls, **table)


def scenario_arguments(data: Mapping[str, Any]) -> Dict[str, Any]:
    """The keyword arguments of the Scenario a plain dict describes
    (Scenario.from_dict builds it); ValueError names a bad key or value."""
    data = _table(data, "scenario")
    _known(data, SCENARIO_KEYS, "")
    if "duration" not in data:
        raise ValueError("duration: missing (seconds)")
    kwargs: Dict[str, Any] = {k: data[k] for k in ("duration", "dt", "substeps") if k in data}
    for key in ("plant_params", "initial_estimate"):
        if key in data:
            kwargs[key] = params_from_dict(data[key], key)
    if "desired" in data:
        kwargs["desired"] = trajectory_from_dict(data["desired"])
    controller = renamed(_table(data.get("controller", {}), "controller"), "controller.")
    _known(controller, [f.name for f in dataclasses.fields(ControllerConfig)], "controller")
    controller.setdefault("dt", kwargs.get("dt", ControllerConfig.dt))
    kwargs["controller"] = _build("controller", ControllerConfig, **controller)
    for key, cls in OPTIONAL_TABLES.items():
        if key in data:
            table = _table(data[key], key)
            _known(table, [f.name for f in dataclasses.fields(cls)], key)
            kwargs[key] = _build(key, cls, **table)
    events = data.get("events", [])
    if not isinstance(events, list):
        raise ValueError(f"events: needs an array of tables, got {events!r}")
    kwargs["events"] = tuple(event_from_dict(e, f"events[{i}]") for i, e in enumerate(events))
    if "meta" in data:
        kwargs["meta"] = dict(_table(data["meta"], "meta"))
    return kwargs


# ------------------------------------------------------------------- TOML

def read_toml(path) -> Dict[str, Any]:
    """A TOML file's data (tomllib; tomli before Python 3.11), for Scenario.from_toml."""
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - depends on the interpreter
        import tomli as tomllib
    with open(path, "rb") as f:
        try:
            data = tomllib.load(f)
        except tomllib.TOMLDecodeError as error:
            raise ValueError(f"{path}: not valid TOML: {error}") from None
    return data


_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key: str) -> str:
    return key if _BARE_KEY.match(key) else json.dumps(key)


def _value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)  # the shortest text that reads back to the same double
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{ " + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + " }"
    raise ValueError(f"cannot write {value!r} to TOML")


def dumps(data: Mapping[str, Any]) -> str:
    """TOML text of a scenario dict: plain keys first, then one [table] per
    table and one [[array]] entry per element of an array of tables."""
    lines, tables = [], []
    for key, value in data.items():
        is_table_array = isinstance(value, list) and value and all(isinstance(v, Mapping) for v in value)
        if isinstance(value, Mapping) or is_table_array:
            tables.append((key, value))
        else:
            lines.append(f"{_key(key)} = {_value(value)}")
    for key, value in tables:
        for table in (value if isinstance(value, list) else [value]):
            header = f"[[{_key(key)}]]" if isinstance(value, list) else f"[{_key(key)}]"
            lines += ["", header, *(f"{_key(k)} = {_value(v)}" for k, v in table.items())]
    return "\n".join(lines) + "\n"
