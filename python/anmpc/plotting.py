"""Figures of a SimResult (needs matplotlib: the `plot` extra).

Panels draw on an axes the caller owns (`ax=`); figures fill a Figure the
caller owns (`fig=`). Without one, a new pyplot figure is made, so
`plt.show()` and notebooks display it. Nothing here changes the backend.
Every function returns what it drew on.
"""

from __future__ import annotations

import pathlib
from typing import TYPE_CHECKING, List, Optional, Tuple

import numpy as np

from . import extras
from .metrics import PARAM_NAMES
from .result_table import PARAM_UNITS

if TYPE_CHECKING:  # pragma: no cover
    from .results import SimResult

PARAM_LABELS = {"c1": "c1", "c2": "c2", "c3": "c3", "mu1": "μ1", "mu2": "μ2"}
# The parameters each joint's estimator gives the law (docs/design.md §5).
LAW_PARAMS = {1: ("c1", "mu1"), 2: ("c2", "c3", "mu2")}
RAW_COLUMNS = {1: ("c1", "c2", "c3", "mu1"), 2: ("c2", "c3", "mu2")}
FAULT_COLOR, FLAG_COLOR, PAYLOAD_COLOR = "tab:red", "tab:green", "0.92"
PAPER_FIGURES = ("fig7_tracking.png", "fig8_estimates_joint1.png", "fig9_estimates_joint2.png",
                 "fig10_fault_detection.png")


def _new_figure(figsize) -> "Figure":  # noqa: F821
    plt = extras.plotting("matplotlib.pyplot")
    return plt.figure(figsize=figsize, layout="constrained")


def _axes(ax):
    return ax if ax is not None else _new_figure((8, 3)).add_subplot()


# ------------------------------------------------------------- annotations

def payload_intervals(result: SimResult) -> List[Tuple[float, float]]:
    """The intervals where the plant's parameters differ from its first ones."""
    changed = np.any(result.true_params != result.true_params[0], axis=1)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], changed.astype(int), [0]])))
    end_time = result.t[-1] + result.dt
    return [(float(result.t[a]), float(result.t[b]) if b < len(result.t) else float(end_time))
            for a, b in zip(edges[::2], edges[1::2])]


def mark_events(ax, result: SimResult, joint: Optional[int] = None) -> None:
    """Payload shaded, actuator faults dotted red, flags solid green
    (only `joint`'s when given)."""
    for start, end in payload_intervals(result):
        ax.axvspan(start, end, color=PAYLOAD_COLOR, zorder=0, label="payload")
    for t, j, gain in result.fault_events:
        if gain < 1.0 and joint in (None, int(j)):
            ax.axvline(t, color=FAULT_COLOR, lw=1.0, ls=":", label=f"actuator {int(j)} fails (h={gain:g})")
    for j in (1, 2):
        flagged = result.fault_time(j)
        if flagged is not None and joint in (None, j):
            ax.axvline(flagged, color=FLAG_COLOR, lw=1.0, label=f"joint {j} flagged at {flagged:.3f} s")


def _legend(ax, ncol: int = 6) -> None:
    """Above the axes, so that it covers no data; duplicates dropped. Beside
    a zoom column, fewer columns: a legend wider than its axes widens the
    layout's column and leaves a gap before the zoom."""
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), loc="lower left", bbox_to_anchor=(0, 1.0), ncol=ncol,
              fontsize=7, frameon=False)


def _figure_legend(fig, ax) -> None:
    """`ax`'s entries once, below every panel of a figure whose rows share
    them (a legend per row, wider than its axes, would take the figure's width)."""
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    fig.legend(unique.values(), unique.keys(), loc="outside lower center", ncol=6, fontsize=7, frameon=False)


