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
    # Without the fits' prior.
    runs.update(_momentum_runs("momentum_no_prior", anmpc.ControllerConfig.momentum_chain(momentum_prior=0.0)))
    # With joint 2's rotor inertia in the model (opt-in).
    runs.update(_momentum_runs("momentum_armature", anmpc.ControllerConfig.momentum_chain(momentum_armature_sd=0.01)))
    # The preset without Coulomb friction in the model (the preset before
    # 2026-12-18 night), and with a tilted base's gravity (opt-in).
    runs.update(_momentum_runs("momentum_frictionless", anmpc.ControllerConfig.momentum_chain(momentum_coulomb_sd=0.0)))
    runs.update(_momentum_runs("momentum_gravity", anmpc.ControllerConfig.momentum_chain(momentum_gravity_sd=0.2)))
    return runs


RUNS = _runs()

# 2026-12-18: the momentum_* runs moved with the real-sensor preset's fits'
# prior (momentum_prior = 0.2, a method change: docs/momentum.md), and again
# (2026-12-18 morning) with the start treated as a restart of the fits,
# joint 2's fit 4x4 (a2's column zero unless momentum_armature_sd > 0), its
# sums in index order, and the residual test's friction hypothesis
# (residual_friction_width = 0.05), and the torque limited to (10, 6) N m (it binds
# in momentum_armature_paper_encoder only); momentum_no_prior_random_0, 2, 3
# and 4 held their hashes of before all of it. The runs that stop moved
# again with the preset's stop (stop = "hold": the working joint brakes and
# holds instead of coasting; docs/design.md §7, "Stops"); those that do not
# stop kept theirs.
# 2026-12-18 night: the momentum_* runs moved with Coulomb friction in the
# preset's model (momentum_coulomb_sd = 0.3, a method change the real-arms
# issue asks for: docs/design.md §12, "A real arm's terms");
# momentum_frictionless_* hold the hashes of the preset before it, bit for
# bit through the wider rows, and momentum_no_prior_random_0, 2, 3 and 4
# kept theirs.
# 2026-12-18, 20:00: every momentum_* run moved
# with the fits' solves every 8 rows instead of every other (the step's
# cost, which the real-arms issue bounds: docs/design.md §12, "Fit").
GOLDEN = {
    "momentum_armature_paper": "fc13d029158b06065e2391b02b409b72d94e381c37533b530321ce3e69094af5",
    "momentum_armature_paper_encoder": "03ffba105f5e704f9d617b3233a4aa7efd4c267e2428422e6870f3c69c11e860",
    "momentum_armature_random_0": "49905a879d97d2d01eacef2c69594c6bc87b3c697913654caec763700ac0b466",
    "momentum_armature_random_1": "e1ef0829ca62ae6c0cad7e0d0842e256859d7ac896ea84e36ba9db8b39dd703c",
    "momentum_armature_random_2": "ec9a77a8161c91e7c969ad28da70ba7dfc6ea37b8146dc265983bbf9fe919268",
    "momentum_armature_random_3": "55979c509c87ec729f8a56d786f0c6d5d0ef7549f05a83781379355cde4df1e1",
    "momentum_armature_random_4": "e7ef93b07f0b94198d99dfaeb8ad155c3ef4fd1646937348a3ceae5bd71a9924",
    "momentum_frictionless_paper": "97d0e160455ab5447b3a340822f3378ae47c029a6fe34570a94c2faddabcf1cd",
    "momentum_frictionless_paper_encoder": "860df709ad9fe1ad0c9430a16b38fec5ba0809c73bbd6ea6f95e79b11e98c99c",
    "momentum_frictionless_random_0": "76ce77bc94404d71a6cc0dd7683e32b06586b7a34904fbe6120029073e29dfcc",
    "momentum_frictionless_random_1": "a10fab35c78a425d56f90379b8119f6723d0f5e2581b30b1da16fa46200f023d",
    "momentum_frictionless_random_2": "37f0445a1983431bacff6761c2abfc9fe834575688010ea28d6d7f41b6b2188e",
    "momentum_frictionless_random_3": "9a4d5a0e946c03ed524de549a075b13319900d157266f940cab34e818d246c36",
    "momentum_frictionless_random_4": "3411c2cd9cfa72a2b52c867cabbf0603cc2dbe55e65e10d197876fb0b43a32d8",
    "momentum_gravity_paper": "5c94378275e1d89dacd07950db4eabda6c5543b4254ea1abe29d004ff415e6a5",
    "momentum_gravity_paper_encoder": "5151eb8e2eb241f1926663b251ef13bf41523e07740e301b7a28a41e24544bda",
    "momentum_gravity_random_0": "c7468cdee635265ac58715a28c6a844ee3034319e2b18dca0133f3bce2e6fb7a",
    "momentum_gravity_random_1": "a0b48ef35ce72f3adb87159e3a8fa7bb8f4677fa8d85558586646c1dc6f9af15",
    "momentum_gravity_random_2": "d6797c0e1a4d068bc59fea7717dc2b0af464c36d8e76773d29ddd5fcc5265952",
    "momentum_gravity_random_3": "6b1696c47039f745ae1b854f108d48dbf0a6bafeb78392103366a2ede4e0a70b",
    "momentum_gravity_random_4": "5e0a9d38f8d0b6082aa15ad792396225321e33294fb2d18cb101e4e6481a178e",
    "momentum_no_prior_paper": "542bacb79c57cfc1ac8819841eec768b44ea5d8f7eb87190ab9db3fd6252d6ca",
    "momentum_no_prior_paper_encoder": "716d7cf86a700cd1c1f1f226f0341c913187bf1a327ea8b14f6da6af19a9140b",
    "momentum_no_prior_random_0": "8ce98501d4c90dcee9a8618f8f1407ab405a1cf1d4a4b9a19f3c6a281e7f7567",
    "momentum_no_prior_random_1": "0db9cb2fceea09e55dc2995c75e4172e9b06a45f10701fec04729134894bcd4f",
    "momentum_no_prior_random_2": "6bdc5c3395a0fb26399cecf689399579236c94b3d8fdfb372c210089128ed650",
    "momentum_no_prior_random_3": "be9fae8c4c97e4c4b095a2cfcd0c0ad4f02e39499412239384eed71fab6da97d",
    "momentum_no_prior_random_4": "40621e3062900d93d2f077ec1c739c92730c7a8c0a899e6102c490da606fa166",
    "momentum_paper": "8869cab31f6a3b5c0e1246d1d29c277ec0cdd11b306711d83d6137d623301dfa",
    "momentum_paper_encoder": "b31c279aefe4d3518554b3867f4a194b9485f3210da76f9b350e742210e9a3ca",
    "momentum_random_0": "3a4584de82fa50af413e9825016238ae148e6ff146660685263670bf83bee960",
    "momentum_random_1": "19594f842a64ba67ee2cecb26c358dc5e76a2b74d37fbe3b21fffb8fdf7acb58",
    "momentum_random_2": "ff41a4c9ad6a4d1cf7822014c3be2853bd4882d6bd554d858b1155f140765d78",
    "momentum_random_3": "d1d33de5085915894f6d3e38a968da8e351beefaa13b03eda84339e456af1745",
    "momentum_random_4": "04542ff0e3733ee06e3a47e65a98d4f793772ff844026629943f8a2c1a01898a",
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
    """SHA-256 of FIELDS. Another chain's own column (None: v under the
    momentum chain, residual under the paper chain) is hashed as the zeros
    the log held there until 2026-12-18, so the recorded hashes stand."""
    sha = hashlib.sha256()
    for name in FIELDS:
        value = getattr(result, name)
        array = np.ascontiguousarray(np.zeros((len(result.t), 2)) if value is None else value)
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
