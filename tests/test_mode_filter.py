"""docs/design.md §6: the histogram mode filter against a brute-force numpy evaluation."""

import numpy as np
import pytest

from anmpc import _core

EXACT = _core.ModeMethod.exact  # the method brute_force_mode evaluates


def brute_force_mode(samples, trim=0.1, bins=8, levels=3):
    """The definition, evaluated from scratch with explicit bin membership."""
    s = np.sort(np.asarray(samples, float))
    n = len(s)
    cut = int(trim * n)
    lo, hi = s[cut], s[n - 1 - cut]
    inside = s[(s >= lo) & (s <= hi)]
    for _ in range(levels):
        if not hi > lo:
            break
        w = (hi - lo) / bins
        best = None
        for j in range(bins):
            left = lo + j * w
            if j == bins - 1:
                members = inside[inside >= left]
            else:
                members = inside[(inside >= left) & (inside < lo + (j + 1) * w)]
            if best is None or len(members) > len(best):
                best = members
        inside = best
        lo, hi = inside[0], inside[-1]
    return np.median(inside)


@pytest.mark.parametrize("window", [7, 50, 200])
def test_matches_brute_force_on_random_windows(window, rng):
    f = _core.ModeFilter(window=window, min_fill=1, prior=0.0, method=EXACT)
    stream = np.concatenate([rng.normal(1.0, 0.01, 3 * window),
                             rng.standard_cauchy(2 * window),
                             np.round(rng.normal(size=window), 2)])  # with ties
    for i, x in enumerate(stream):
        f.push(x)
        recent = stream[max(0, i + 1 - window):i + 1]
        assert f.value == brute_force_mode(recent)
        assert f.size == len(recent)


@pytest.mark.parametrize("trim, bins, levels", [(0.0, 1, 1), (0.25, 16, 2), (0.05, 5, 6)])
def test_matches_brute_force_for_other_settings(trim, bins, levels, rng):
    f = _core.ModeFilter(window=100, min_fill=1, trim=trim, bins=bins, levels=levels, method=EXACT)
    stream = rng.lognormal(size=500)
    for i, x in enumerate(stream):
        f.push(x)
        assert f.value == brute_force_mode(stream[max(0, i - 99):i + 1], trim, bins, levels)


@pytest.mark.parametrize("method", [EXACT, _core.ModeMethod.grid])
def test_robust_to_thirty_percent_wild_outliers(method, rng):
    centre = 0.0483
    inliers = rng.normal(centre, 0.002 * centre, 140)
    outliers = rng.standard_cauchy(60) * 1e3  # 30 %, scale 1e3
    stream = rng.permutation(np.concatenate([inliers, outliers]))
    f = _core.ModeFilter(window=200, min_fill=50, method=method)
    for x in stream:
        f.push(x)
    assert abs(f.value / centre - 1) <= 0.01
    assert abs(np.mean(stream) / centre - 1) > 100  # a plain mean is off by orders of magnitude


def test_prior_until_min_fill():
    f = _core.ModeFilter(window=200, min_fill=50, prior=0.0711)
    for _ in range(49):
        f.push(5.0)
        assert f.value == 0.0711
    f.push(5.0)
    assert f.value == 5.0


def test_follows_a_step_change_within_the_window(rng):
    f = _core.ModeFilter(window=200, min_fill=50)
    for x in rng.normal(1.0, 0.001, 400):
        f.push(x)
    moved_after = None
    for i, x in enumerate(rng.normal(2.0, 0.002, 200)):
        f.push(x)
        if moved_after is None and abs(f.value - 2.0) < 0.01:
            moved_after = i + 1
    assert moved_after is not None and moved_after <= 200
    assert abs(f.value - 2.0) < 0.01


def test_rejects_bad_settings():
    with pytest.raises(ValueError, match="^mode_min_fill: "):
        _core.ModeFilter(window=10, min_fill=20)
    with pytest.raises(ValueError, match="^mode_trim: "):
        _core.ModeFilter(trim=0.5)
    with pytest.raises(ValueError, match="^sample: "):
        _core.ModeFilter().push(float("nan"))


