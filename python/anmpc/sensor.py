"""Encoder: the simulated joint sensor (noise, quantization, delay), run in C++."""

from __future__ import annotations

import dataclasses
import math
import numbers
from typing import Optional

from . import _core
from .config import _as_int


@dataclasses.dataclass(frozen=True)
class Encoder:
    """What the controller reads instead of the true angle, per joint and period:
    Gaussian noise of `noise_std` rad is added, the sum is quantized to
    2 pi / `counts_per_rev` (None: not quantized), and the reading is delayed
    by `delay_periods` whole periods (the first reading repeats until then).

    The noise is a pure function of (`seed`, period): a run is reproducible
    bit for bit across repeats, threads and processes.
    """

    counts_per_rev: Optional[int] = None
    noise_std: float = 0.0
    delay_periods: int = 0
    seed: int = 0

    def __post_init__(self) -> None:
        if self.counts_per_rev is not None:
            object.__setattr__(self, "counts_per_rev", _as_int("counts_per_rev", self.counts_per_rev))
        if isinstance(self.noise_std, bool) or not isinstance(self.noise_std, numbers.Real):
            raise ValueError(f"noise_std: needs a number, got {self.noise_std!r}")
        object.__setattr__(self, "noise_std", float(self.noise_std))
        object.__setattr__(self, "delay_periods", _as_int("delay_periods", self.delay_periods))
        seed = _as_int("seed", self.seed)
        if not 0 <= seed < 2**64:
            raise ValueError(f"seed: must be in [0, 2**64) (got {seed})")
        object.__setattr__(self, "seed", seed)
        if self.counts_per_rev is not None and self.counts_per_rev < 1:
            raise ValueError(f"counts_per_rev: must be a whole number >= 1, or None (got {self.counts_per_rev})")
        error = self.to_core().validation_error()
        if error:
            raise ValueError(error)

    @property
    def resolution(self) -> float:
        """One count in rad (0.0 without quantization)."""
        return 0.0 if self.counts_per_rev is None else 2 * math.pi / self.counts_per_rev

    def to_core(self) -> _core.CoreEncoderConfig:
        core = _core.CoreEncoderConfig()
        core.counts_per_rev = 0.0 if self.counts_per_rev is None else float(self.counts_per_rev)
        core.noise_std = self.noise_std
        core.delay_periods = self.delay_periods
        core.seed = self.seed
        return core
