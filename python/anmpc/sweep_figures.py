"""The sweep's figures: detection-delay histogram, ROC, false alarms by
family (matplotlib Figures, no pyplot, no backend change)."""

from __future__ import annotations

import numpy as np

from . import extras


def sweep_figures(table) -> dict:
    """The sweep's figures as matplotlib Figures (no pyplot, no backend
    change): file name -> Figure."""
    extras.plotting()
    from matplotlib.figure import Figure

    from .sweeps import roc

    ok = table[table["error"] == ""]
    figures = {}

    fig = Figure(figsize=(7, 4), layout="constrained")
    ax = fig.add_subplot()
    faulted = ok[ok["fault"] != "none"]
    delays = {}
    for kind in ("total", "partial"):
        rows = faulted[faulted["fault"] == kind]
        joint_delay = np.where(rows["fault_joint"] == 1, rows["j1_delay"], rows["j2_delay"]).astype(float)
        delays[kind] = 1e3 * joint_delay[np.isfinite(joint_delay)]
    finite = np.concatenate([d for d in delays.values()] + [np.array([1.0])])
    bins = np.geomspace(max(finite.min(), 1.0), max(finite.max(), 10.0), 40)
    for kind, values in delays.items():
        ax.hist(values, bins=bins, alpha=0.6, label=f"{kind} faults ({values.size} flagged)")
    ax.set_xscale("log")
    ax.set_xlabel("detection delay, from the fault or the first driven period [ms]")
    ax.set_ylabel("runs")
    ax.legend()
    figures["delay_histogram.png"] = fig

    fig = Figure(figsize=(5.5, 5), layout="constrained")
    ax = fig.add_subplot()
    points = roc(ok)
    fa = [p["false_alarm_rate"] for p in points]
    det = [p["detection_rate"] for p in points]
    ax.plot(fa, det, "o-", color="tab:blue")
    for p in points:
        ax.annotate(f"×{p['scale']:.2g}", (p["false_alarm_rate"], p["detection_rate"]),
                    textcoords="offset points", xytext=(4, -10), fontsize=7)
    # Linear below 1 %, logarithmic above: good detectors live near 0.
    ax.set_xscale("symlog", linthresh=0.01, linscale=0.5)
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(-0.02, 1.02)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_xlabel("false-alarm rate (runs)")
    ax.set_ylabel("detection rate (faulted runs)")
    ax.set_title("ROC over the detector's threshold (×: scale of the configured one)", fontsize=9)
    figures["roc.png"] = fig

    fig = Figure(figsize=(6, 4), layout="constrained")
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
    figures["false_alarms_by_family.png"] = fig
    return figures
