"""A wheel's smoke test (cibuildwheel's test-command and .ci/wheel): the
installed module loads, its version is the package's, and 5 s of the paper
scenario track without a flag, with a finite torque."""

import importlib.metadata

import numpy as np

import anmpc

assert anmpc.__version__ == importlib.metadata.version("anmpc"), anmpc.__version__
result = anmpc.simulate(anmpc.scenarios.paper(duration=5.0))
assert np.isfinite(result.tau).all()
assert not result.fault.any(), "a flag on the healthy arm"
assert result.metrics()["rms_error_rad"]["joint1"] < 1e-3
print(f"anmpc {anmpc.__version__}: smoke test passed")
