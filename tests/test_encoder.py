"""The encoder model: quantization, Gaussian noise, delay; exact angles without it."""

import dataclasses
import math

import numpy as np
import pytest
from scipy import stats

import anmpc


def run(sensor, duration=2.0, **changes):
    scenario = anmpc.scenarios.paper(duration=duration, fault_time=None, payload_interval=None)
    return anmpc.simulate(dataclasses.replace(scenario, sensor=sensor, **changes))


@pytest.mark.parametrize("counts", [2**12, 2**16, 2**20])
def test_quantization_error_at_most_half_a_count(counts):
    r = run(anmpc.Encoder(counts_per_rev=counts))
    q = 2 * math.pi / counts
    err = np.abs(r.theta_measured - r.theta)
    assert err.max() <= q / 2 * (1 + 1e-9)
    assert err.max() > 0.4 * q  # the error spans the count, not a fraction of it
    counts_read = r.theta_measured / q
    np.testing.assert_allclose(counts_read, np.round(counts_read), atol=1e-6)


def test_noise_is_gaussian_with_the_given_std_and_independent_between_joints():
    sigma = 1e-6
    r = run(anmpc.Encoder(noise_std=sigma, seed=7), duration=10.0)
    noise = r.theta_measured - r.theta
    np.testing.assert_allclose(noise.std(axis=0), sigma, rtol=0.05)
    assert np.abs(noise.mean(axis=0)).max() < 5 * sigma / math.sqrt(len(noise))
    assert abs(np.corrcoef(noise.T)[0, 1]) < 0.03
    assert abs(np.corrcoef(noise[1:, 0], noise[:-1, 0])[0, 1]) < 0.03  # white in time
    for joint in (0, 1):
        assert stats.kstest(noise[:, joint] / sigma, "norm").pvalue > 1e-3


def test_noise_is_a_pure_function_of_the_seed():
    a = run(anmpc.Encoder(noise_std=1e-7, seed=3), duration=0.5)
    b = run(anmpc.Encoder(noise_std=1e-7, seed=3), duration=0.5)
    c = run(anmpc.Encoder(noise_std=1e-7, seed=4), duration=0.5)
    np.testing.assert_array_equal(a.theta_measured, b.theta_measured)
    assert not np.array_equal(a.theta_measured - a.theta, c.theta_measured - c.theta)


@pytest.mark.parametrize("d", [1, 3, 25])
def test_delay_shifts_by_exactly_d_periods(d):
    r = run(anmpc.Encoder(delay_periods=d), duration=1.0)
    np.testing.assert_array_equal(r.theta_measured[d:], r.theta[:-d])
    np.testing.assert_array_equal(r.theta_measured[:d], np.tile(r.theta[0], (d, 1)))


def test_noise_then_quantization_then_delay():
    sigma, counts, d = 2e-4, 2**12, 2
    q = 2 * math.pi / counts
    r = run(anmpc.Encoder(counts_per_rev=counts, noise_std=sigma, delay_periods=d, seed=1), duration=1.0)
    counts_read = r.theta_measured / q
    np.testing.assert_allclose(counts_read, np.round(counts_read), atol=1e-6)  # quantized last but delay
    # The noise before quantization shows as an error well beyond q/2 against the true angle d periods back.
    shifted_error = r.theta_measured[d:] - r.theta[:-d]
    assert np.abs(shifted_error).max() > q / 2 + sigma
    np.testing.assert_allclose(shifted_error.std(axis=0), math.sqrt(sigma**2 + q**2 / 12), rtol=0.1)


def test_no_sensor_is_the_exact_angle_bit_for_bit(paper_result):
    ideal = anmpc.simulate(dataclasses.replace(anmpc.scenarios.paper(), sensor=anmpc.Encoder()))
    np.testing.assert_array_equal(paper_result.theta_measured, paper_result.theta)
    for name in ("theta", "tau", "estimate", "v", "fault", "mode"):
        np.testing.assert_array_equal(getattr(ideal, name), getattr(paper_result, name), err_msg=name)


@pytest.mark.parametrize("kwargs, field", [
    (dict(counts_per_rev=0), "counts_per_rev"),
    (dict(counts_per_rev=1.5), "counts_per_rev"),
    (dict(counts_per_rev=True), "counts_per_rev"),
    (dict(noise_std=-1e-6), "noise_std"),
    (dict(noise_std=math.nan), "noise_std"),
    (dict(noise_std="1e-6"), "noise_std"),
    (dict(delay_periods=-1), "delay_periods"),
    (dict(delay_periods=10**6), "delay_periods"),
    (dict(seed=-1), "seed"),
    (dict(seed=2**64), "seed"),
])
def test_encoder_rejects(kwargs, field):
    with pytest.raises(ValueError, match=f"^{field}: "):
        anmpc.Encoder(**kwargs)


def test_encoder_accepts_numpy_scalars():
    e = anmpc.Encoder(counts_per_rev=np.int64(4096), delay_periods=np.int32(2), noise_std=np.float32(1e-6))
    assert e.counts_per_rev == 4096 and e.delay_periods == 2


def test_scenario_rejects_a_sensor_that_is_not_an_encoder():
    with pytest.raises(ValueError, match="^sensor: "):
        anmpc.Scenario(duration=1.0, sensor={"noise_std": 1e-6})
