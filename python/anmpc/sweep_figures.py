"""The sweep's figures: detection-delay histogram, ROC (rates, and false
alarms per hour against the delay), false alarms by family (matplotlib
Figures, no pyplot, no backend change)."""

from __future__ import annotations

import numpy as np

from . import extras
from .metrics import roc


def sweep_figures(table) -> dict:
    """The sweep's figures as matplotlib Figures (no pyplot, no backend
    change): file name -> Figure."""
    extras.plotting()
    from matplotlib.figure import Figure

    ok = table[table["error"] == ""]
    return {"delay_histogram.png": _delay_histogram(Figure(figsize=(7, 4), layout="constrained"), ok),
            "roc.png": _roc(Figure(figsize=(5.5, 5), layout="constrained"), roc(ok)),
            "roc_per_hour.png": _roc_per_hour(Figure(figsize=(5.5, 4.5), layout="constrained"), roc(ok)),
            "false_alarms_by_family.png": _false_alarms_by_family(Figure(figsize=(6, 4), layout="constrained"), ok)}


def _false_alarms_by_family(fig, ok):
    ax = fig.add_subplot()
    families = sorted(set(ok["family"]))
    false_alarm = ok["j1_false_alarm"] | ok["j2_false_alarm"]
    rates = [100 * false_alarm[ok["family"] == f].mean() for f in families]
    counts = [int((ok["family"] == f).sum()) for f in families]
    bars = ax.bar(families, rates, color="tab:red")
    for bar, rate, count in zip(bars, rates, counts):
        ax.annotate(f"{rate:.0f} % of {count}", (bar.get_x() + bar.get_width() / 2, rate),
                    ha="center", va="bottom", fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("runs with a false alarm [%]")
    return fig


def _say(ax, text: str) -> None:
    """A panel with nothing to draw says so, instead of showing empty axes."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=9, wrap=True)
    ax.set_yticks([])


def _delay_histogram(fig, ok):
    ax = fig.add_subplot()
    faulted = ok[ok["fault"] != "none"]
    delays = {}
    for kind in ("total", "partial"):
        rows = faulted[faulted["fault"] == kind]
        joint_delay = np.where(rows["fault_joint"] == 1, rows["j1_delay"], rows["j2_delay"]).astype(float)
        delays[kind] = 1e3 * joint_delay[np.isfinite(joint_delay)]
    ax.set_xlabel("detection delay, from the fault or the first driven period [ms]")
    flagged = np.concatenate(list(delays.values()))
    if not flagged.size:
        early = int((faulted["j1_false_alarm"] | faulted["j2_false_alarm"]).sum())
        _say(ax, f"no fault was flagged: {len(faulted)} faulted runs, {early} of them stopped by a false alarm first"
             if len(faulted) else "no faulted runs")
        ax.set_xticks([])
        return fig
    low = max(flagged.min(), 1.0)
    bins = np.geomspace(low, max(flagged.max(), 10.0 * low), 40)  # a decade at least: equal delays make no bins
    for kind, values in delays.items():
        ax.hist(values, bins=bins, alpha=0.6, label=f"{kind} faults ({values.size} flagged)")
    ax.set_xscale("log")
    ax.set_ylabel("runs")
    ax.legend()
    return fig


# Labels of ROC points closer than this (points, at the label's font size)
# would print on top of each other: such runs of points share one label.
LABEL_WIDTH, LABEL_HEIGHT = 34.0, 10.0


def _roc(fig, points):
    fa = np.array([p["false_alarm_rate"] for p in points])
    det = np.array([p["detection_rate"] for p in points])
    # Linear below 1 %, logarithmic above: good detectors live near 0.
    ax = _threshold_axes(fig, 0.01, "false-alarm rate (runs)", "detection rate (faulted runs)")
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(-0.02, 1.02)
    if not np.isfinite(det).any():
        _say(ax, "no faulted runs: no detection rate")
        return fig
    ax.plot(fa, det, "o-", color="tab:blue")
    for first, last in _label_runs(ax, fa, det):
        right = fa[first] > 0.3  # near the right edge: the label to the point's left, inside the frame
        ax.annotate(_scales_label(points, first, last), (fa[first], det[first]), textcoords="offset points",
                    xytext=(-4 if right else 4, -10), ha="right" if right else "left", fontsize=7)
    return fig


def _roc_per_hour(fig, points):
    """The trade a user sets the threshold by: false alarms per hour of
    healthy operation against the delay (median and p95) of the faults found."""
    rate = np.array([p["false_alarms_per_hour"] for p in points])
    median = 1e3 * np.array([p["median_delay"] for p in points])
    p95 = 1e3 * np.array([p["p95_delay"] for p in points])
    ax = _threshold_axes(fig, 1.0, "false alarms per hour of healthy operation", "detection delay [ms]")
    if not np.isfinite(median).any():
        _say(ax, "no fault detected: no delay")
        return fig
    ax.set_yscale("log")
    ax.plot(rate, median, "o-", color="tab:blue", label="median")
    ax.plot(rate, p95, "s--", color="tab:orange", label="p95")
    ax.legend(fontsize=8)
    for first, last in _label_runs(ax, rate, median):
        right = rate[first] >= np.nanmax(rate)  # at the right edge: the label to the point's left
        ax.annotate(_scales_label(points, first, last), (rate[first], median[first]), textcoords="offset points",
                    xytext=(-4 if right else 4, -10), ha="right" if right else "left", fontsize=7)
    return fig


def _threshold_axes(fig, linear_below: float, xlabel: str, ylabel: str):
    """A panel of points over the detector's threshold, its false alarms on a
    scale linear below `linear_below` and logarithmic above."""
    ax = fig.add_subplot()
    ax.set_xscale("symlog", linthresh=linear_below, linscale=0.5)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title("ROC over the detector's threshold (×: scale of the configured one)", fontsize=9)
    return ax


def _scales_label(points, first: int, last: int) -> str:
    """The threshold scales of a run of points that share one label."""
    low, high = points[first]["scale"], points[last]["scale"]
    return f"×{low:.2g}" if first == last else f"×{low:.2g}–{high:.2g}"


def _label_runs(ax, x, y):
    """(first, last) index of each run of consecutive points whose labels
    would overlap the run's first one (in points on the page)."""
    at = ax.transData.transform(np.column_stack([x, y])) * 72.0 / ax.figure.dpi
    runs = []
    for i in range(len(x)):
        if runs and np.all(np.abs(at[i] - at[runs[-1][0]]) < (LABEL_WIDTH, LABEL_HEIGHT)):
            runs[-1][1] = i
        else:
            runs.append([i, i])
    return runs
