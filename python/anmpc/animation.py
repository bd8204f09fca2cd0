"""anmpc.animate: a GIF of the arm moving, drawn from a SimResult's angles
(matplotlib's FuncAnimation with its Pillow writer; the `plot` extra)."""

from __future__ import annotations

import math
import pathlib

import numpy as np

from . import extras
from .result_table import MODE_NAMES
from .results import SimResult
from .scenarios import TABLE_II


def link_points(theta: np.ndarray, lengths=(TABLE_II["l1"], TABLE_II["l2"])) -> np.ndarray:
    """Base, elbow and tip of the planar arm for angles `theta` of shape (n, 2): shape (n, 3, 2)."""
    theta = np.atleast_2d(theta)
    elbow = lengths[0] * np.stack([np.cos(theta[:, 0]), np.sin(theta[:, 0])], axis=1)
    absolute = theta[:, 0] + theta[:, 1]
    tip = elbow + lengths[1] * np.stack([np.cos(absolute), np.sin(absolute)], axis=1)
    return np.stack([np.zeros_like(elbow), elbow, tip], axis=1)


def frame_indices(result: SimResult, fps: float, speed: float) -> np.ndarray:
    """The rows shown: one per frame of `fps` frames per second of video, at `speed` × real time."""
    step = max(1, round(speed / (fps * result.dt)))
    return np.arange(0, len(result.t), step)


def animate(result: SimResult, path, fps: float = 15.0, speed: float = 1.0, size: float = 3.2,
            dpi: int = 80, trail: float = 1.0) -> pathlib.Path:
    """Write an animated GIF of the run to `path`: the two links from the true
    angles, the desired pose ghosted, the tip's last `trail` seconds, and the
    time, mode and flags written on it. `fps` frames per second of video,
    `speed` seconds of run per second of video; `size` inches square at `dpi`.
    The defaults make a 30 s run about 450 frames of 256 x 256 pixels."""
    for name, value in (("fps", fps), ("speed", speed), ("size", size), ("dpi", dpi)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name}: must be a finite number > 0 (got {value!r})")
    extras.plotting()
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    frames = frame_indices(result, fps, speed)
    arm, ghost = link_points(result.theta), link_points(result.theta_des)
    reach = TABLE_II["l1"] + TABLE_II["l2"]
    fig = Figure(figsize=(size, size), dpi=dpi)
    FigureCanvasAgg(fig)  # a canvas of its own: no pyplot, no backend change
    ax = fig.add_axes((0.02, 0.02, 0.96, 0.96))
    ax.set_xlim(-1.1 * reach, 1.1 * reach)
    ax.set_ylim(-1.1 * reach, 1.1 * reach)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ghost_line, = ax.plot([], [], "--", color="0.6", lw=2, label="desired")
    trail_line, = ax.plot([], [], "-", color="tab:orange", lw=0.8, alpha=0.7)
    arm_line, = ax.plot([], [], "o-", color="tab:blue", lw=4, ms=6, label="arm")
    ax.plot([0], [0], "ks", ms=7)
    text = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=8, family="monospace")
    trail_rows = max(1, round(trail / result.dt))

    def draw(k):
        ghost_line.set_data(ghost[k, :, 0], ghost[k, :, 1])
        arm_line.set_data(arm[k, :, 0], arm[k, :, 1])
        start = max(0, k - trail_rows)
        trail_line.set_data(arm[start:k + 1:10, 2, 0], arm[start:k + 1:10, 2, 1])
        flags = " ".join(f"J{j + 1}" for j in range(2) if result.fault[k, j]) or "none"
        text.set_text(f"t = {result.t[k]:6.2f} s\nmode {MODE_NAMES[int(result.mode[k])]}\nflags {flags}")
        return ghost_line, trail_line, arm_line, text

    target = pathlib.Path(path)
    FuncAnimation(fig, draw, frames=frames, blit=False).save(target, writer=PillowWriter(fps=fps))
    return target
