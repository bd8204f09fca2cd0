"""Golden hashes: the closed-loop runs whose results are the project's record
(the paper run, its fault variants, random scenarios, and the momentum chain
on the same), pinned bit for bit by the SHA-256 of every array the controller
produces. A refactor must leave every hash as it is; a change that moves one
is a method change and must say so.

The closed loop is chaotic at round-off, so the hashes hold for one platform's
libm and compiler flags: they were recorded on x86-64 Linux (glibc, GCC 12,
the wheel's Release flags) and are skipped elsewhere, where the behavioural
tests still run. `python tests/test_golden.py` prints the current hashes.
"""

import dataclasses
import hashlib
import platform
import sys

import numpy as np
import pytest

import anmpc

# The arrays the controller produces; the plant's truth (theta) is included,
# since a change in the law moves it.
FIELDS = ("tau", "estimate", "statistic", "v", "raw_p1", "raw_p2", "h_hat", "residual",
          "fault_kind", "mode", "reason", "theta")


def _runs():
    momentum = anmpc.ControllerConfig.momentum_chain()
    encoder = anmpc.Encoder(counts_per_rev=2**16, seed=3)
    runs = {
        "paper": lambda: anmpc.scenarios.paper(),
        "paper_fault_joint1": lambda: anmpc.scenarios.paper(fault_joint=1, fault_time=15.0, duration=20.0),
        "paper_no_fault": lambda: anmpc.scenarios.paper(fault_time=None, duration=20.0),
        "momentum_paper": lambda: anmpc.scenarios.paper(controller=momentum),
        "momentum_paper_encoder": lambda: dataclasses.replace(
            anmpc.scenarios.paper(controller=momentum, duration=27.0), sensor=encoder),
    }
    for seed in range(5):
        runs[f"random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(s, duration=15.0))
        runs[f"momentum_random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(
            s, duration=15.0, controller=momentum,
            sensor=anmpc.Encoder(counts_per_rev=2**16, seed=s)))
    return runs


RUNS = _runs()

GOLDEN = {
    "momentum_paper": "1047df385da667a6320012a0a0325e82643216087c3a656bafd839b8549a39f9",
    "momentum_paper_encoder": "77bd1892594f8d18bbbb47626e3d9f399e6876f82b5d22ba2ca8fd6068971a04",
    "momentum_random_0": "3d671122e673b4d00e4b37c256260dc4d1d389d8c68c5708e03c99b2a9ed0af0",
    "momentum_random_1": "6bff6c7a44570a34b10def4b639a4235ed70d9a3f5e9a1e57feee172e7022e94",
    "momentum_random_2": "6bdc5c3395a0fb26399cecf689399579236c94b3d8fdfb372c210089128ed650",
    "momentum_random_3": "40aa78b6a8c22e866259e2550d9b2b437291513c559ebe48bcd28b0c05b0f303",
    "momentum_random_4": "40621e3062900d93d2f077ec1c739c92730c7a8c0a899e6102c490da606fa166",
    "paper": "d350a0c68e2a3ddf7b630489ae06883573b540365df1449579e324c519c9b4b3",
    "paper_fault_joint1": "562ecdd9bb139eaf1d12a67b3fdab7e41f59c59eb8aad970f35a07948a5abda4",
    "paper_no_fault": "c4015381e1db8e2440d59826405cddac6cb2e81aeea244159fc6745172e791fc",
    "random_0": "4f1418ab48f2cc582fbae334aca3bb6dc267cc425fa99493dcb47ff6279547fb",
    "random_1": "399e2c220f1063ce210131585a0ddfdeffc349519440f7268541aa594f53bc1f",
    "random_2": "8c551855eec6847f36873788b08d0b5915a3461fb9a79418b1570bd735f91e73",
    "random_3": "614119b62d224b2c08b6d560d03764376c93a0b49725508f84c14749625e1ae6",
    "random_4": "5fcf47d8174721e0b887082004a76dff2b0128c7fa365ca9ec13594139e76aa9",
}


def digest(result) -> str:
    sha = hashlib.sha256()
    for name in FIELDS:
        array = np.ascontiguousarray(getattr(result, name))
        sha.update(name.encode())
        sha.update(str(array.dtype).encode() + str(array.shape).encode())
        sha.update(array.tobytes())
    return sha.hexdigest()


RECORDED_ON = platform.system() == "Linux" and platform.machine() == "x86_64"


@pytest.mark.skipif(not RECORDED_ON, reason="golden hashes are recorded for x86-64 Linux (glibc) only")
@pytest.mark.parametrize("name", sorted(RUNS))
def test_run_is_bit_for_bit_the_recorded_one(name):
    assert digest(anmpc.simulate(RUNS[name]())) == GOLDEN[name], \
        f"{name}: the closed loop moved (a method change must update GOLDEN and say why)"


def test_every_run_has_a_hash():
    assert sorted(GOLDEN) == sorted(RUNS)


if __name__ == "__main__":  # pragma: no cover
    for key in sorted(RUNS):
        print(f'    "{key}": "{digest(anmpc.simulate(RUNS[key]()))}",', file=sys.stdout)
