"""The sweep's figures stay legible in degenerate sweeps: a panel with nothing
to draw says so, and the ROC's threshold labels never overlap."""

import numpy as np
import pytest

from anmpc.metrics import ROC_SCALES
from anmpc.sweep_figures import sweep_figures

pandas = pytest.importorskip("pandas")
pytest.importorskip("matplotlib")


def table(runs, flagged_delay, false_alarm, peak, detected_up_to):
    """A sweep table with the columns the figures read: every run faulted on
    joint 1, flagged after `flagged_delay` s (NaN: never), detected at scales
    up to `detected_up_to` (per run)."""
    rows = []
    for i in range(runs):
        row = dict(error="", family=("cosine", "sines")[i % 2], fault="total" if i % 2 else "partial",
                   fault_joint=1, j1_delay=flagged_delay, j2_delay=np.nan, j1_false_alarm=false_alarm[i],
                   j2_false_alarm=False, stat_peak_j1=peak[i], stat_peak_j2=0.0, healthy_time=10.0)
        for scale in ROC_SCALES:
            row[f"roc_delay_x{scale:.3g}"] = 0.03 if scale <= detected_up_to[i] else np.nan
        rows.append(row)
    return pandas.DataFrame(rows)


def drawn_texts(fig):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    return [(t.get_text(), t.get_window_extent(renderer)) for t in fig.axes[0].texts]


def test_no_detection_is_said_on_the_delay_panel():
    every_run_false_alarms = table(10, np.nan, [True] * 10, [5.0] * 10, [0.0] * 10)
    fig = sweep_figures(every_run_false_alarms)["delay_histogram.png"]
    (text, _), = drawn_texts(fig)
    assert text == "no fault was flagged: 10 faulted runs, 10 of them stopped by a false alarm first"
    assert not fig.axes[0].patches  # no empty histogram drawn


def test_equal_delays_make_a_histogram():
    fig = sweep_figures(table(10, 0.03, [False] * 10, [0.1] * 10, [9.0] * 10))["delay_histogram.png"]
    assert sum(bar.get_height() for bar in fig.axes[0].patches) == 10


@pytest.mark.parametrize("case", ["one point", "spread", "close pairs"])
def test_roc_labels_never_overlap(case):
    runs = 40
    rng = np.random.default_rng(3)
    if case == "one point":  # every scale gives the same rates
        t = table(runs, np.nan, [True] * runs, [5.0] * runs, [0.0] * runs)
    elif case == "spread":
        t = table(runs, 0.03, [False] * runs, rng.uniform(0, 4.5, runs), rng.uniform(0, 4.5, runs))
    else:  # rates that differ by one run in forty
        t = table(runs, 0.03, [False] * runs, np.full(runs, 0.1), np.r_[np.full(runs - 1, 9.0), 1.2])
    labels = drawn_texts(sweep_figures(t)["roc.png"])
    assert labels
    covered = sorted(s for text, _ in labels for s in _scales(text))
    assert covered[0] == pytest.approx(ROC_SCALES[0], rel=0.01) and covered[-1] == pytest.approx(ROC_SCALES[-1])
    for i, (_, a) in enumerate(labels):
        for _, b in labels[i + 1:]:
            assert not a.overlaps(b), [text for text, _ in labels]


def _scales(label):
    return [float(x) for x in label.lstrip("×").split("–")]
