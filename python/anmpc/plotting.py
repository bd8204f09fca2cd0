"""Figures 7-10 of the paper from a SimResult (needs matplotlib: the `plot` extra)."""

from __future__ import annotations

import pathlib
from typing import List

import numpy as np

from .results import SimResult


def _pyplot():
    try:
        import matplotlib
    except ImportError as error:  # pragma: no cover - depends on the install
        raise ImportError("plotting needs matplotlib: pip install 'anmpc[plot]'") from error
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _mark_events(ax, result: SimResult) -> None:
    for t, joint, _gain in result.fault_events:
        ax.axvline(t, color="tab:red", lw=0.8, ls=":", label=f"actuator {int(joint)} fails")


def _estimates(result: SimResult, path, title, columns, raw, raw_columns) -> None:
    plt = _pyplot()
    names = {0: "c1", 1: "c2", 2: "c3", 3: "μ1", 4: "μ2"}
    fig, axes = plt.subplots(len(columns), 1, figsize=(9, 2.2 * len(columns)), sharex=True)
    for ax, col, raw_col in zip(axes, columns, raw_columns):
        truth = result.true_params[:, col]
        ax.plot(result.t, raw[:, raw_col], ".", ms=0.6, color="0.75", label="raw estimate")
        ax.plot(result.t, result.estimate[:, col], color="tab:blue", lw=1.2, label="mode-filtered (used)")
        ax.plot(result.t, truth, "k--", lw=1.0, label="true")
        span = truth.max() - truth.min()
        ax.set_ylim(truth.min() - 0.5 * span - 0.3 * truth.min(), truth.max() + 0.5 * span + 0.3 * truth.max())
        ax.set_ylabel(names[col])
        _mark_events(ax, result)
    axes[0].set_title(title)
    axes[0].legend(loc="upper left", fontsize=8, ncol=4)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def paper_figures(result: SimResult, outdir) -> List[pathlib.Path]:
    """Write fig7_tracking.png, fig8_estimates_joint1.png, fig9_estimates_joint2.png
    and fig10_fault_detection.png into `outdir`; returns their paths."""
    plt = _pyplot()
    out = pathlib.Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / name for name in ("fig7_tracking.png", "fig8_estimates_joint1.png",
                                     "fig9_estimates_joint2.png", "fig10_fault_detection.png")]

    fig, axes = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    for joint, ax in enumerate(axes):
        ax.plot(result.t, result.theta[:, joint], color="tab:blue", lw=1.2, label="measured θ")
        ax.plot(result.t, result.theta_des[:, joint], "k--", lw=0.9, label="desired θˢ")
        ax.set_ylabel(f"θ{joint + 1} [rad]")
        _mark_events(ax, result)
    axes[0].set_title("Fig. 7: tracking (payload 10-20 s)")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(paths[0], dpi=110)
    plt.close(fig)

    _estimates(result, paths[1], "Fig. 8: joint 1 estimator P1 (c1, μ1 used by the law)",
               [0, 3], result.raw_p1, [0, 3])
    _estimates(result, paths[2], "Fig. 9: joint 2 estimator P2 (c2, c3, μ2 used by the law)",
               [1, 2, 4], result.raw_p2, [0, 1, 2])

    fig, axes = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    for joint, ax in enumerate(axes):
        threshold = result.v_threshold[joint]
        ax.semilogy(result.t, np.maximum(result.v[:, joint], 1e-6), color="tab:blue", lw=1.2,
                    label=f"V{joint + 1}")
        ax.axhline(threshold, color="tab:orange", lw=1.0, label=f"threshold V{joint + 1}ˢ = {threshold:g}")
        flagged = result.fault_time(joint + 1)
        if flagged is not None:
            ax.axvline(flagged, color="tab:green", lw=1.2, label=f"flagged at {flagged:.3f} s")
        _mark_events(ax, result)
        ax.set_ylabel(f"V{joint + 1}")
        ax.legend(loc="upper left", fontsize=8)
    axes[0].set_title("Fig. 10: fault detection (21)-(23)")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(paths[3], dpi=110)
    plt.close(fig)
    return paths


def sweep_figures(table) -> dict:
    """The sweep's figures as matplotlib Figures (no pyplot, no backend
    change): file name -> Figure."""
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