def fault_window(result: SimResult) -> Optional[Tuple[float, float]]:
    """A window around the first actuator fault and its flag, or None."""
    fault = result.first_fault_event()
    if fault is None:
        return None
    flags = [t for t in (result.fault_time(1), result.fault_time(2)) if t is not None and t >= fault]
    end = min(flags) if flags else fault + 0.35
    return fault - 0.1 * (end - fault + 0.1), end + 0.5 * (end - fault + 0.1)


# ------------------------------------------------------------------ panels

def plot_angles(result: SimResult, joint: int, ax=None):
    ax = _axes(ax)
    i = joint - 1
    ax.plot(result.t, result.theta[:, i], color="tab:blue", lw=1.2, label="measured θ")
    ax.plot(result.t, result.theta_des[:, i], "k--", lw=0.9, label="desired θˢ")
    mark_events(ax, result)
    ax.set_ylabel(f"θ{joint} [rad]")
    return ax


def plot_error(result: SimResult, ax=None):
    """θˢ − θ of both joints on a symmetric-log axis: linear within ±1e-4 rad,
    so the tracking error and the drift after a stop are both readable."""
    ax = _axes(ax)
    for i, color in enumerate(("tab:blue", "tab:orange")):
        ax.plot(result.t, result.error[:, i], color=color, lw=0.8, label=f"θ{i + 1}ˢ − θ{i + 1}")
    ax.set_yscale("symlog", linthresh=1e-4, linscale=1.0)
    ticks = [-1.0, -1e-2, -1e-4, 0.0, 1e-4, 1e-2, 1.0]
    ax.set_yticks(ticks, [f"{t:g}" for t in ticks])
    mark_events(ax, result)
    ax.set_ylabel("tracking error [rad]")
    return ax


def plot_torque(result: SimResult, ax=None):
    ax = _axes(ax)
    for i, color in enumerate(("tab:blue", "tab:orange")):
        ax.plot(result.t, result.tau[:, i], color=color, lw=0.8, label=f"τ{i + 1}")
    mark_events(ax, result)
    ax.set_ylabel("torque [N m]")
    return ax


def plot_estimate(result: SimResult, param: str, ax=None, joint: Optional[int] = None, zoom=False):
    """The estimate the law used, the truth and, with `joint`, that joint's raw
    estimate (only where one was produced). `zoom`: y-limits from the data
    (a fault's blow-up shows); otherwise around the truth."""
    ax = _axes(ax)
    col = PARAM_NAMES.index(param)
    truth = result.true_params[:, col]
    if joint is not None:
        raw = result.raw_p1 if joint == 1 else result.raw_p2
        ax.plot(result.t, raw[:, RAW_COLUMNS[joint].index(param)], ".", ms=1.0, color="0.6",
                label=f"raw P{joint} (where produced)")
    ax.plot(result.t, result.estimate[:, col], color="tab:blue", lw=1.2, label="used by the law")
    ax.plot(result.t, truth, "k--", lw=1.0, label="true")
    if not zoom:
        span = truth.max() - truth.min()
        ax.set_ylim(truth.min() - 0.5 * span - 0.3 * truth.min(), truth.max() + 0.5 * span + 0.3 * truth.max())
    mark_events(ax, result, joint)
    ax.set_ylabel(f"{PARAM_LABELS[param]} [{PARAM_UNITS[param]}]")
    return ax


def _is_paper_detector(result: SimResult) -> bool:
    return result.scenario is None or result.scenario.controller.chain == "paper"


