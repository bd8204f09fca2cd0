"""The simulated arm, and the effects of a real one that the controller's
model lacks (PlantEffects), run in C++ (docs/design.md §1, "A real arm's
effects")."""

from __future__ import annotations

import dataclasses
import math
from typing import Optional, Union

from . import _core
from .config import Pair, _as_int, _as_pair, _is_number

G = 9.81  # m/s^2

# The arm of Table II as physical quantities: what PlantEffects.tilted takes
# by default, and the arm the random payloads are added to.
TABLE_II = dict(m1=0.990, m2=0.687, l1=_core.CoreArmModel().link1_length, l2=0.266, lc1=0.0404, lc2=0.0911,
                I1=0.0116, I2=0.0116, mu1=0.0390, mu2=0.0350)


@dataclasses.dataclass(frozen=True)
class PlantEffects:
    """What a real two-link arm has beside the controller's model; every
    default is off, and PlantEffects() is the ideal plant bit for bit.

    coulomb [N m] per joint: sliding friction against the motion, and the
    most friction holds a joint at rest with (stiction: a still joint stays
    still while the torque on it is no larger). armature [kg m^2] per joint:
    rotor inertia on M11 and M22 (joint 2's does not fit the lumped (c1, c2,
    c3)). gravity (G1, G2) [N m] of a tilted base, pulling along
    `gravity_direction` [rad from the x axis]: tau_g1 = -G1 sin(theta1 - phi)
    - G2 sin(theta1 + theta2 - phi), tau_g2 = -G2 sin(theta1 + theta2 - phi)
    (`tilted()` computes them). actuator_lag [s]: the delivered torque follows
    the command through a first-order lag. torque_delay [periods]: the command
    computed at k acts over period k + delay. torque_noise [N m]: Gaussian,
    drawn per period and joint from `seed` and held (a stream apart from an
    encoder's of the same seed). torque_limit [N m]: the actuator saturates
    (None: no limit; a number: both joints). The fault gain h multiplies what
    the actuator delivers.
    """

    coulomb: Pair = (0.0, 0.0)
    armature: Pair = (0.0, 0.0)
    gravity: Pair = (0.0, 0.0)
    gravity_direction: float = 0.0
    actuator_lag: float = 0.0
    torque_delay: int = 0
    torque_noise: float = 0.0
    torque_limit: Union[None, float, Pair] = None
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("coulomb", "armature", "gravity"):
            object.__setattr__(self, name, _as_pair(name, getattr(self, name)))
        for name in ("gravity_direction", "actuator_lag", "torque_noise"):
            value = getattr(self, name)
            if not _is_number(value):
                raise ValueError(f"{name}: needs a number, got {value!r}")
            object.__setattr__(self, name, float(value))
        object.__setattr__(self, "torque_delay", _as_int("torque_delay", self.torque_delay))
        if self.torque_limit is not None:
            limit = self.torque_limit
            pair = (float(limit), float(limit)) if _is_number(limit) else _as_pair("torque_limit", limit)
            object.__setattr__(self, "torque_limit", pair)
        seed = _as_int("seed", self.seed)
        if not 0 <= seed < 2**64:
            raise ValueError(f"seed: must be in [0, 2**64) (got {seed})")
        object.__setattr__(self, "seed", seed)
        error = self.to_core().validation_error()
        if error:
            raise ValueError(error)

    @classmethod
    def tilted(cls, angle: float, direction: float, *, m1: float = TABLE_II["m1"], m2: float = TABLE_II["m2"],
               l1: float = TABLE_II["l1"], lc1: float = TABLE_II["lc1"], lc2: float = TABLE_II["lc2"],
               **effects) -> "PlantEffects":
        """Gravity of a base tilted by `angle` [rad], pulling in the plane
        along `direction` [rad from the x axis]: G1 = g sin(angle) (m1 lc1 +
        m2 l1), G2 = g sin(angle) m2 lc2 (defaults: Table II); other effects
        by keyword."""
        pull = G * math.sin(angle)
        return cls(gravity=(pull * (m1 * lc1 + m2 * l1), pull * m2 * lc2), gravity_direction=direction, **effects)

    def to_core(self) -> _core.CorePlantEffects:
        core = _core.CorePlantEffects()
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "torque_limit" and value is None:
                value = (math.inf, math.inf)
            setattr(core, field.name, value)
        return core


class Plant(_core.Plant):
    """The simulated arm: zero-order-hold torque, RK4 with `substeps` per
    period, and the effects of a real arm (`effects`, none by default: then it
    is the controller's own model, bit for bit). `applied_torque` is what the
    joints received over the last period."""

    def __init__(self, params: _core.ArmParams, dt: float, substeps: int = 4,
                 effects: Optional[PlantEffects] = None) -> None:
        effects = effects if effects is not None else PlantEffects()
        if not isinstance(effects, PlantEffects):
            raise ValueError(f"effects: needs an anmpc.PlantEffects, got {type(effects).__name__}")
        super().__init__(params, dt, substeps, effects.to_core())
        self._effects = effects

    @property
    def effects(self) -> PlantEffects:
        return self._effects
