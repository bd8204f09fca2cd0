"""A SimResult as a table: one definition of every column (name, unit,
meaning), shared by `to_pandas`, `to_xarray` and the streamed `to_csv`."""

from __future__ import annotations

import csv
import dataclasses
import json
from typing import TYPE_CHECKING, Dict, Iterator, List, Tuple

import numpy as np

from . import _core, extras
from .metrics import PARAM_NAMES

if TYPE_CHECKING:  # pragma: no cover
    from .results import SimResult

JOINTS = (1, 2)
P1_NAMES = ("c1", "c2", "c3", "mu1")  # joint 1's estimator, (c1, c2, c3, mu1) / h1
P2_NAMES = ("c2", "c3", "mu2")        # joint 2's, (c2, c3, mu2) / h2
GRAVITY_NAMES = ("G0", "G1", "G2", "G3")  # a tilted base's gravity coefficients (docs/design.md §12)
PARAM_UNITS = {"c1": "kg m^2", "c2": "kg m^2", "c3": "kg m^2", "mu1": "N m s", "mu2": "N m s"}
MODE_NAMES = tuple(_core.Mode.__members__)
REASON_NAMES = tuple(_core.StopReason.__members__)
FAULT_KIND_NAMES = tuple(_core.FaultKind.__members__)


@dataclasses.dataclass(frozen=True)
class Series:
    field: str        # the SimResult array
    name: str         # the column stem
    unit: str
    meaning: str
    labels: Tuple[str, ...] = ("j1", "j2")  # one column per label, "<name>_<label>"
    categories: Tuple[str, ...] = ()          # codes -> these names


SERIES = (
    Series("theta", "theta", "rad", "true joint angle"),
    Series("theta_measured", "theta_measured", "rad", "the angle the controller read (encoder, sensor faults)"),
    Series("theta_des", "theta_des", "rad", "desired angle"),
    Series("velocity", "velocity", "rad/s", "the controller's velocity estimate"),
    Series("tau", "tau", "N m", "commanded torque"),
    Series("tau_applied", "tau_applied", "N m",
           "the torque the joints received, its mean over the period (after delay, noise, limit, fault, lag)"),
    Series("gains", "gain", "1", "true actuator gain h (1 healthy, 0 failed)"),
    Series("v", "v", "1", "the paper's detector statistic V_i (22), (23) (paper chain)"),
    Series("statistic", "statistic", "1", "the detector's statistic in units of its threshold (flag above 1)"),
    Series("h_hat", "h_hat", "1", "the controller's belief of the actuator gain"),
    Series("residual", "residual", "N m", "momentum residual (momentum chain)"),
    Series("residual_spread", "residual_spread", "N m",
           "the residual's expected spread, the residual test's unit (momentum chain)"),
    Series("tested_gain", "tested_gain", "1",
           "the gain the fault hypothesis fits, NaN where the joint is not tested (momentum chain)"),
    Series("fault", "fault", "bool", "joint flagged (latched)"),
    Series("fault_kind", "fault_kind", "", "the flag's kind", categories=FAULT_KIND_NAMES),
    Series("estimate", "estimate", "", "the parameters the law used", labels=PARAM_NAMES),
    Series("armature2", "armature2", "kg m^2", "joint 2's rotor inertia a2 the residual used (momentum chain)",
           labels=()),
    Series("gravity", "gravity", "N m", "a tilted base's gravity coefficients G the law fed forward (momentum chain)",
           labels=GRAVITY_NAMES),
    Series("coulomb", "coulomb", "N m", "each joint's Coulomb friction the law fed forward (momentum chain)"),
    Series("true_params", "true", "", "the plant's true parameters", labels=PARAM_NAMES),
    Series("raw_p1", "raw_p1", "", "joint 1's raw estimate P1, NaN where none was produced", labels=P1_NAMES),
    Series("raw_p2", "raw_p2", "", "joint 2's raw estimate P2, NaN where none was produced", labels=P2_NAMES),
    Series("mode", "mode", "", "the controller's mode", labels=(), categories=MODE_NAMES),
    Series("reason", "reason", "", "why SAFE_STOP was entered", labels=(), categories=REASON_NAMES),
)