def plot_statistic(result: SimResult, joint: int, ax=None):
    """The paper's V_i against V_iˢ (paper chain), or the detector's statistic
    against 1; the threshold sits inside the frame."""
    ax = _axes(ax)
    i = joint - 1
    if _is_paper_detector(result):
        values, threshold, name = result.v[:, i], float(result.v_threshold[i]), f"V{joint}"
        threshold_label = f"threshold V{joint}ˢ = {threshold:g}"
    else:
        values, threshold, name = result.statistic[:, i], 1.0, f"statistic, joint {joint}"
        threshold_label = "threshold (1)"
    floor = 1e-6 * threshold
    shown = np.maximum(values, floor)
    ax.semilogy(result.t, shown, color="tab:blue", lw=1.0, label=name)
    ax.axhline(threshold, color="tab:orange", lw=1.0, label=threshold_label)
    finite = shown[np.isfinite(shown)]
    low = min(finite.min() if finite.size else threshold, threshold)
    high = max(finite.max() if finite.size else threshold, threshold)
    ax.set_ylim(low / 3, high * 3)  # half a decade of margin: the threshold never sits on the frame
    from matplotlib.ticker import NullFormatter
    ax.yaxis.set_minor_formatter(NullFormatter())
    mark_events(ax, result, joint)
    ax.set_ylabel(f"{name} [1]")
    return ax


def plot_statistics(result: SimResult, ax=None):
    """Both joints' detector statistics in units of their thresholds (flag above 1)."""
    ax = _axes(ax)
    for i, color in enumerate(("tab:blue", "tab:orange")):
        ax.semilogy(result.t, np.maximum(result.statistic[:, i], 1e-6), color=color, lw=0.8,
                    label=f"joint {i + 1} / threshold")
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="threshold")
    from matplotlib.ticker import NullFormatter
    ax.yaxis.set_minor_formatter(NullFormatter())
    mark_events(ax, result)
    ax.set_ylabel("detector statistic [1]")
    return ax


def plot_residual(result: SimResult, joint: int, ax=None):
    """The momentum residual of `joint` against its expected spread (the
    residual test's unit): a fault pulls it out of the band, (h − 1)·τ."""
    ax = _axes(ax)
    i = joint - 1
    band = 3.0 * result.residual_spread[:, i]
    ax.fill_between(result.t, -band, band, color="tab:blue", alpha=0.15, lw=0, label="±3 × expected spread")
    ax.plot(result.t, result.residual[:, i], color="tab:blue", lw=0.8, label=f"residual r{joint}")
    mark_events(ax, result, joint)
    ax.set_ylabel(f"r{joint} [N m]")
    return ax


def plot_fault_hypothesis(result: SimResult, ax=None):
    """Each joint's gain as the fault hypothesis fits it (dots, where the
    joint is tested) against the partial and total thresholds, and the gain
    the controller believes (lines). A flag needs the fit below the partial
    threshold while the fit is significant, explains the residual, the other
    joint is quiet and no payload explains it better."""
    ax = _axes(ax)
    config = result.scenario.controller if result.scenario is not None else None
    for i, color in enumerate(("tab:blue", "tab:orange")):
        ax.plot(result.t, np.clip(result.tested_gain[:, i], -0.5, 2.0), ".", ms=1.0, color=color,
                label=f"fault fit, joint {i + 1}")
        ax.plot(result.t, result.h_hat[:, i], color=color, lw=1.2, label=f"ĥ{i + 1} (believed)")
    if config is not None:
        ax.axhline(config.residual_partial_threshold, color="k", lw=0.8, ls="--", label="partial threshold")
        ax.axhline(config.residual_total_threshold, color="k", lw=0.8, ls=":", label="total threshold")
    ax.set_ylim(-0.55, 2.05)
    mark_events(ax, result)
    ax.set_ylabel("gain h [1]")
    return ax


def plot_decision(result: SimResult, ax=None):
    """The residual test's statistic per joint against its threshold (1): zero
    wherever one of the fault hypothesis's other conditions fails."""
    ax = _axes(ax)
    for i, color in enumerate(("tab:blue", "tab:orange")):
        ax.plot(result.t, result.statistic[:, i], color=color, lw=0.8, label=f"statistic, joint {i + 1}")
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="threshold (1)")
    mark_events(ax, result)
    ax.set_ylabel("statistic [1]")
    return ax