@pytest.mark.parametrize("stride, phase", [(7, 0), (7, 3), (2, 1)])
def test_stride_refreshes_the_mode_at_its_phase(stride, phase, rng):
    """With mode_stride > 1 the value is the mode of the window as it stood at
    the last sample of this filter's turn."""
    f = _core.ModeFilter(window=60, min_fill=10, stride=stride, phase=phase, prior=-1.0, method=EXACT)
    stream = rng.normal(size=400)
    expected = -1.0
    for i, x in enumerate(stream):
        f.push(x)
        if i % stride == phase and i + 1 >= 10:
            expected = brute_force_mode(stream[max(0, i - 59):i + 1])
        assert f.value == expected


class GridReference:
    """The grid method's definition (docs/design.md §6), evaluated from scratch
    at every sample: the grid is the trimmed quantile range of the window at
    the last rebuild, cut into bins**levels cells; a rebuild happens at the
    first mode, every `window` samples after, and when more than 4 cut + 1 of
    the window's samples lie outside the grid. The value is the median of the
    samples in the final cell of the descent."""

    def __init__(self, window, trim=0.1, bins=8, levels=3):
        self.window, self.trim, self.bins, self.levels = window, trim, bins, levels
        self.cells = bins ** levels
        self.lo = self.hi = None
        self.since = 0

    def cell(self, x):
        if not (self.lo <= x <= self.hi):
            return -1
        c = int((x - self.lo) * self.scale)
        return min(c, self.cells - 1)

    def value(self, recent):
        n = len(recent)
        cut = int(self.trim * n)
        if self.lo is not None:
            self.since += 1
        outside = None if self.lo is None else sum(self.cell(x) < 0 for x in recent)
        if self.lo is None or self.since >= self.window or outside > 4 * cut + 1:
            s = np.sort(recent)
            self.lo, self.hi = s[cut], s[n - 1 - cut]
            self.scale = self.cells / (self.hi - self.lo) if self.hi > self.lo else 0.0
            self.since = 0
        cells = np.array([self.cell(x) for x in recent])
        cells = cells[cells >= 0]
        group = 0
        for level in range(self.levels):
            width = self.bins ** (self.levels - 1 - level)  # finest cells per group at this level
            counts = [np.sum(cells // width == group * self.bins + j) for j in range(self.bins)]
            group = group * self.bins + int(np.argmax(counts))  # argmax: the first on ties
        members = [x for x in recent if self.cell(x) == group]
        if members:
            return np.median(members)
        return self.lo if not self.scale > 0 else self.lo + (group + 0.5) / self.scale


@pytest.mark.parametrize("window, trim, bins, levels", [(50, 0.1, 8, 3), (20, 0.0, 4, 2), (30, 0.25, 3, 4)])
def test_grid_method_matches_its_definition(window, trim, bins, levels, rng):
    f = _core.ModeFilter(window=window, min_fill=1, trim=trim, bins=bins, levels=levels,
                         method=_core.ModeMethod.grid)
    reference = GridReference(window, trim, bins, levels)
    # Settled, then a step the grid must follow, then heavy tails and ties.
    stream = np.concatenate([rng.normal(1.0, 0.01, 3 * window), rng.normal(1.5, 0.01, 2 * window),
                             rng.standard_cauchy(2 * window), np.round(rng.normal(size=window), 1)])
    for i, x in enumerate(stream):
        f.push(x)
        assert f.value == reference.value(stream[max(0, i + 1 - window):i + 1]), i
    assert f.rebuilds > len(stream) // window  # the periodic ones, and some for drift


@pytest.mark.parametrize("window", [7, 8, 9, 200])
def test_grid_on_a_constant_stream_is_that_constant(window):
    """Every sample of the window is then a member of the final cell, and the
    member list is as long as the window."""
    f = _core.ModeFilter(window=window, min_fill=1, method=_core.ModeMethod.grid)
    for i in range(3 * window):
        f.push(0.0483)
        assert f.value == 0.0483, i


def test_grid_and_exact_agree_on_the_paper_stream(paper_result):
    """The two methods side by side on the paper run's raw estimates (before the
    fault): their values differ by a median of under 0.1 % per parameter."""
    before = paper_result.t < 25.0
    for raw in (paper_result.raw_p1[before], paper_result.raw_p2[before]):
        for column in raw.T:
            samples = column[np.isfinite(column)]
            exact, grid = _core.ModeFilter(method=EXACT), _core.ModeFilter(method=_core.ModeMethod.grid)
            differences = []
            for x in samples:
                exact.push(x)
                grid.push(x)
                if exact.size >= 50:
                    differences.append(abs(grid.value / exact.value - 1))
            assert np.median(differences) < 1e-3
