"""ArmModel: the arm's fixed part, which a controller is given and does not estimate."""

from __future__ import annotations

import dataclasses

from . import _core
from .config import _is_number

_CORE = _core.CoreArmModel()  # the core's defaults


@dataclasses.dataclass(frozen=True)
class ArmModel:
    """What is fixed for a controller's life and not estimated (docs/design.md
    §1, "The arm's model"): `link1_length` [m], link 1's length, which the
    lumped parameters do not hold and the momentum chain's point-mass payload
    hypothesis needs. Table II's by default."""

    link1_length: float = _CORE.link1_length

    def __post_init__(self) -> None:
        if not _is_number(self.link1_length):
            raise ValueError(f"link1_length: needs a number, got {self.link1_length!r}")
        object.__setattr__(self, "link1_length", float(self.link1_length))
        error = self.to_core().validation_error()
        if error:
            raise ValueError(error)

    def to_core(self) -> _core.CoreArmModel:
        core = _core.CoreArmModel()
        core.link1_length = self.link1_length
        return core