def plot_mode(result: SimResult, ax=None):
    from .result_table import MODE_NAMES
    ax = _axes(ax)
    ax.step(result.t, result.mode, where="post", color="k", lw=1.0)
    ax.set_yticks(range(len(MODE_NAMES)), MODE_NAMES, fontsize=7)
    ax.set_ylim(-0.5, len(MODE_NAMES) - 0.5)
    mark_events(ax, result)
    ax.set_ylabel("mode")
    return ax


def _zoom(ax, result: SimResult, window, last_row: bool) -> None:
    """The fault's window, labelled in milliseconds from the fault."""
    start, end = window
    fault = result.first_fault_event()
    ax.set_xlim(start, end)
    ticks = np.array(ax.get_xticks())
    ax.set_xticks(ticks, [f"{1e3 * (t - fault):.0f}" for t in ticks])
    ax.set_xlim(start, end)
    if last_row:
        ax.set_xlabel("ms from the fault")


def _annotate_delay(ax, result: SimResult, joint: int) -> None:
    fault, flagged = result.first_fault_event(), result.fault_time(joint)
    if fault is None or flagged is None or flagged < fault:
        return
    y = 0.9
    ax.annotate("", xy=(flagged, y), xytext=(fault, y), xycoords=("data", "axes fraction"),
                arrowprops=dict(arrowstyle="<->", color="k", lw=0.8))
    ax.text(0.5 * (fault + flagged), y + 0.02, f"{1e3 * (flagged - fault):.0f} ms",
            transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)


# ----------------------------------------------------------------- figures

def _grid(fig, rows: int, zoomed: bool):
    """One row per quantity: the whole run, and beside it the fault's window."""
    if not zoomed:
        return [(ax, None) for ax in fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]]
    axes = fig.subplots(rows, 2, sharex="col", squeeze=False, gridspec_kw=dict(width_ratios=(3, 1)))
    return [(row[0], row[1]) for row in axes]


def _stacked(result: SimResult, fig, figsize, panels, legends: int):
    """One panel per row, sharing the time axis; legends above the first `legends`."""
    fig = fig if fig is not None else _new_figure(figsize)
    axes = fig.subplots(len(panels), 1, sharex=True)
    for ax, panel in zip(axes, panels):
        panel(result, ax)
    for ax in axes[:legends]:
        _legend(ax)
    axes[-1].set_xlabel("time [s]")
    return fig


# The rows of the tracking figure, which the overview extends.
TRACKING_PANELS = (lambda r, ax: plot_angles(r, 1, ax), lambda r, ax: plot_angles(r, 2, ax), plot_error, plot_torque)


def tracking_figure(result: SimResult, fig=None):
    """Fig. 7 redrawn: θ1, θ2 against the desired path, the tracking error and
    the torques; payload shaded, the fault and the flag marked."""
    fig = _stacked(result, fig, (9, 8), TRACKING_PANELS, legends=4)
    fig.suptitle("Fig. 7: tracking", fontsize=10)
    return fig


def estimates_figure(result: SimResult, joint: int, fig=None):
    """Figs. 8 (joint 1) and 9 (joint 2) redrawn: the parameters this joint's
    estimator gives the law, and the fault's window, where the raw estimates blow up."""
    fig = fig if fig is not None else _new_figure((10, 2.4 * len(LAW_PARAMS[joint]) + 0.6))
    window = fault_window(result)
    params = LAW_PARAMS[joint]
    for row, ((ax, zoom_ax), param) in enumerate(zip(_grid(fig, len(params), window is not None), params)):
        plot_estimate(result, param, ax, joint)
        if zoom_ax is not None:
            plot_estimate(result, param, zoom_ax, joint, zoom=True)
            _zoom(zoom_ax, result, window, row == len(params) - 1)
            visible = (result.t >= window[0]) & (result.t <= window[1])
            raw = (result.raw_p1 if joint == 1 else result.raw_p2)[visible, RAW_COLUMNS[joint].index(param)]
            shown = np.concatenate([raw[np.isfinite(raw)], result.estimate[visible, PARAM_NAMES.index(param)]])
            margin = 0.05 * (shown.max() - shown.min()) + 1e-12
            zoom_ax.set_ylim(shown.min() - margin, shown.max() + margin)  # the blow-up, whole
    fig.axes[-1 if window is None else -2].set_xlabel("time [s]")
    fig.suptitle(f"Fig. {7 + joint}: joint {joint}'s estimator P{joint}", fontsize=10)
    _figure_legend(fig, fig.axes[0])
    return fig


