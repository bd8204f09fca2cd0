"""anmpc.animate: a GIF of the arm moving, drawn from a SimResult's angles
(matplotlib's FuncAnimation with its Pillow writer; the `plot` extra)."""

from __future__ import annotations

import math
import pathlib
from typing import TYPE_CHECKING, List

import numpy as np

from . import extras
from .result_table import MODE_NAMES
from .plant import TABLE_II

if TYPE_CHECKING:  # pragma: no cover
    from .results import SimResult


def link_points(theta: np.ndarray, lengths=(TABLE_II["l1"], TABLE_II["l2"])) -> np.ndarray:
    """Base, elbow and tip of the planar arm for angles `theta` of shape (n, 2): shape (n, 3, 2)."""
    theta = np.atleast_2d(theta)
    elbow = lengths[0] * np.stack([np.cos(theta[:, 0]), np.sin(theta[:, 0])], axis=1)
    absolute = theta[:, 0] + theta[:, 1]
    tip = elbow + lengths[1] * np.stack([np.cos(absolute), np.sin(absolute)], axis=1)
    return np.stack([np.zeros_like(elbow), elbow, tip], axis=1)


def frame_indices(result: SimResult, fps: float, speed: float) -> np.ndarray:
    """The rows shown, frame i at the row nearest i·speed/fps seconds into the
    run: exactly `fps` frames per second of video on average, without drift."""
    rows_per_frame = speed / (fps * result.dt)
    count = int(np.floor((len(result.t) - 1) / rows_per_frame + 1e-9)) + 1
    return np.unique(np.rint(np.arange(count) * rows_per_frame).astype(int))


def frame_durations(result: SimResult, frames: np.ndarray, speed: float) -> List[int]:
    """Each frame's display time in ms, in the GIF's 10 ms steps, chosen so
    that frame i appears at its row's run time / speed to within 5 ms (a
    constant 1000/fps would be rounded to 60 ms and play 10 % fast)."""
    shown = (result.t[frames] - result.t[frames[0]]) / speed
    ends = np.append(shown[1:], shown[-1] + (shown[-1] - shown[-2] if len(shown) > 1 else 0.1))
    grid = np.rint(np.concatenate([[0.0], ends]) * 100.0).astype(int) * 10
    return [max(10, int(d)) for d in np.diff(grid)]


# The frame: text above, the legend below, and between them a square axes
# that holds the whole reach with a margin for the joint markers.
FRAME_HEIGHT, ARM_BOX, REACH_MARGIN = 1.3, (0.0, 0.13, 1.0, 0.77), 1.08


def arm_figure(size: float, dpi: int):
    """The figure of one frame, drawn on a canvas of its own (no pyplot):
    (figure, arm axes, the artists by name, in drawing order)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(size, FRAME_HEIGHT * size), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_axes(ARM_BOX)
    reach = REACH_MARGIN * (TABLE_II["l1"] + TABLE_II["l2"])
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal")
    ax.set_axis_off()
    artists = dict(
        ghost=ax.plot([], [], "--", color="0.6", lw=2, label="desired pose")[0],
        trail=ax.plot([], [], "-", color="tab:orange", lw=0.8, alpha=0.7, label="tip, last second")[0],
        arm=ax.plot([], [], "o-", color="tab:blue", lw=4, ms=6, label="arm (true angles)")[0],
        text=fig.text(0.04, 0.985, "", va="top", fontsize=8, family="monospace"),
        base=ax.plot([0], [0], "ks", ms=7)[0])
    fig.legend(handles=[artists[k] for k in ("arm", "ghost", "trail")], loc="lower center", ncol=2,
               fontsize=7, frameon=False, borderaxespad=0.2)
    return fig, ax, artists


def animate(result: SimResult, path, fps: float = 15.0, speed: float = 1.0, size: float = 3.2,
            dpi: int = 80, trail: float = 1.0) -> pathlib.Path:
    """Write an animated GIF of the run to `path`: the two links from the true
    angles, the desired pose ghosted, the tip's last `trail` seconds, and the
    time, mode and flags written above, a legend below. `fps` frames per
    second of video, `speed` seconds of run per second of video; `size`
    inches wide (1.3 × as tall) at `dpi`. The defaults make a 30 s run 450
    frames of 256 × 332 pixels."""
    for name, value in (("fps", fps), ("speed", speed), ("size", size), ("dpi", dpi)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name}: must be a finite number > 0 (got {value!r})")
    image = extras.require("PIL.Image", "plot", "animations")
    extras.plotting()

    frames = frame_indices(result, fps, speed)
    arm, ghost = link_points(result.theta), link_points(result.theta_des)
    fig, _ax, artists = arm_figure(size, dpi)
    for artist in artists.values():
        artist.set_animated(True)  # drawn per frame on the static rest, drawn once
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)
    trail_rows = max(1, round(trail / result.dt))
    pictures = []
    for k in frames:
        artists["ghost"].set_data(ghost[k, :, 0], ghost[k, :, 1])
        artists["arm"].set_data(arm[k, :, 0], arm[k, :, 1])
        start = max(0, k - trail_rows)
        artists["trail"].set_data(arm[start:k + 1:10, 2, 0], arm[start:k + 1:10, 2, 1])
        flags = " ".join(f"J{j + 1}" for j in range(2) if result.fault[k, j]) or "none"
        artists["text"].set_text(f"t = {result.t[k]:6.2f} s\nmode {MODE_NAMES[int(result.mode[k])]}\nflags {flags}")
        fig.canvas.restore_region(background)
        for artist in artists.values():
            fig.draw_artist(artist)
        pictures.append(image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()))
    target = pathlib.Path(path)
    pictures[0].save(target, format="GIF", save_all=True, append_images=pictures[1:], loop=0,
                     duration=frame_durations(result, frames, speed))
    return target
