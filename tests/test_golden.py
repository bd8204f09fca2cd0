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


def _momentum_runs(prefix: str, momentum: anmpc.ControllerConfig) -> dict:
    encoder = anmpc.Encoder(counts_per_rev=2**16, seed=3)
    runs = {
        f"{prefix}_paper": lambda: anmpc.scenarios.paper(controller=momentum),
        f"{prefix}_paper_encoder": lambda: dataclasses.replace(
            anmpc.scenarios.paper(controller=momentum, duration=27.0), sensor=encoder),
    }
    for seed in range(5):
        runs[f"{prefix}_random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(
            s, duration=15.0, controller=momentum,
            sensor=anmpc.Encoder(counts_per_rev=2**16, seed=s)))
    return runs


def _runs():
    runs = {
        "paper": lambda: anmpc.scenarios.paper(),
        "paper_fault_joint1": lambda: anmpc.scenarios.paper(fault_joint=1, fault_time=15.0, duration=20.0),
        "paper_no_fault": lambda: anmpc.scenarios.paper(fault_time=None, duration=20.0),
    }
    for seed in range(5):
        runs[f"random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(s, duration=15.0))
    runs.update(_momentum_runs("momentum", anmpc.ControllerConfig.momentum_chain()))
    # Without the fits' prior (2026-12-18), the momentum chain runs as it did
    # before it, bit for bit: these are the preset's hashes of then.
    runs.update(_momentum_runs("momentum_no_prior", anmpc.ControllerConfig.momentum_chain(momentum_prior=0.0)))
    return runs


RUNS = _runs()

# 2026-12-18: the momentum_* runs moved with the real-sensor preset's fits'
# prior (momentum_prior = 0.2, a method change: docs/momentum.md); without it
# (momentum_no_prior_*) the chain holds its hashes of before.
GOLDEN = {
    "momentum_paper": "d1d64a9c0d97855abc55ea1fd469c674d9dd1b9f90cf266cafe43da43e74c6e4",
    "momentum_paper_encoder": "22eb8498ee3e3a0c4649575fa567e704bfdbd0ea114087e4a5feed3e8e00e152",
    "momentum_random_0": "d62772c0cbf8d4163d25df2103fd76dee565d27dfee51d8e9dd4db886f976036",
    "momentum_random_1": "9c6c7d0a1c1a7d539d200db1f58c0bc36975e36440536605164db8d5eab66dbd",
    "momentum_random_2": "ad8dda47dff2da4afb0f89fb622938c65056de37965bfd83bbd56ba8b8420441",
    "momentum_random_3": "46e056e6a973f595e3fb817233e0c61eeff589e1c953b6e509d6b4a663a8284e",
    "momentum_random_4": "bdff6c0eb6e877f43c300b4c806fa5f7aecbefe6fcf525a5e24804de2b9b3ce3",
    "momentum_no_prior_paper": "1047df385da667a6320012a0a0325e82643216087c3a656bafd839b8549a39f9",
    "momentum_no_prior_paper_encoder": "77bd1892594f8d18bbbb47626e3d9f399e6876f82b5d22ba2ca8fd6068971a04",
    "momentum_no_prior_random_0": "3d671122e673b4d00e4b37c256260dc4d1d389d8c68c5708e03c99b2a9ed0af0",
    "momentum_no_prior_random_1": "6bff6c7a44570a34b10def4b639a4235ed70d9a3f5e9a1e57feee172e7022e94",
    "momentum_no_prior_random_2": "6bdc5c3395a0fb26399cecf689399579236c94b3d8fdfb372c210089128ed650",
    "momentum_no_prior_random_3": "40aa78b6a8c22e866259e2550d9b2b437291513c559ebe48bcd28b0c05b0f303",
    "momentum_no_prior_random_4": "40621e3062900d93d2f077ec1c739c92730c7a8c0a899e6102c490da606fa166",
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
