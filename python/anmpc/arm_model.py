"""ArmModel: the arm's fixed part, which a controller is given and does not estimate."""

from __future__ import annotations

import dataclasses

from . import _core
from .config import _as_int, _is_number

_CORE = _core.CoreArmModel()  # the core's defaults


@dataclasses.dataclass(frozen=True)
class ArmModel:
    """What is fixed for a controller's life and not estimated (docs/design.md
    §1, "The arm's model"; §12, "The actuator in the model").

    link1_length [m]: link 1's length, which the lumped parameters do not hold
    and the momentum chain's point-mass payload hypothesis needs; Table II's by
    default. actuator_lag [s] and torque_delay [periods, at most
    `CoreArmModel.max_torque_delay`]: the actuator between the command and
    the joint, a first-order lag and a whole-period delay, which the momentum
    chain's rows and residual pass the command through (the paper chain
    ignores them); zero by default, the paper's ideal actuator."""

    link1_length: float = _CORE.link1_length
    actuator_lag: float = _CORE.actuator_lag
    torque_delay: int = _CORE.torque_delay

    def __post_init__(self) -> None:
        for name in ("link1_length", "actuator_lag"):
            value = getattr(self, name)
            if not _is_number(value):
                raise ValueError(f"{name}: needs a number, got {value!r}")
            object.__setattr__(self, name, float(value))
        object.__setattr__(self, "torque_delay", _as_int("torque_delay", self.torque_delay))
        if not -(2**31) <= self.torque_delay < 2**31:
            raise ValueError(f"torque_delay: {self.torque_delay} periods is beyond a C int")
        error = self.to_core().validation_error()
        if error:
            raise ValueError(error)

    def to_core(self) -> _core.CoreArmModel:
        core = _core.CoreArmModel()
        core.link1_length = self.link1_length
        core.actuator_lag = self.actuator_lag
        core.torque_delay = self.torque_delay
        return core
