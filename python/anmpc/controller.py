"""The ANMPC controller as Python sees it: the C++ class, built from a ControllerConfig."""

from __future__ import annotations

from typing import Optional

from . import _core
from .arm_model import ArmModel
from .config import ControllerConfig


class Controller(_core.Controller):
    """Real-time ANMPC controller (docs/design.md §2-§8, §10).

    `step(t, theta, theta_des, theta_des_ahead)` runs one control period and
    returns (tau1, tau2); `theta_des_ahead` is theta_s(t + horizon * dt).
    After each step, `info` holds its whole outcome (a StepInfo snapshot);
    `mode`, `reason`, `estimate`, `raw_estimate`, `v`, `fault` read it field by field.

    A host's control loop may drive it by its lifecycle instead: `configure`,
    `activate(initial_estimate)`, `update` (= `step`) each period, and
    `deactivate()`, which stops it (SAFE_STOP, reason `inactive`) until the
    next `activate`.
    """

    def __init__(
        self,
        config: Optional[ControllerConfig] = None,
        initial_estimate: Optional[_core.ArmParams] = None,
        model: Optional[ArmModel] = None,
    ) -> None:
        config = config if config is not None else ControllerConfig()
        if not isinstance(config, ControllerConfig):
            raise ValueError(f"config: needs an anmpc.ControllerConfig, got {type(config).__name__}")
        model = model if model is not None else ArmModel()
        if not isinstance(model, ArmModel):
            raise ValueError(f"model: needs an anmpc.ArmModel, got {type(model).__name__}")
        estimate = initial_estimate if initial_estimate is not None else _core.ArmParams.nominal()
        # The core refuses a second __init__ (TypeError) before the config is replaced.
        super().__init__(config.to_core(), estimate, model.to_core())
        self._config = config
        self._model = model

    @property
    def model(self) -> ArmModel:
        return self._model

    @property
    def config(self) -> ControllerConfig:
        return self._config

    def configure(self, config: ControllerConfig) -> None:
        """The lifecycle's first call (configure -> activate -> update ->
        deactivate, as a robot's control framework drives it): replaces the
        config, not in real time; the controller is inactive until activate()."""
        if not isinstance(config, ControllerConfig):
            raise ValueError(f"config: needs an anmpc.ControllerConfig, got {type(config).__name__}")
        super().configure(config.to_core())
        self._config = config
