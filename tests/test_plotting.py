"""Figures: drawn on the caller's axes and figures, returned, never switching
the backend; the paper figures and the overview; the arm animation."""

import dataclasses
import subprocess
import sys

import numpy as np
import pytest

import anmpc
from anmpc import plotting
from anmpc.scenarios import TABLE_II
from anmpc.animation import arm_figure, frame_durations, frame_indices, link_points

matplotlib = pytest.importorskip("matplotlib")
from matplotlib.figure import Figure  # noqa: E402


@pytest.fixture(scope="module")
def result():
    return anmpc.simulate(anmpc.scenarios.paper(duration=6.0, fault_time=5.0, payload_interval=(2.0, 4.0)))


def test_panels_draw_on_the_given_axes_and_figures(result):
    fig = Figure()
    draws = (lambda a: plotting.plot_angles(result, 1, a), lambda a: plotting.plot_error(result, a),
             lambda a: plotting.plot_torque(result, a), lambda a: plotting.plot_statistic(result, 2, a),
             lambda a: plotting.plot_estimate(result, "c2", a, joint=2),
             lambda a: plotting.plot_statistics(result, a), lambda a: plotting.plot_mode(result, a))
    for i, draw in enumerate(draws):
        ax = fig.add_subplot(len(draws), 1, i + 1)
        assert draw(ax) is ax and ax.lines
    assert len(fig.axes) == len(draws)
    for draw in (plotting.tracking_figure, plotting.detection_figure, plotting.overview,
                 lambda r, fig: plotting.estimates_figure(r, 1, fig)):
        target = Figure()
        assert draw(result, fig=target) is target and len(target.axes) >= 2
    assert result.plot(fig=Figure()).axes[0].get_ylabel() == "θ1 [rad]"


def test_the_backend_is_never_changed():
    """Importing anmpc, drawing and writing the paper figures leave the user's backend alone."""
    code = ("import matplotlib; matplotlib.use('svg'); import anmpc, tempfile;"
            "r = anmpc.simulate(anmpc.scenarios.paper(duration=1.0)); r.plot();"
            "anmpc.plotting.paper_figures(r, tempfile.mkdtemp());"
            "print(matplotlib.get_backend())")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "svg"


def test_detection_figure_marks_the_delay_and_keeps_the_threshold_inside(result):
    fig = plotting.detection_figure(result, fig=Figure())
    main, zoom = fig.axes[2], fig.axes[3]  # joint 2: the whole run and the fault's window
    low, high = main.get_ylim()
    assert low < 0.5 < high and low * 2 < 0.5 and 0.5 * 2 < high
    delay_ms = 1e3 * (result.fault_time(2) - 5.0)
    assert any(t.get_text() == f"{delay_ms:.0f} ms" for t in zoom.texts)
    assert zoom.get_xlabel() == "ms from the fault"


def test_payload_is_shaded_where_the_parameters_change(result):
    np.testing.assert_allclose(plotting.payload_intervals(result), [(2.0, 4.0)], atol=1e-12)


def test_arm_geometry_matches_the_closed_form():
    p = link_points(np.array([[np.pi / 2, -np.pi / 2]]), lengths=(1.0, 2.0))[0]
    np.testing.assert_allclose(p, [[0, 0], [0, 1], [2, 1]], atol=1e-12)


def test_animation_frames_count_and_differ(result, tmp_path):
    from PIL import Image, ImageSequence
    path = anmpc.animate(result, tmp_path / "arm.gif", fps=10, size=2.0, dpi=50)
    with Image.open(path) as gif:
        frames = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(gif)]
        durations = [f.info["duration"] for f in ImageSequence.Iterator(gif)]
    assert durations == frame_durations(result, frame_indices(result, 10, 1.0), 1.0) == [100] * 60
    assert len(frames) == len(frame_indices(result, 10, 1.0)) == 60
    assert frames[0].shape == (130, 100, 3)
    assert np.abs(frames[0].astype(int) - frames[30].astype(int)).sum() > 0
    with pytest.raises(ValueError, match="^fps"):
        anmpc.animate(result, tmp_path / "x.gif", fps=0)


