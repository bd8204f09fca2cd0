"""SimResult as tables and files: to_pandas, to_xarray, the streamed CSV and
the npz, each checked against the result's own arrays and the enums' names."""

import io
import tracemalloc

import numpy as np
import pandas as pd
import pytest

import anmpc
from anmpc import result_table


@pytest.fixture(scope="module")
def short_result():
    """10 s with a fault on joint 1 at 8 s: every mode but EXCITATION, flags, a stop."""
    return anmpc.simulate(anmpc.scenarios.paper(duration=10.0, fault_joint=1, fault_time=8.0,
                                                payload_interval=(3.0, 6.0)))


def test_to_pandas_holds_every_series_with_names_and_units(short_result):
    r = short_result
    frame = r.to_pandas()
    np.testing.assert_array_equal(frame.index.to_numpy(), r.t)
    np.testing.assert_array_equal(frame["theta_j2"].to_numpy(), r.theta[:, 1])
    np.testing.assert_array_equal(frame["theta_measured_j1"].to_numpy(), r.theta_measured[:, 0])
    np.testing.assert_array_equal(frame["estimate_mu2"].to_numpy(), r.estimate[:, 4])
    np.testing.assert_array_equal(frame["raw_p1_mu1"].to_numpy(), r.raw_p1[:, 3])
    np.testing.assert_array_equal(frame["raw_p2_c3"].to_numpy(), r.raw_p2[:, 1])
    np.testing.assert_array_equal(frame["fault_j1"].to_numpy(), r.fault[:, 0])
    assert isinstance(frame["mode"].dtype, pd.CategoricalDtype)
    stop = r.fault_time(1)
    assert frame["mode"].loc[stop] == anmpc.Mode.SAFE_STOP.name
    assert (frame["mode"].cat.codes.to_numpy() == r.mode).all()
    assert frame["reason"].loc[stop] == "actuator_fault"
    assert frame["fault_kind_j1"].iloc[-1] == "total"
    assert frame.attrs["units"]["theta_j1"] == "rad" and frame.attrs["units"]["tau_j2"] == "N m"
    assert frame.attrs["units"]["estimate_c1"] == "kg m^2" and frame.attrs["units"]["true_mu1"] == "N m s"
    assert frame.attrs["anmpc_version"] == anmpc.__version__
    assert anmpc.Scenario.from_dict(__import__("json").loads(frame.attrs["scenario"])).duration == 10.0


def test_raw_estimates_are_nan_where_none_was_produced(short_result):
    """After the stop the controller estimates nothing: the raw columns say so."""
    r = short_result
    after = r.t > r.fault_time(1)
    assert np.isnan(r.raw_p1[after]).all() and np.isnan(r.raw_p2[after]).all()
    before = (r.t > 1.0) & (r.t < 8.0)
    assert np.isfinite(r.raw_p2[before]).mean() > 0.5


def test_to_xarray_dimensions_and_values(short_result):
    r = short_result
    ds = r.to_xarray()
    assert ds["theta"].dims == ("time", "joint") and list(ds["joint"].values) == [1, 2]
    assert ds["estimate"].dims == ("time", "param") and list(ds["param"].values) == list(anmpc.metrics.PARAM_NAMES)
    assert ds["raw_p1"].dims == ("time", "p1_param")
    np.testing.assert_array_equal(ds["tau"].sel(joint=2).values, r.tau[:, 1])
    np.testing.assert_array_equal(ds["true_params"].sel(param="c2").values, r.true_params[:, 1])
    assert ds["mode"].attrs["flag_meanings"].split() == [m for m in anmpc.Mode.__members__]
    assert ds["theta"].attrs["units"] == "rad" and ds["time"].attrs["units"] == "s"
    assert ds.attrs["anmpc_version"] == anmpc.__version__ and '"duration": 10.0' in ds.attrs["scenario"]


def test_csv_reads_back_as_the_dataframe(short_result):
    text = io.StringIO()
    result_table.write_csv(short_result, text, chunk_rows=777)  # chunks that do not divide the rows
    back = pd.read_csv(io.StringIO(text.getvalue()), index_col="t")
    frame = short_result.to_pandas()
    assert list(back.columns) == list(frame.columns)
    for name in frame.columns:
        if isinstance(frame[name].dtype, pd.CategoricalDtype):
            assert (back[name].to_numpy() == frame[name].astype(str).to_numpy()).all(), name
        else:  # repr of a double reads back to the same double
            np.testing.assert_array_equal(back[name].to_numpy(dtype=float), frame[name].to_numpy(dtype=float))


def test_csv_streams_in_bounded_memory(tmp_path):
    """A 60 s run (60,000 rows): writing it allocates a small fraction of the file's size."""
    r = anmpc.simulate(anmpc.scenarios.paper(duration=60.0, fault_time=None, payload_interval=None))
    tracemalloc.start()
    r.to_csv(tmp_path / "long.csv")
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    size = (tmp_path / "long.csv").stat().st_size
    assert size > 25e6
    assert peak < 0.1 * size, (peak, size)


def test_npz_keeps_the_scenario_and_version(short_result, tmp_path):
    short_result.to_npz(tmp_path / "r.npz")
    back = anmpc.SimResult.from_npz(tmp_path / "r.npz")
    assert back.version == anmpc.__version__
    assert back.scenario.to_dict() == short_result.scenario.to_dict()
    rerun = anmpc.simulate(back.scenario)
    np.testing.assert_array_equal(rerun.tau, short_result.tau)  # the file says how to make it again


def test_modes_compare_with_the_enum(short_result):
    """Mode is an enum.IntEnum: comparisons with the result's arrays mean what they say."""
    import enum
    assert issubclass(anmpc.Mode, enum.IntEnum)
    r = short_result
    np.testing.assert_array_equal(r.mode == anmpc.Mode.SAFE_STOP, r.t >= r.fault_time(1))