RESIDUAL_PANELS = (lambda r, ax: plot_residual(r, 1, ax), lambda r, ax: plot_residual(r, 2, ax),
                   plot_fault_hypothesis, plot_decision)


def residual_detection_figure(result: SimResult, fig=None):
    """Fig. 10 for the momentum chain: what its detector sees. Each joint's
    residual against its expected spread, the fault hypothesis's fitted gain
    and the believed ĥ against the thresholds, and the decision statistic;
    beside each, the fault's window in ms with the delay written on."""
    fig = fig if fig is not None else _new_figure((10, 9))
    window = fault_window(result)
    rows = _grid(fig, len(RESIDUAL_PANELS), window is not None)
    for row, ((ax, zoom_ax), panel) in enumerate(zip(rows, RESIDUAL_PANELS)):
        panel(result, ax)
        _legend(ax, ncol=4)
        if zoom_ax is not None:
            panel(result, zoom_ax)
            _zoom(zoom_ax, result, window, row == len(RESIDUAL_PANELS) - 1)
            if row == len(RESIDUAL_PANELS) - 1:
                for joint in (1, 2):
                    _annotate_delay(zoom_ax, result, joint)
    rows[-1][0].set_xlabel("time [s]")
    fig.suptitle("Fig. 10: fault detection (momentum residual)", fontsize=10)
    return fig


def detection_figure(result: SimResult, fig=None):
    """Fig. 10 redrawn: each joint's statistic against its threshold, and the
    fault's window in ms, with the detection delay written on. For the
    momentum chain, residual_detection_figure."""
    if not _is_paper_detector(result):
        return residual_detection_figure(result, fig)
    fig = fig if fig is not None else _new_figure((10, 5.5))
    window = fault_window(result)
    for joint, (ax, zoom_ax) in zip((1, 2), _grid(fig, 2, window is not None)):
        plot_statistic(result, joint, ax)
        _legend(ax)
        if zoom_ax is not None:
            plot_statistic(result, joint, zoom_ax)
            _zoom(zoom_ax, result, window, joint == 2)
            _annotate_delay(zoom_ax, result, joint)
    fig.axes[-1 if window is None else -2].set_xlabel("time [s]")
    fig.suptitle("Fig. 10: fault detection", fontsize=10)
    return fig


def overview(result: SimResult, fig=None):
    """Angles, tracking error, torques, both statistics and the mode, one panel each."""
    return _stacked(result, fig, (9, 10), (*TRACKING_PANELS, plot_statistics, plot_mode), legends=5)


def paper_figures(result: SimResult, outdir) -> List[pathlib.Path]:
    """Write the four paper figures (PAPER_FIGURES) into `outdir`; returns
    their paths. Drawn on plain Figures: no pyplot state, no backend change."""
    from matplotlib.figure import Figure

    out = pathlib.Path(outdir)
    figures = ((PAPER_FIGURES[0], (9, 8), tracking_figure),
               (PAPER_FIGURES[1], (10, 5.4), lambda r, fig: estimates_figure(r, 1, fig)),
               (PAPER_FIGURES[2], (10, 7.8), lambda r, fig: estimates_figure(r, 2, fig)),
               (PAPER_FIGURES[3], (10, 5.5) if _is_paper_detector(result) else (10, 9), detection_figure))
    paths = []
    for name, size, draw in figures:
        draw(result, Figure(figsize=size, layout="constrained")).savefig(out / name, dpi=110)
        paths.append(out / name)
    return paths