@pytest.mark.parametrize("fps, speed", [(15, 1.0), (10, 1.0), (24, 2.0), (7, 0.5)])
def test_frames_play_at_the_run_s_pace(result, fps, speed):
    """Frame i is shown at i / fps seconds of video and at its row's run time
    / speed, both to within the GIF's 5 ms rounding, with no drift."""
    frames = frame_indices(result, fps, speed)
    starts = np.concatenate([[0], np.cumsum(frame_durations(result, frames, speed))[:-1]]) / 1e3
    run_time = (result.t[frames] - result.t[0]) / speed
    np.testing.assert_allclose(starts, run_time, atol=0.005 + 1e-9)
    np.testing.assert_allclose(run_time, np.arange(len(frames)) / fps, atol=result.dt / speed / 2 + 1e-9)


def test_the_frame_holds_the_arm_and_its_legend(tmp_path):
    """The whole reach, markers included, inside the axes; the text and the
    legend outside it: no pose of the arm leaves the frame or hides under them."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig, ax, artists = arm_figure(3.2, 80)
    artists["text"].set_text("t =  30.00 s\nmode EXCITATION\nflags J1 J2")
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    box = ax.get_window_extent(renderer)
    assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= fig.bbox.x1 + 1e-9 and box.y1 <= fig.bbox.y1 + 1e-9
    reach = (TABLE_II["l1"] + TABLE_II["l2"]) * np.array([[1, 0], [0, 1], [-1, 0], [0, -1]])
    marker_px = artists["arm"].get_markersize() / 72 * fig.dpi / 2
    for corner in ax.transData.transform(reach):
        assert box.x0 + marker_px <= corner[0] <= box.x1 - marker_px
        assert box.y0 + marker_px <= corner[1] <= box.y1 - marker_px
    legend = fig.legends[0]
    assert [t.get_text() for t in legend.get_texts()] == ["arm (true angles)", "desired pose", "tip, last second"]
    top, bottom = ax.transData.transform([[0, reach[0, 0]], [0, -reach[0, 0]]])[:, 1]
    assert artists["text"].get_window_extent(renderer).y0 >= top
    assert legend.get_window_extent(renderer).y1 <= bottom


@pytest.fixture(scope="module")
def half_fault():
    """The paper scenario on the momentum chain, joint 2 at h = 0.5 from 25 s."""
    scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain())
    events = [anmpc.ActuatorFault(e.t, e.joint, 0.5) if isinstance(e, anmpc.ActuatorFault) else e
              for e in scenario.events]
    return anmpc.simulate(dataclasses.replace(scenario, events=events))


def test_the_residual_detector_s_view_is_logged(half_fault, result):
    r = half_fault
    healthy = r.t < 25.0
    # The fault hypothesis r = (h - 1) tau fits h = 1 on the healthy arm, and the
    # residual stays within its expected spread.
    np.testing.assert_allclose(np.nanmedian(r.tested_gain[healthy], axis=0), 1.0, atol=1e-3)
    assert np.all(np.mean(np.abs(r.residual[healthy]) <= 3 * r.residual_spread[healthy], axis=0) > 0.95)
    flagged = np.searchsorted(r.t, r.fault_time(2))
    assert r.tested_gain[flagged, 1] < r.scenario.controller.residual_partial_threshold
    assert np.all(np.isnan(r.tested_gain[flagged + 1:, 1]))  # a flagged joint is no longer tested
    # The paper's chain has no residual test, and the momentum chain no V.
    assert result.residual is None and result.residual_spread is None and result.tested_gain is None
    assert r.v is None and result.v is not None


def test_the_momentum_chain_s_detection_figure_shows_what_its_detector_sees(half_fault):
    fig = plotting.detection_figure(half_fault, fig=Figure())
    labels = [ax.get_ylabel() for ax in fig.axes[::2]]
    assert labels == ["r1 [N m]", "r2 [N m]", "gain h [1]", "statistic [1]"]
    assert fig.axes[2].collections  # the residual's band
    delay_ms = 1e3 * (half_fault.fault_time(2) - 25.0)
    assert any(t.get_text() == f"{delay_ms:.0f} ms" for t in fig.axes[-1].texts)
