import time

import numpy as np
import pytest

import anmpc

TABLE_II = dict(m1=0.990, m2=0.687, l1=0.243, l2=0.266, lc1=0.0404, lc2=0.0911,
                I1=0.0116, I2=0.0116, mu1=0.0390, mu2=0.0350)


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


@pytest.fixture(scope="session")
def paper_result():
    """The 30 s paper scenario, simulated once for every test that reads it."""
    return anmpc.simulate(anmpc.scenarios.paper())


@pytest.fixture
def progress(pytestconfig):
    """say(text): a line on the terminal as a long step starts, past pytest's
    capture, so that a long-tier build is never silent for minutes."""
    capture = pytestconfig.pluginmanager.getplugin("capturemanager")

    def say(text):
        with capture.global_and_fixture_disabled():
            print(f"\n  [{time.strftime('%H:%M:%S')}] {text}", flush=True)
    return say