def column_names(series: Series) -> List[str]:
    return [f"{series.name}_{label}" for label in series.labels] or [series.name]


def unit(series: Series, label: str = "") -> str:
    return PARAM_UNITS[label] if label in PARAM_UNITS else series.unit


def present(result: "SimResult") -> Iterator[Series]:
    """The series the result holds: not another chain's own (None there)."""
    return (series for series in SERIES if getattr(result, series.field) is not None)


def columns(result: "SimResult") -> Iterator[Tuple[str, Series, str, np.ndarray]]:
    """(column name, series, unit, values) in table order; categorical values are codes."""
    for series in present(result):
        values = np.asarray(getattr(result, series.field))
        values = values.reshape(len(result.t), -1)
        for i, name in enumerate(column_names(series)):
            label = series.labels[i] if series.labels else ""
            yield name, series, unit(series, label), values[:, i]


def units(result: "SimResult") -> Dict[str, str]:
    return {"t": "s", **{name: u for name, _s, u, _v in columns(result) if u}}


def to_pandas(result: "SimResult"):
    pd = extras.analysis("pandas")

    data = {}
    for name, series, _unit, values in columns(result):
        data[name] = (pd.Categorical.from_codes(values.astype(int), series.categories)
                      if series.categories else values)
    frame = pd.DataFrame(data, index=pd.Index(result.t, name="t"))
    frame.attrs.update(units=units(result), **provenance(result))
    return frame


def to_xarray(result: "SimResult"):
    xr = extras.analysis("xarray")

    coords = {"time": ("time", result.t, {"units": "s"}), "joint": list(JOINTS), "param": list(PARAM_NAMES),
              "p1_param": list(P1_NAMES), "p2_param": list(P2_NAMES), "gravity_term": list(GRAVITY_NAMES)}
    dims = {("j1", "j2"): "joint", PARAM_NAMES: "param", P1_NAMES: "p1_param", P2_NAMES: "p2_param",
            GRAVITY_NAMES: "gravity_term"}
    variables = {}
    for series in present(result):
        values = np.asarray(getattr(result, series.field))
        attrs = {"long_name": series.meaning}
        if series.categories:  # CF flags: the codes stay integers, their names travel with them
            attrs.update(flag_values=list(range(len(series.categories))), flag_meanings=" ".join(series.categories))
        elif series.labels == PARAM_NAMES:
            attrs["units"] = "kg m^2 (c), N m s (mu)"
        elif series.unit:
            attrs["units"] = series.unit
        shape = ("time",) if not series.labels else ("time", dims[series.labels])
        variables[series.field] = (shape, values.reshape(len(result.t), -1) if series.labels else values.ravel(),
                                   attrs)
    return xr.Dataset(variables, coords=coords, attrs=provenance(result))


def provenance(result: "SimResult") -> Dict[str, str]:
    """The scenario (as JSON) and the package version that made the result."""
    scenario = json.dumps(result.scenario.to_dict()) if result.scenario is not None else ""
    return {"scenario": scenario, "anmpc_version": result.version}


def write_csv(result: "SimResult", file, chunk_rows: int = 2_000) -> None:
    """Streams the table in chunks: memory stays bounded whatever the run's length."""
    cols = [("t", None, np.asarray(result.t))] + [(n, s, v) for n, s, _u, v in columns(result)]
    writer = csv.writer(file)
    writer.writerow(name for name, _s, _v in cols)
    for start in range(0, len(result.t), chunk_rows):
        block = []
        for _name, series, values in cols:
            part = values[start:start + chunk_rows]
            if series is not None and series.categories:
                block.append([series.categories[int(c)] for c in part])
            elif series is not None and series.unit == "bool":
                block.append(part.astype(int).tolist())
            else:
                block.append(part.tolist())
        writer.writerows(zip(*block))
